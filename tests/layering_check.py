#!/usr/bin/env python3
"""The core's rooms include only rooms below them.

The core is built in layers, from the machine's facts at the bottom to the
command line on top. A room may include its own files, the rooms below it,
`errors.hpp` and the SDK's public headers (`swell/...`, the `sdk` room); an
include that runs up the layers (output -> the simulation, the particle store
-> the scene) is a dependency the design does not allow, and this check names
it. The order below is the one core/CMakeLists.txt lists its sources in, and
docs/architecture.md explains.

Usage: layering_check.py [REPOSITORY_ROOT]; exit 0 when every include runs
down, 1 with one line per include that does not.
"""

import pathlib
import re
import sys

# Bottom first.
ROOMS = [
    "machine",     # what this machine has (its memory)
    "parallel",    # the ranks of one simulation, space split among them, halos
    "json",        # JSON input with places for messages
    "sdk",         # what plugins see: the particle store, parameters, interfaces
    "output",      # files written whole, CSV series, VTK, the log, progress
    "geometry",    # lattices, tanks
    "neighbors",   # cell lists, neighbour lists
    "fluid",       # kernels and equations of state tabulated, the pair sums, leapfrog
    "plugin",      # finding, loading and calling plugins
    "rigid",       # rigid bodies and their coupling to the fluid
    "walls",       # wall crossings, extrapolated wall pressure, wall contact
    "scene",       # the scene language: spec, validation, defaults, loading
    "simulation",  # the state, the time loop, checkpoints, settings from the scene
    "run",         # what runs a simulation: run folder, outputs, summary, bench, signals, threads
    "sweep",       # many runs: members, processes, Slurm
    "cli",         # the swell program
]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.MULTILINE)


def room_of_include(path: str):
    """The room an include names, or None for one every room may use."""
    if path == "errors.hpp":
        return None
    first = path.split("/", 1)[0]
    if first == "swell":
        return "sdk"
    return first if first in ROOMS else None


def violations(root: pathlib.Path):
    core = root / "core"
    found = []
    sources = [p for p in core.rglob("*") if p.suffix in (".hpp", ".cpp")]
    sources += [p for p in (root / "sdk" / "include" / "swell").glob("*.hpp")]
    for source in sorted(sources):
        relative = source.relative_to(root)
        if relative.parts[0] == "sdk":
            room = "sdk"
        elif len(relative.parts) == 2:  # core/errors.hpp
            room = None
        else:
            room = relative.parts[1]
        if room is not None and room not in ROOMS:
            found.append(f"{relative}: room '{room}' is not in the layer list of {__file__}")
            continue
        text = source.read_text(encoding="utf-8")
        for match in INCLUDE.finditer(text):
            target = room_of_include(match.group(1))
            if target is None:
                continue
            if room is None:
                found.append(f"{relative}: includes \"{match.group(1)}\"; errors.hpp includes no room")
            elif ROOMS.index(target) > ROOMS.index(room):
                line = text.count("\n", 0, match.start()) + 1
                found.append(f"{relative}:{line}: the {room} room includes \"{match.group(1)}\" "
                             f"from the {target} room above it")
    return found


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent)
    found = violations(root.resolve())
    for line in found:
        print(line)
    if found:
        print(f"{len(found)} include(s) run up the layers (bottom first: {', '.join(ROOMS)})")
        return 1
    print(f"every include runs down the layers: {', '.join(ROOMS)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
