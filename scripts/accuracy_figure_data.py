#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""What scripts/plot_accuracy_vs_time.gp draws besides the CSV itself, from the CSV alone.

Usage: accuracy_figure_data.py ACCURACY_VS_TIME_CSV OUT_DIR
writes OUT_DIR/pareto.dat  each case's Pareto front (wall_s,error rows sorted by wall_s), one
                           gnuplot data block per panel, in panel order
       OUT_DIR/labels.dat  each run's number and where to write it (x,y of the point, x,y of the
                           label), one block per panel: the labels of points that lie close
                           together (within 0.12 decades of wall time) stand in a column right
                           of the cluster, at least 0.09 decades apart and in the order of their
                           errors, none below the lowest point, so that none covers another
Run by scripts/accuracy-vs-time.sh; by hand it redraws docs/figures/accuracy_vs_time.png from
docs/data/accuracy_vs_time.csv.
"""
import csv
import math
import os
import sys

CASES = ["poiseuille", "bingham_poiseuille", "bed_at_rest", "granular_collapse"]
CLUSTER_DECADES = 0.12  # points closer than this in log10(wall time) share a label column
LABEL_DECADES = 0.09  # the least log10 gap between two labels of a column


def label_positions(points):
    """(run, x, y) points -> (x, y, x_label, y_label, run) rows."""
    rows = []
    points = sorted(points, key=lambda p: p[1])
    clusters = []
    for p in points:
        if clusters and math.log10(p[1] / clusters[-1][-1][1]) < CLUSTER_DECADES:
            clusters[-1].append(p)
        else:
            clusters.append([p])
    for cluster in clusters:
        x_label = max(p[1] for p in cluster)
        cluster.sort(key=lambda p: p[2])
        logs = [math.log10(p[2]) for p in cluster]
        placed = []  # log10 of each label's height
        for value in logs:
            placed.append(value if not placed else max(value, placed[-1] + LABEL_DECADES))
        # Labels only move up, from the lowest point's height: the axis keeps its range.
        for (run, x, y), value in zip(cluster, placed):
            rows.append((x, y, x_label, 10**value if value != math.log10(y) else y, run))
    return rows


def main():
    csv_path, out_dir = sys.argv[1], sys.argv[2]
    rows = list(csv.DictReader(open(csv_path)))
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "pareto.dat"), "w") as f:
        for case in CASES:
            front = sorted((float(r["wall_s"]), float(r["error"])) for r in rows
                           if r["case"] == case and r["pareto"] == "1")
            f.write(f"# {case}\n" + "".join(f"{t},{e}\n" for t, e in front) + "\n\n")
    with open(os.path.join(out_dir, "labels.dat"), "w") as f:
        for case in CASES:
            points = [(r["run"], float(r["wall_s"]), float(r["error"])) for r in rows
                      if r["case"] == case and float(r["error"]) > 0]
            f.write(f"# {case}: x,y,x_label,y_label,run\n")
            for row in label_positions(points):
                f.write("{:.6g},{:.6g},{:.6g},{:.6g},{}\n".format(*row))
            f.write("\n\n")


if __name__ == "__main__":
    main()
