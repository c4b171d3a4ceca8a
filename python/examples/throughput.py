"""Measures evaluation throughput (designs/s) locally and on a 2-worker
Dask LocalCluster, and the scheduler's overhead per chunk.

    python python/examples/throughput.py [N_DESIGNS]

Prints one line per figure; docs/python.md quotes a run of it.
"""

import os
import sys
import time

import numpy as np
from distributed import Client, LocalCluster

import haulride
from haulride import distributed as hd


def rate(n, f):
    t = time.perf_counter()
    f()
    return n / (time.perf_counter() - t)


def noop(x):
    return x


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 400
    rng = np.random.default_rng(0)
    X = rng.uniform(haulride.BOUNDS[:, 0], haulride.BOUNDS[:, 1], (n, 8))
    print(f"{n} designs, paper scenario (2 runs x 50 s), {os.cpu_count()} cores")
    haulride.evaluate_designs(X[:1])  # the road, generated once
    for fast in (False, True):
        label = "fast (SIMD batch)" if fast else "reference (scalar)"
        r1 = rate(n, lambda: haulride.evaluate_designs(X, threads=1, fast=fast))
        ra = rate(n, lambda: haulride.evaluate_designs(X, threads=None, fast=fast))
        print(f"local {label}: {r1:.1f} designs/s on 1 thread, {ra:.1f} designs/s on all cores")
    with LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None) as c, Client(c) as client:
        for fast in (False, True):
            label = "fast" if fast else "reference"
            size = hd.chunk_size_for(5.0, fast=fast)
            hd.evaluate_designs(X[:16], client, chunk_size=8, fast=fast)  # warm: roads on workers
            r = rate(n, lambda: hd.evaluate_designs(X, client, chunk_s=5.0, fast=fast))
            print(f"2-worker LocalCluster {label}: {r:.1f} designs/s (chunk_s = 5: {size} designs per chunk)")
        k = 200
        client.gather(client.map(noop, range(k), pure=False))
        t = time.perf_counter()
        client.gather(client.map(noop, range(k), pure=False))
        per = (time.perf_counter() - t) / k
        print(f"scheduler overhead: {per * 1e3:.2f} ms per task (round trip of {k} empty tasks)")
        # One chunk of 8 designs: cluster wall time minus the local compute time.
        chunk = X[:8]
        local = min(
            (lambda t0: (haulride.evaluate_designs(chunk, threads=1), time.perf_counter() - t0)[1])(time.perf_counter())
            for _ in range(3)
        )
        remote = min(
            (lambda t0: (hd.evaluate_designs(chunk, client, chunk_size=8), time.perf_counter() - t0)[1])(time.perf_counter())
            for _ in range(3)
        )
        print(f"one 8-design chunk: {local * 1e3:.0f} ms locally, {remote * 1e3:.0f} ms through the cluster: overhead {(remote - local) * 1e3:.0f} ms per chunk")


if __name__ == "__main__":
    main()
