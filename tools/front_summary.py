"""Summarise `haulride optimize` runs of the paper's problem, for
docs/optimiser.md.

    python tools/front_summary.py OUT_DIR [OUT_DIR ...]

Each OUT_DIR is the `--out` folder of one run. Prints a Markdown table per
run (algorithm, seed, final hypervolume in the fixed frame of history.csv,
front size, wall time, key points A, B, C, O, E as cabin m/s^2 / roll deg /
pitch deg), then per algorithm the median hypervolume and, per key point,
the spread (max - min over the runs) of each objective.
"""
import csv
import json
import statistics
import sys

POINTS = ["A", "B", "C", "O", "E"]
OBJ = ["cabin_accel_rms_mps2", "chassis_roll_rms_deg", "chassis_pitch_rms_deg"]

runs = []
for d in sys.argv[1:]:
    run = json.load(open(f"{d}/run.json"))
    hist = list(csv.DictReader(open(f"{d}/history.csv")))
    keys = json.load(open(f"{d}/keypoints.json"))
    runs.append((run["algorithm"], run["seed"], float(hist[-1]["hypervolume"]),
                 run["front_size"], run["wall_s"], keys))

print("| algorithm | seed | hypervolume | front | wall (s) | " + " | ".join(POINTS) + " |")
print("|---|---:|---:|---:|---:|" + "---|" * len(POINTS))
for alg, seed, hv, size, wall, keys in runs:
    cells = ["/".join(f"{keys[p][o]:.3f}" for o in OBJ) for p in POINTS]
    print(f"| {alg} | {seed} | {hv:.4f} | {size} | {wall:.0f} | " + " | ".join(cells) + " |")

print()
print("| algorithm | runs | median hypervolume (min-max) | " + " | ".join(f"spread of {p}" for p in POINTS) + " |")
print("|---|---:|---|" + "---|" * len(POINTS))
for alg in sorted({r[0] for r in runs}):
    mine = [r for r in runs if r[0] == alg]
    hvs = [r[2] for r in mine]
    spreads = []
    for p in POINTS:
        spreads.append("/".join(
            f"{max(r[5][p][o] for r in mine) - min(r[5][p][o] for r in mine):.3f}" for o in OBJ))
    print(f"| {alg} | {len(mine)} | {statistics.median(hvs):.4f} ({min(hvs):.4f}-{max(hvs):.4f}) | "
          + " | ".join(spreads) + " |")
