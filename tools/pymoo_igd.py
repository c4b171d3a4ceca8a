"""Median IGD of pymoo's NSGA-II / NSGA-III on haulride's reference fronts.

Used for docs/optimiser.md. Run outside the repository's build, in a venv
with `pip install pymoo==0.6.2`:

    cargo run --release -p haulride-optim --example igd_table -- \
        --algorithm nsga2 --seeds 1 --gens 2 --fronts /tmp/fronts
    python tools/pymoo_igd.py /tmp/fronts nsga2 5 zdt1,bnh,tnk,osy [runs.csv]

The seed argument is a count N (seeds 1..N) or a range A-B.

Prints, per problem, the IGD of each seed against haulride's
`true_front(1000)` (the file DIR/<name>.csv) and against pymoo's own
`pareto_front()` where pymoo has one. With a fifth argument, every
(algorithm, problem, seed, IGD) row is also written to that CSV file, in
the format of `igd_table --runs` (for `tools/compare_igd.py`).
"""
import sys
import time

import numpy as np
from pymoo.algorithms.moo.nsga2 import NSGA2
from pymoo.algorithms.moo.nsga3 import NSGA3
from pymoo.indicators.igd import IGD
from pymoo.optimize import minimize
from pymoo.problems import get_problem
from pymoo.util.ref_dirs import get_reference_directions

fronts_dir, algorithm, problems = sys.argv[1], sys.argv[2], sys.argv[4].split(",")
# seeds: a count N (1..N) or a range A-B
first, _, last = sys.argv[3].partition("-")
seeds = range(int(first), int(last) + 1) if last else range(1, int(first) + 1)
runs = open(sys.argv[5], "w") if len(sys.argv) > 5 else None
if runs:
    runs.write("algorithm,problem,seed,igd,front_size\n")
for name in problems:
    problem = get_problem(name)
    ours = np.loadtxt(f"{fronts_dir}/{name}.csv", delimiter=",")
    try:
        theirs = problem.pareto_front()
    except Exception:
        theirs = None
    values, values_pf = [], []
    t = time.time()
    for seed in seeds:
        if algorithm == "nsga3":
            ref_dirs = get_reference_directions("das-dennis", problem.n_obj, n_partitions=12 if problem.n_obj == 3 else 99)
            alg = NSGA3(ref_dirs=ref_dirs, pop_size=100)
        else:
            alg = NSGA2(pop_size=100)
        res = minimize(problem, alg, ("n_gen", 250), seed=seed, verbose=False)
        F = res.F if res.F is not None else np.empty((0, problem.n_obj))
        values.append(IGD(ours)(F))
        if runs:
            runs.write(f"pymoo-{algorithm},{name},{seed},{values[-1]!r},{len(F)}\n")
            runs.flush()
        if theirs is not None:
            values_pf.append(IGD(theirs)(F))
    line = f"{name}: median IGD {np.median(values):.5f} on haulride's front, seeds {np.round(values, 5).tolist()}"
    if values_pf:
        line += f"; {np.median(values_pf):.5f} on pymoo's pareto_front()"
    print(line + f" ({time.time() - t:.0f} s)", flush=True)
