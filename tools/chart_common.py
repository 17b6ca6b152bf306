"""What the speed-against-accuracy charts share (tools/chart_speed_accuracy.py,
tools/chart_surfing_speed_accuracy.py): the CSV written next to the PNG and
read back by --from-csv, the two-panel figure and one style per run
(colour by order, hollow marker for single precision)."""
import csv
import os


def csv_path(out):
    return os.path.splitext(out)[0] + ".csv"


def write_rows(rows, out):
    with open(csv_path(out), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {csv_path(out)}")


def read_rows(path, numeric):
    """The CSV's rows, with the columns named in `numeric` as numbers."""
    with open(path) as f:
        return [dict(r, **{k: (int if k == "dimension" else float)(r[k]) for k in numeric})
                for r in csv.DictReader(f)]


def two_panels():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt.subplots(1, 2, figsize=(11, 4.8))


def style(k, label):
    """Run k's colour; hollow where its pair sums were in single precision."""
    colour = f"C{k % 10}"
    return dict(color=colour, markerfacecolor="none" if "single" in label else colour)


def save(fig, out, title):
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")
