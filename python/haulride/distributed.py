"""haulride on a Dask ``distributed`` cluster.

The user brings the cluster and its ``Client`` (a ``LocalCluster``,
dask-jobqueue's ``SLURMCluster``, a Kubernetes cluster...); haulride cuts
the designs into chunks of a few seconds of work each, sends them with
``client.map`` and gathers the results in order. A chunk is a pure
function of its rows (each design's numbers depend only on the design and
the scenario), so a chunk that Dask re-runs after losing a worker gives the
same numbers: the result equals :func:`haulride.evaluate_designs`, field
for field.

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
from typing import Any, Callable, Dict, Iterable, List, Optional, Union

import numpy as np

import haulride
from haulride import _args, _haulride
from haulride.results import Evaluation, OptimizeResult

#: Chunk sizes are multiples of this many designs, so the batched path
#: groups designs into SIMD lanes exactly as a local call does.
CHUNK_MULTIPLE = 8

_calibration: Dict[Any, float] = {}


def _evaluate_chunk(X: np.ndarray, kwargs: Dict[str, Any]) -> Dict[str, Any]:
    """The task run on a worker: one chunk through the local evaluation."""
    return _haulride.evaluate_designs(X, **kwargs)


def _evaluate_study_chunk(X: np.ndarray, kwargs: Dict[str, Any]) -> Dict[str, Any]:
    """The task of :func:`optimize`: one chunk through the study's problem."""
    return _haulride.evaluate_study(X, **kwargs)


def _timed(run: Callable[[np.ndarray], Any], R: np.ndarray) -> float:
    run(R[:1])  # builds the roads
    t = time.perf_counter()
    run(R)
    return (time.perf_counter() - t) / len(R)


def seconds_per_design(**kwargs: Any) -> float:
    """Measured wall time of one design on one thread.

    Parameters
    ----------
    **kwargs
        Options of :func:`haulride.evaluate_designs` (``threads`` is
        ignored).

    Returns
    -------
    float
        Seconds per design, from a calibration batch of
        :data:`CHUNK_MULTIPLE` copies of the reference design run here
        (cached per option set; the road of each seed is generated before
        timing).
    """
    kw = {k: v for k, v in kwargs.items() if k != "threads"}
    kw = {
        **haulride._options(
            kw.pop("road_seeds", (1,)),
            kw.pop("aggregate", "mean"),
            kw.pop("cabin_objective", "unweighted"),
            kw.pop("truck", None),
            kw.pop("cvar_alpha", haulride.DEFAULT_CVAR_ALPHA),
            kw.pop("truck_toml", None),
            kw.pop("stroke_margin_mm", None),
        ),
        "fast": _args.boolean(kw.pop("fast", True), "fast"),
    }
    key = json.dumps(kw, sort_keys=True, default=str)
    if key not in _calibration:
        _, r = _haulride.truck_design_space(truck=kw["truck"], truck_toml=kw["truck_toml"])
        R = np.repeat(r[None, :], CHUNK_MULTIPLE, axis=0)
        _calibration[key] = _timed(lambda x: _haulride.evaluate_designs(x, threads=1, **kw), R)
    return _calibration[key]


def _chunk_size(chunk_s: Any, per_design_s: float, threads: Optional[int]) -> int:
    per = per_design_s / max(1, threads or 1)
    n = max(1, int(chunk_s / per))
    return max(CHUNK_MULTIPLE, (n // CHUNK_MULTIPLE) * CHUNK_MULTIPLE)


def _check_chunk_s(chunk_s: Any) -> float:
    ok = isinstance(chunk_s, (int, float)) and not isinstance(chunk_s, bool)
    if not (ok and math.isfinite(chunk_s) and chunk_s > 0):
        raise haulride.InputError(f"chunk_s = {chunk_s!r} must be a positive number of seconds")
    return float(chunk_s)


def chunk_size_for(chunk_s: float, threads: Optional[int] = 1, **kwargs: Any) -> int:
    """Designs per chunk for a target wall time per chunk.

    Parameters
    ----------
    chunk_s : float
        Target wall time of one chunk (s), above 0.
    threads : int or None
        Threads per task (None: all cores of a worker, counted as one).
    **kwargs
        Options of :func:`haulride.evaluate_designs`.

    Returns
    -------
    int
        Designs per chunk, a multiple of :data:`CHUNK_MULTIPLE`, so that
        one chunk takes about ``chunk_s`` seconds.
    """
    chunk_s = _check_chunk_s(chunk_s)
    return _chunk_size(chunk_s, seconds_per_design(**kwargs), _args.threads(threads))


def _map(client: Any, task: Callable, a: np.ndarray, kw: Dict[str, Any], size: int, retries: int) -> Evaluation:
    """``task`` over chunks of ``size`` rows of ``a`` on the cluster, joined
    in order."""
    chunks = [a[i : i + size] for i in range(0, a.shape[0], size)]
    prefix = f"haulride-evaluate-{uuid.uuid4().hex}"
    futures = client.map(
        task,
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
    return Evaluation.concat([Evaluation._from_native(p) for p in parts])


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
    cvar_alpha: float = haulride.DEFAULT_CVAR_ALPHA,
    fast: bool = True,
    truck_toml: Optional[str] = None,
    stroke_margin_mm: Optional[float] = None,
) -> Evaluation:
    """:func:`haulride.evaluate_designs` on a Dask cluster: same arguments,
    same result.

    Parameters
    ----------
    X, road_seeds, aggregate, cabin_objective, truck, cvar_alpha, fast, truck_toml, stroke_margin_mm
        As :func:`haulride.evaluate_designs`.
    client : distributed.Client
        The cluster to run on.
    chunk_s : float
        Target wall time of one task (s), above 0; the designs per chunk
        come from a small calibration batch timed here
        (:func:`seconds_per_design`). Tasks of a few seconds keep the
        scheduler's overhead (a few ms per task) negligible.
    threads : int or None
        Threads per task, 1 to 1024 (default 1: Dask runs one task per
        worker thread, so start workers with one thread per core); None:
        all cores of the worker's machine.
    chunk_size : int, optional
        Designs per chunk (1 or more), instead of ``chunk_s``.
    retries : int
        Times Dask re-runs a task that raised, 0 or more (a lost worker's
        tasks are re-run anyway, up to the scheduler's
        ``allowed-failures``).

    Returns
    -------
    Evaluation
        The fields of :func:`haulride.evaluate_designs`, equal to a local
        call's.

    Raises
    ------
    InputError
        Bad input, found here before anything is sent to the cluster.
    """
    if client is None:
        raise _args.type_error("client", "a distributed.Client (use haulride.evaluate_designs without one)", client)
    client = _args.client(client)
    a = haulride._design_matrix(X)
    kw = haulride._options(road_seeds, aggregate, cabin_objective, truck, cvar_alpha, truck_toml, stroke_margin_mm)
    kw["fast"] = _args.boolean(fast, "fast")
    kw["threads"] = _args.threads(threads)
    retries = _args.integer(retries, "retries", 0)
    # Checked here, so that bad input fails before anything is sent.
    check = _haulride.check_designs(a, truck=kw["truck"], truck_toml=kw["truck_toml"])
    if check is not None:
        raise haulride.InputError(check)
    if a.shape[0] == 0:
        return Evaluation._from_native(_haulride.evaluate_designs(a, **kw))
    if chunk_size is None:
        chunk_s = _check_chunk_s(chunk_s)
        size = _chunk_size(chunk_s, seconds_per_design(**kw), kw["threads"])
    else:
        size = _args.integer(chunk_size, "chunk_size", 1)
    return _map(client, _evaluate_chunk, a, kw, size, retries)


def optimize(
    client: Any,
    road_seeds: Union[int, Iterable[int], None] = None,
    pop: Optional[int] = None,
    gens: Optional[int] = None,
    seed: Optional[int] = None,
    out: Any = None,
    resume: Any = None,
    *,
    aggregate: Optional[str] = None,
    cvar_alpha: Optional[float] = None,
    stroke_margin_mm: Optional[float] = None,
    cabin_objective: Optional[str] = None,
    truck: Any = None,
    chunk_s: float = 5.0,
    threads: Optional[int] = 1,
    stop_after_gen: Optional[int] = None,
    force: bool = False,
    holdout_seeds: Union[int, Iterable[int], None] = None,
    yes: bool = False,
) -> OptimizeResult:
    """The paper's NSGA-II (the Rust one, generation by generation) with
    every generation's evaluations sent to the cluster.

    The run is ``haulride optimize`` with the same options: the same files
    in ``out`` (``pareto.csv``, ``evaluations.csv``, ``history.csv``,
    ``checkpoint.json``, ``run.json``, ``keypoints.json``,
    ``keypoints.md``), the same front bit for bit and the same checkpoint,
    which either side resumes: ``haulride optimize --resume DIR`` finishes
    a run started here, and ``resume=DIR`` finishes a CLI run (one road or
    a training set of roads or scenarios).

    Parameters
    ----------
    client : distributed.Client or None
        The cluster; None evaluates here, on all cores.
    road_seeds : int or sequence of int, optional
        Training roads (``--road-seed S`` for one, ``--road-seeds`` for
        several: a raced training set whose objectives are combined by
        ``aggregate``); default ``(1,)``.
    holdout_seeds : int or sequence of int, optional
        Roads of the held-out check of the key points (``--holdout-seeds``),
        none a training seed; default 20 seeds from 1001.
    pop, gens, seed : int, optional
        Population (default 400), generations counting the initial
        population (default 30) and the optimiser's seed (default 1).
    out : path, optional
        Folder of a new run (default ``out/optimize``); it must be new or
        empty unless ``force=True``.
    resume : path, optional
        Continue the run in this folder from its checkpoint; any option
        given beside it must be the stored one.
    aggregate : {"mean", "cvar", "worst"}, optional
        As :func:`haulride.evaluate_designs` (default ``"mean"``).
    cvar_alpha : float, optional
        CVaR level, 0 <= cvar_alpha < 1 (default 0.8).
    stroke_margin_mm : float, optional
        Stroke margin (mm, 0 to 100); default 0 for one road, 3 for
        several.
    cabin_objective : {"unweighted", "weighted", "a_v"}, optional
        Objective 1 (default ``"unweighted"``).
    truck : path, optional
        Truck file (TOML); default the preset.
    chunk_s : float
        Target wall time of one cluster task (s).
    threads : int or None
        Threads per task on the cluster (default 1).
    stop_after_gen : int, optional
        Stop (as if interrupted) after this generation, 1 or more.
    force : bool
        Replace whatever ``out`` holds.
    yes : bool
        Start a new run whose estimate (printed on standard error: truck
        runs, seconds of driving, drive-table memory) passes the documented
        limits (docs/reliability.md, "Budgets"); by default it is refused.

    Returns
    -------
    OptimizeResult
        ``finished``, ``out``, and for a finished run the front sorted by
        objective 1: ``X`` (m, 8), ``F`` (m, 3: m/s^2, deg, deg),
        ``strokes`` (m, 4, mm) and ``summary`` (the content of
        ``run.json``).

    Raises
    ------
    InputError
        A bad option (naming it and the allowed values), an ``out`` folder
        holding another run, an option beside ``resume`` that contradicts
        the checkpoint (naming both values), an unreadable checkpoint, an
        estimate past the limits without ``yes=True`` (naming the argument).
    KeyboardInterrupt
        Ctrl-C: the run stops after the current generation with its files
        written; resume it later.
    """
    client = _args.client(client)
    chunk_s = _check_chunk_s(chunk_s)
    task_threads = _args.threads(threads)

    def batch(X: np.ndarray, scenario: Dict[str, Any]) -> Any:
        if client is None:
            return _haulride.evaluate_study(X, threads=None, **scenario)
        if X.shape[0] == 0:
            return _haulride.evaluate_study(X, threads=task_threads, **scenario)
        key = ("study", scenario["study"])
        if key not in _calibration:
            _, r = _haulride.truck_design_space(truck_toml=json.loads(scenario["study"])["truck_toml"])
            R = np.repeat(r[None, :], CHUNK_MULTIPLE, axis=0)
            _calibration[key] = _timed(lambda x: _haulride.evaluate_study(x, threads=1, **scenario), R)
        size = _chunk_size(chunk_s, _calibration[key], task_threads)
        return _map(client, _evaluate_study_chunk, X, {**scenario, "threads": task_threads}, size, 3)

    r = _haulride.optimize(
        batch,
        out=_args.path(out, "out"),
        resume=_args.path(resume, "resume"),
        force=_args.boolean(force, "force"),
        road_seeds=None if road_seeds is None else _args.seeds(road_seeds),
        holdout_seeds=None if holdout_seeds is None else _args.seeds(holdout_seeds, "holdout_seeds"),
        aggregate=_args.optional_text(aggregate, "aggregate", haulride.AGGREGATES),
        cvar_alpha=_args.optional_real(cvar_alpha, "cvar_alpha", "0 <= cvar_alpha < 1"),
        stroke_margin_mm=_args.optional_real(stroke_margin_mm, "stroke_margin_mm", "0 to 100 mm"),
        cabin_objective=_args.optional_text(cabin_objective, "cabin_objective", haulride.CABIN_OBJECTIVES),
        truck=_args.path(truck, "truck"),
        pop=_args.optional_integer(pop, "pop", 1),
        gens=_args.optional_integer(gens, "gens", 1),
        seed=_args.optional_integer(seed, "seed", 0, _args.SEED_MAX),
        stop_after_gen=_args.optional_integer(stop_after_gen, "stop_after_gen", 1),
        yes=_args.boolean(yes, "yes"),
    )
    return OptimizeResult(**r)


__all__: List[str] = ["CHUNK_MULTIPLE", "chunk_size_for", "evaluate_designs", "optimize", "seconds_per_design"]
