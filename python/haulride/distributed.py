"""haulride on a Dask ``distributed`` cluster.

The user brings the cluster and its ``Client`` (a ``LocalCluster``,
dask-jobqueue's ``SLURMCluster``, a Kubernetes cluster...); haulride cuts
the designs into chunks of a few seconds of work each, sends them with
``client.map`` and gathers the results in order. A chunk is a pure
function of its rows (each design's numbers depend only on the design and
the scenario), so a chunk that Dask re-runs after losing a worker gives the
same numbers: the result equals :func:`haulride.evaluate_designs`.

Workers need the same ``haulride`` package installed (``pip install .``).
Bit-for-bit equality with a local run also needs the same kind of CPU on
the workers: the batched path (``fast=True``, used by :func:`optimize`)
picks its SIMD kernel at run time.
"""

from __future__ import annotations

import json
import math
import time
import uuid
from typing import Any, Dict, Iterable, Optional, Union

import numpy as np

import haulride
from haulride import _haulride

#: Chunk sizes are multiples of this many designs, so the batched path
#: groups designs into SIMD lanes exactly as a local call does.
CHUNK_MULTIPLE = 8

_calibration: Dict[Any, float] = {}


def _evaluate_chunk(X: np.ndarray, kwargs: Dict[str, Any]) -> Dict[str, Any]:
    """The task run on a worker: one chunk through the local evaluation."""
    return haulride.evaluate_designs(X, **kwargs)


def seconds_per_design(**kwargs: Any) -> float:
    """Measured wall time (s) of one design on one thread for these
    ``evaluate_designs`` options, from a calibration batch of
    :data:`CHUNK_MULTIPLE` copies of the reference design run here (cached
    per option set; the road of each seed is generated before timing)."""
    kw = {k: v for k, v in kwargs.items() if k != "threads"}
    kw["road_seeds"] = haulride._seeds(kw.get("road_seeds", (1,)))
    defaults = dict(aggregate="mean", cabin_objective="unweighted", truck=None, truck_toml=None, cvar_alpha=0.8, fast=False)
    kw = {**defaults, **kw}
    key = json.dumps(kw, sort_keys=True, default=str)
    if key not in _calibration:
        _, r = _haulride.truck_design_space(kw.get("truck"), kw.get("truck_toml"))
        R = np.repeat(r[None, :], CHUNK_MULTIPLE, axis=0)
        haulride.evaluate_designs(R[:1], threads=1, **kw)  # builds the roads
        t = time.perf_counter()
        haulride.evaluate_designs(R, threads=1, **kw)
        _calibration[key] = (time.perf_counter() - t) / CHUNK_MULTIPLE
    return _calibration[key]


def chunk_size_for(chunk_s: float, threads: Optional[int] = 1, **kwargs: Any) -> int:
    """Designs per chunk so that one chunk takes about ``chunk_s`` seconds
    on ``threads`` threads (a multiple of :data:`CHUNK_MULTIPLE`)."""
    if not (isinstance(chunk_s, (int, float)) and math.isfinite(chunk_s) and chunk_s > 0):
        raise ValueError(f"chunk_s = {chunk_s!r} must be a positive number of seconds")
    per = seconds_per_design(**kwargs) / max(1, threads or 1)
    n = max(1, int(chunk_s / per))
    return max(CHUNK_MULTIPLE, (n // CHUNK_MULTIPLE) * CHUNK_MULTIPLE)


def evaluate_designs(
    X: Any,
    client: Any,
    chunk_s: float = 5.0,
    road_seeds: Union[int, Iterable[int]] = (1,),
    aggregate: str = "mean",
    cabin_objective: str = "unweighted",
    truck: Any = None,
    threads: Optional[int] = 1,
    *,
    chunk_size: Optional[int] = None,
    retries: int = 3,
    **kwargs: Any,
) -> Dict[str, Any]:
    """:func:`haulride.evaluate_designs` on a Dask cluster: same arguments,
    same result.

    Parameters
    ----------
    X, road_seeds, aggregate, cabin_objective, truck, and the keywords
    ``cvar_alpha``, ``fast``, ``truck_toml``, ``stroke_margin_mm`` :
        As :func:`haulride.evaluate_designs`.
    client : distributed.Client
        The cluster to run on.
    chunk_s : float
        Target wall time of one task (s); the designs per chunk come from a
        small calibration batch timed here (:func:`seconds_per_design`).
        Tasks of a few seconds keep the scheduler's overhead (a few ms per
        task) negligible.
    threads : int or None
        Threads per task (default 1: Dask runs one task per worker thread,
        so start workers with one thread per core); None: all cores of the
        worker's machine.
    chunk_size : int, optional
        Designs per chunk, instead of ``chunk_s``.
    retries : int
        Times Dask re-runs a task that raised (a lost worker's tasks are
        re-run anyway, up to the scheduler's ``allowed-failures``).
    """
    a = haulride._design_matrix(X)
    kw = dict(
        road_seeds=haulride._seeds(road_seeds),
        aggregate=aggregate,
        cabin_objective=cabin_objective,
        truck=haulride._path(truck, "truck"),
        threads=haulride._threads(threads),
        **kwargs,
    )
    # Checked here, so that bad input fails before anything is sent.
    check = _haulride.check_designs(a, kw["truck"], kw.get("truck_toml"))
    if check is not None:
        raise ValueError(check)
    n = a.shape[0]
    if n == 0:
        return haulride.evaluate_designs(a, **kw)
    if chunk_size is None:
        size = chunk_size_for(chunk_s, **kw)
    else:
        size = int(chunk_size)
        if size < 1:
            raise ValueError(f"chunk_size = {chunk_size} must be at least 1")
    chunks = [a[i : i + size] for i in range(0, n, size)]
    prefix = f"haulride-evaluate-{uuid.uuid4().hex}"
    futures = client.map(
        _evaluate_chunk,
        chunks,
        [kw] * len(chunks),
        key=[f"{prefix}-{i}" for i in range(len(chunks))],
        retries=retries,
        pure=False,
    )
    try:
        parts = client.gather(futures)
    finally:
        for f in futures:
            f.release()
    out: Dict[str, Any] = {
        "F": np.concatenate([p["F"] for p in parts]),
        "violation": np.concatenate([p["violation"] for p in parts]),
        "strokes": np.concatenate([p["strokes"] for p in parts]),
        "feasible": np.concatenate([p["feasible"] for p in parts]),
        "failure": [f for p in parts for f in p["failure"]],
    }
    return out


def optimize(
    client: Any,
    road_seeds: Union[int, Iterable[int], None] = None,
    pop: Optional[int] = None,
    gens: Optional[int] = None,
    seed: Optional[int] = None,
    out: Any = "out/optimize",
    resume: Any = None,
    *,
    aggregate: Optional[str] = None,
    cvar_alpha: Optional[float] = None,
    cabin_objective: Optional[str] = None,
    truck: Any = None,
    chunk_s: float = 5.0,
    threads: Optional[int] = 1,
    stop_after_gen: Optional[int] = None,
) -> Dict[str, Any]:
    """The paper's NSGA-II (the Rust one, generation by generation) with
    every generation's evaluations sent to the cluster.

    With one road seed the run is ``haulride optimize`` with the same
    ``pop``, ``gens``, ``seed``, ``--road-seed``, ``--cabin-objective`` and
    ``--truck``: the same files in ``out`` (``pareto.csv``,
    ``evaluations.csv``, ``history.csv``, ``checkpoint.json``, ``run.json``,
    ``keypoints.json``, ``keypoints.md``) and the same front, bit for bit;
    its checkpoint can be resumed by either. Several seeds optimise the
    objectives aggregated by ``aggregate`` (problem ``suspension-seeds``,
    resumable from Python only).

    Defaults for a new run: ``road_seeds=(1,)``, ``pop=400``, ``gens=30``,
    ``seed=1``, ``aggregate="mean"``, ``cvar_alpha=0.8``,
    ``cabin_objective="unweighted"``, the preset truck. ``client=None``
    evaluates locally. ``resume=DIR`` continues the run in DIR from its
    checkpoint (its settings are read from it): any of these settings given
    beside it must be the stored one, or ``ValueError`` names both. A CLI
    checkpoint with a training set of scenarios is refused (resume it with
    ``haulride optimize --resume``).
    Ctrl-C stops after the current generation with the files written
    (``KeyboardInterrupt``); resume later.

    Returns a dict: ``finished``, ``out``, and for a finished run the front
    sorted by objective 1: ``X`` (m, 8), ``F`` (m, 3), ``strokes`` (m, 4),
    and ``summary`` (the content of ``run.json``).
    """

    def batch(X: np.ndarray, scenario: Dict[str, Any]) -> Dict[str, Any]:
        if client is None:
            return haulride.evaluate_designs(X, fast=True, threads=None, **scenario)
        return evaluate_designs(X, client, chunk_s=chunk_s, threads=threads, fast=True, **scenario)

    r = _haulride.optimize(
        batch,
        haulride._path(out, "out"),
        haulride._path(resume, "resume"),
        None if road_seeds is None else haulride._seeds(road_seeds),
        aggregate,
        None if cvar_alpha is None else float(cvar_alpha),
        cabin_objective,
        haulride._path(truck, "truck"),
        None if pop is None else int(pop),
        None if gens is None else int(gens),
        None if seed is None else int(seed),
        stop_after_gen,
    )
    if "summary_json" in r:
        r["summary"] = json.loads(r.pop("summary_json"))
    return r


__all__ = ["CHUNK_MULTIPLE", "chunk_size_for", "evaluate_designs", "optimize", "seconds_per_design"]
