"""Read the .vtu frames and .pvd collections that swell writes (appended raw
binary, UInt64 headers) into numpy arrays. Uses only Debian's python3-numpy.

    from swell_vtu import read_vtu, read_pvd
    frame = read_vtu("runs/x/frames/frame_000010.vtu")
    frame["position"], frame["velocity"], frame["kind"], frame["time"]
"""
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

_TYPES = {"Float64": np.float64, "Float32": np.float32, "UInt8": np.uint8, "UInt64": np.uint64,
          "Int64": np.int64, "Int32": np.int32}


def read_vtu(path):
    data = Path(path).read_bytes()
    marker = data.index(b'<AppendedData encoding="raw">')
    start = data.index(b"_", marker) + 1
    header = data[:marker].decode()
    out = {}
    time = re.search(r'Name="TimeValue"[^>]*>([^<]*)<', header)
    if time:
        out["time"] = float(time.group(1))
    for m in re.finditer(r"<DataArray ([^>]*)/>", header):
        attributes = dict(re.findall(r'(\w+)="([^"]*)"', m.group(1)))
        offset = start + int(attributes["offset"])
        size = int(np.frombuffer(data, np.uint64, 1, offset)[0])
        values = np.frombuffer(data, _TYPES[attributes["type"]], size // np.dtype(_TYPES[attributes["type"]]).itemsize,
                               offset + 8)
        components = int(attributes.get("NumberOfComponents", "1"))
        out[attributes["Name"]] = values.reshape(-1, components) if components > 1 else values
    return out


def read_pvd(path):
    """[(time, absolute path of the .vtu)] in the order of the collection."""
    root = ET.parse(path).getroot()
    base = Path(path).parent
    return [(float(d.get("timestep")), base / d.get("file")) for d in root.iter("DataSet")]
