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


def timed(f, repeat=5):
    """Median wall time (s) of f() over `repeat` calls."""
    ts = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t)
    return sorted(ts)[len(ts) // 2]


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 400
    rng = np.random.default_rng(0)
    sizes = {False: n, True: 5 * n}  # the fast path gets more designs
    X = rng.uniform(haulride.BOUNDS[:, 0], haulride.BOUNDS[:, 1], (5 * n, 8))
    print(f"paper scenario (2 runs x 50 s), {os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f}")
    haulride.evaluate_designs(X[:1])  # the road, generated once
    for fast in (False, True):
        m = sizes[fast]
        label = "fast (SIMD batch)" if fast else "reference (scalar)"
        r1 = rate(m, lambda: haulride.evaluate_designs(X[:m], threads=1, fast=fast))
        ra = rate(m, lambda: haulride.evaluate_designs(X[:m], threads=None, fast=fast))
        print(f"local {label}, {m} designs: {r1:.1f} designs/s on 1 thread, {ra:.1f} designs/s on all cores")
    with LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=":0") as c, Client(c) as client:
        for fast in (False, True):
            m = sizes[fast]
            label = "fast" if fast else "reference"
            size = hd.chunk_size_for(5.0, fast=fast)
            hd.evaluate_designs(X[:16], client, chunk_size=8, fast=fast)  # warm: roads on workers
            r = rate(m, lambda: hd.evaluate_designs(X[:m], client, chunk_s=5.0, fast=fast))
            print(
                f"2-worker LocalCluster {label}, {m} designs: {r:.1f} designs/s "
                f"(chunk_s = 5: {size} designs per chunk, {-(-m // size)} chunks)"
            )
        k = 200
        client.gather(client.map(noop, range(k), pure=False))
        t = time.perf_counter()
        client.gather(client.map(noop, range(k), pure=False))
        per = (time.perf_counter() - t) / k
        print(f"scheduler: {per * 1e3:.2f} ms per task in a batch of {k} empty tasks")
        lat = timed(lambda: client.submit(noop, 1, pure=False).result(), repeat=21)
        print(f"scheduler: {lat * 1e3:.1f} ms round trip of one empty task")
        # One chunk of one design (fast path): cluster minus local wall time.
        one = X[:1]
        local = timed(lambda: haulride.evaluate_designs(one, threads=1, fast=True), repeat=11)
        remote = timed(lambda: hd.evaluate_designs(one, client, chunk_size=1, fast=True), repeat=11)
        print(
            f"one chunk through haulride.distributed: {remote * 1e3:.1f} ms vs {local * 1e3:.1f} ms locally: "
            f"overhead {(remote - local) * 1e3:.1f} ms per chunk (medians)"
        )


if __name__ == "__main__":
    main()
