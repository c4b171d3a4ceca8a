"""Compare two optimisers' IGD runs, problem by problem.

    python tools/compare_igd.py ours.csv theirs.csv [ALGORITHM_OURS] [ALGORITHM_THEIRS]

Both files are in the format of `igd_table --runs` (columns algorithm,
problem, seed, igd, front_size); `tools/pymoo_igd.py` writes pymoo's runs in
that format. Prints a Markdown table: per problem the median IGD of each
side with a distribution-free 95 % confidence interval of the median (order
statistics of the binomial distribution), their ratio, and the one-sided
Mann-Whitney U test of "ours is worse" (a small p: ours is significantly
worse; a large p: it is not). Needs numpy and scipy (pymoo brings both).
"""
import csv
import sys

import numpy as np
from scipy import stats


def load(path, algorithm):
    rows = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            if algorithm is None or r["algorithm"] == algorithm:
                rows.setdefault(r["problem"], []).append(float(r["igd"]))
    return rows


def median_ci(values, level=0.95):
    """Median and the order-statistic confidence interval of the median."""
    v = np.sort(np.asarray(values))
    n = len(v)
    lo = int(stats.binom.ppf((1 - level) / 2, n, 0.5))
    hi = int(stats.binom.isf((1 - level) / 2, n, 0.5))
    lo, hi = max(lo - 1, 0), min(hi, n - 1)
    return float(np.median(v)), float(v[lo]), float(v[hi])


def fmt(x):
    return f"{x:.3g}" if x >= 0.1 else f"{x:.5f}"


def main():
    ours_path, theirs_path = sys.argv[1], sys.argv[2]
    ours_alg = sys.argv[3] if len(sys.argv) > 3 else "nsga2"
    theirs_alg = sys.argv[4] if len(sys.argv) > 4 else None
    ours, theirs = load(ours_path, ours_alg), load(theirs_path, theirs_alg)
    print("| problem | ours: median (95 % CI), n | theirs: median (95 % CI), n | ratio | p (ours worse) |")
    print("|---|---|---|---:|---:|")
    for problem in ours:
        if problem not in theirs:
            continue
        a, b = ours[problem], theirs[problem]
        ma, la, ha = median_ci(a)
        mb, lb, hb = median_ci(b)
        p = stats.mannwhitneyu(a, b, alternative="greater").pvalue
        print(
            f"| {problem} | {fmt(ma)} ({fmt(la)}-{fmt(ha)}), {len(a)} "
            f"| {fmt(mb)} ({fmt(lb)}-{fmt(hb)}), {len(b)} | {ma / mb:.3f} | {p:.2f} |"
        )


if __name__ == "__main__":
    main()
