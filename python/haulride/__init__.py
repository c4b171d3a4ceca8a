"""haulride: a haul truck's hydropneumatic suspension from Python.

A layer over the Rust library (the same code as the ``haulride``
command-line tool): NumPy arrays in, typed results of NumPy arrays out.
Every computation releases the GIL and runs on the library's worker
threads; results do not depend on the thread count. Importing the package
computes nothing: the preset's :data:`BOUNDS` and :data:`REFERENCE_DESIGN`
are read on first use.

- :func:`evaluate_designs`: designs (n x 8) through the paper's
  optimisation scenario (empty truck at 30 km/h and loaded truck at
  20 km/h, 50 s each, start, lane change and brake) -> objectives,
  stroke-band violation, extreme strokes (:class:`Evaluation`).
- :func:`simulate`, :func:`road`, :func:`wbv`: one run, one ISO 8608 road,
  one ISO 2631-1 evaluation.
- :mod:`haulride.pymoo`: the problem for any pymoo algorithm.
- :mod:`haulride.distributed`: the same on a Dask cluster, and the paper's
  NSGA-II with its evaluations sent to the cluster.

Bad input raises :class:`InputError` (a ``ValueError``; a wrong type is an
:class:`InputTypeError`, also a ``TypeError``) naming the argument and what
is allowed; a valid input whose computation fails raises
:class:`SimulationError` (a ``RuntimeError``). See ``docs/python.md``.
"""

from __future__ import annotations

from typing import Any, Dict, Iterable, Optional, Tuple, Union

import numpy as np

from . import _args, _haulride
from ._args import InputTypeError
from .results import Evaluation, OptimizeResult, RoadProfile, Run, Vibration

__version__: str = _haulride.__version__

#: Bad input: an argument, a value in a file, a file that cannot be read
#: (a ``ValueError``).
InputError = _haulride.InputError
#: A valid input whose computation failed (a ``RuntimeError``).
SimulationError = _haulride.SimulationError

#: The eight decision variables, in optimiser order (units in the names).
DESIGN_KEYS: Tuple[str, ...] = tuple(_haulride.DESIGN_KEYS)
#: Unit of each decision variable.
DESIGN_UNITS: Tuple[str, ...] = tuple(_haulride.DESIGN_UNITS)
#: Each decision variable in words.
DESIGN_LABELS: Tuple[str, ...] = tuple(_haulride.DESIGN_LABELS)
#: The three objectives (columns of ``F``), with units.
OBJECTIVE_NAMES: Tuple[str, ...] = tuple(_haulride.OBJECTIVE_NAMES)
#: The four extreme strokes (columns of ``strokes``), mm.
STROKE_NAMES: Tuple[str, ...] = tuple(_haulride.STROKE_NAMES)
#: Objective value the optimiser gives a design that could not be simulated.
FAILED_OBJECTIVE: float = _haulride.FAILED_OBJECTIVE
#: Largest stroke margin (mm).
MAX_MARGIN_MM: float = _haulride.MAX_MARGIN_MM
#: Default stroke margin of several roads (mm); one road: 0.
SEVERAL_SCENARIOS_MARGIN_MM: float = _haulride.SEVERAL_SCENARIOS_MARGIN_MM
#: Most road seeds one call takes.
MAX_SEEDS: int = _haulride.MAX_SEEDS
#: CVaR level of ``aggregate="cvar"`` when ``cvar_alpha`` is not given.
DEFAULT_CVAR_ALPHA: float = _haulride.DEFAULT_CVAR_ALPHA

PathLike = Union[str, "os.PathLike[str]"]

AGGREGATES = '"mean", "cvar" or "worst"'
CABIN_OBJECTIVES = '"unweighted", "weighted" or "a_v"'
WEIGHTINGS = '"Wk", "Wd", "We", "Wf" or "none"'


def design_space(truck: Optional[PathLike] = None) -> Tuple[np.ndarray, np.ndarray]:
    """Bounds and reference design of a truck's eight strut parameters.

    Parameters
    ----------
    truck : path, optional
        Truck file (TOML); default: the built-in CAT 775 preset.

    Returns
    -------
    bounds : ndarray (8, 2)
        Lower and upper bound of each of :data:`DESIGN_KEYS` (kPa, kPa, L,
        L, mm, mm, mm, mm), from the truck file's ``[optimisation]``
        section.
    reference : ndarray (8,)
        The truck's own struts, the reference design R (same units).

    Raises
    ------
    InputError
        The truck file is missing (naming the path) or a value in it is
        out of range (naming the field).
    """
    b, r = _haulride.truck_design_space(truck=_args.path(truck, "truck"))
    b.setflags(write=False)
    r.setflags(write=False)
    return b, r


_preset: Dict[str, np.ndarray] = {}


def __getattr__(name: str) -> Any:
    # BOUNDS and REFERENCE_DESIGN of the preset, read on first use (PEP 562).
    if name in ("BOUNDS", "REFERENCE_DESIGN"):
        if not _preset:
            _preset["BOUNDS"], _preset["REFERENCE_DESIGN"] = design_space()
        return _preset[name]
    raise AttributeError(f"module 'haulride' has no attribute {name!r}")


def _design_matrix(X: Any) -> np.ndarray:
    return _args.design_matrix(X, DESIGN_KEYS)


def _seeds(road_seeds: Any) -> list:
    return _args.seeds(road_seeds)


def _path(p: Any, name: str) -> Optional[str]:
    return _args.path(p, name)


def _threads(threads: Any) -> Optional[int]:
    return _args.threads(threads)


def _options(
    road_seeds: Any,
    aggregate: Any,
    cabin_objective: Any,
    truck: Any,
    cvar_alpha: Any,
    truck_toml: Any,
    stroke_margin_mm: Any,
) -> Dict[str, Any]:
    """The scenario keywords of the native evaluation, checked."""
    return dict(
        road_seeds=_args.seeds(road_seeds),
        aggregate=_args.text(aggregate, "aggregate", AGGREGATES),
        cabin_objective=_args.text(cabin_objective, "cabin_objective", CABIN_OBJECTIVES),
        truck=_args.path(truck, "truck"),
        cvar_alpha=_args.real(cvar_alpha, "cvar_alpha", "0 <= cvar_alpha < 1"),
        truck_toml=_args.optional_text(truck_toml, "truck_toml", "a truck file's text (TOML)"),
        stroke_margin_mm=_args.optional_real(stroke_margin_mm, "stroke_margin_mm", f"0 to {MAX_MARGIN_MM} mm"),
    )


def evaluate_designs(
    X: Any,
    road_seeds: Union[int, Iterable[int]] = (1,),
    aggregate: str = "mean",
    cabin_objective: str = "unweighted",
    truck: Optional[PathLike] = None,
    threads: Optional[int] = None,
    *,
    cvar_alpha: float = DEFAULT_CVAR_ALPHA,
    fast: bool = True,
    truck_toml: Optional[str] = None,
    stroke_margin_mm: Optional[float] = None,
    control: Optional[str] = None,
    max_power_kw: Optional[float] = None,
    power_objective: bool = False,
    passive_keypoints: Optional[PathLike] = None,
) -> Evaluation:
    """Evaluates designs in the paper's optimisation scenario.

    Parameters
    ----------
    X : array (n, 8), or (n, 8 + k) with ``control``
        One design per row, columns :data:`DESIGN_KEYS` (kPa, kPa, L, L,
        mm, mm, mm, mm), each finite and inside :data:`BOUNDS` (the
        truck's ``[optimisation]`` bounds); with ``control``, the
        controller's ``k`` values follow in the order and bounds of
        :func:`control_variables`.
    road_seeds : int or sequence of int
        Road realisations (ISO 8608, the paper's level), from 1 to
        :data:`MAX_SEEDS` distinct seeds from 0 to 2**64 - 1; every design
        runs on each. One seed gives exactly ``haulride evaluate
        --road-seed S``.
    aggregate : {"mean", "cvar", "worst"}
        How the objectives over several seeds are combined, as ``haulride
        optimize --aggregate``: the mean, the conditional value at risk at
        ``cvar_alpha`` (the mean of the worst ``(1 - cvar_alpha) n`` seeds,
        a fractional seed counting with its fraction) or the largest. The
        violation is the worst over the seeds, the strokes their envelope.
    cabin_objective : {"unweighted", "weighted", "a_v"}
        Objective 1: the paper's RMS vertical acceleration at the cabin CG,
        the ISO 2631-1 Wk-weighted a_w at the driver seat, or the ISO 2631-1
        three-axis vector sum a_v at the seat (m/s^2).
    truck : path, optional
        Truck file (TOML); default: the built-in CAT 775 preset.
    threads : int, optional
        Worker threads, 1 to 1024; None: all cores. The numbers do not
        depend on it.
    cvar_alpha : float
        CVaR level, 0 <= cvar_alpha < 1 (default 0.8).
    fast : bool
        True (default): the batched SIMD path of ``haulride optimize``, the
        fastest kernel of this CPU, bit for bit the numbers of ``haulride
        evaluate`` and of ``pareto.csv`` on this machine. False: the scalar
        reference path (one unfused ``f64`` lane), within 1e-9 relative of
        the fused SIMD kernels (bit for bit with the unfused ones).
    truck_toml : str, optional
        The truck file's text instead of ``truck``.
    stroke_margin_mm : float, optional
        Safety margin inside the stroke band at both ends (mm, 0 to
        :data:`MAX_MARGIN_MM`), held on every seed. None (default): 0 for
        one seed, :data:`SEVERAL_SCENARIOS_MARGIN_MM` for several, as
        ``haulride optimize --road-seeds``.
    control : {None, "passive", "semi-active", "active"}
        Controlled struts, as ``haulride optimize --control``: the designs
        run with the truck file's ``[control]`` hardware by the
        optimiser's controlled path, with its tyre lift-off constraint (no
        more lift-off on a road than the reference passive design) and,
        for the active strut, its power limit. The controlled path has one
        kernel: ``fast`` does not apply to it. None or "passive": the
        passive struts.
    max_power_kw : float, optional
        Limit of the truck's mean pump power (kW, above 0; active only),
        as ``--max-power-kw``; default 30 kW, none with
        ``power_objective``.
    power_objective : bool
        The mean pump power is a fourth objective instead of a limit
        (active only), as ``--power-objective``.
    passive_keypoints : path, optional
        A passive run's ``keypoints.json``: its point O is the lift-off
        reference (default: the truck's own struts R), as
        ``--passive-keypoints``.

    Returns
    -------
    Evaluation
        ``F`` (n, 3: m/s^2, deg, deg), ``violation`` (n, m),
        ``constraint`` (n, m), ``strokes`` (n, 4, mm), ``feasible`` (n,),
        ``failure`` (per design None or why it could not be simulated; its
        ``F`` is then inf and its strokes NaN); with ``control`` also
        ``liftoff_s_per_road`` (n, s) and ``mean_power_kw`` (n, kW).

    Raises
    ------
    InputError
        A wrong shape, a NaN or inf, a value out of bounds (naming the row
        and the design key), an unknown option (naming it and the allowed
        values), a missing or invalid truck file (naming the path and the
        field). A wrong type is an :class:`InputTypeError`.
    """
    ckw = _control_options(control, max_power_kw, power_objective, passive_keypoints)
    kind = ckw["control"]
    keys = DESIGN_KEYS if kind in (None, "passive") else control_keys(kind)
    a = _args.design_matrix(X, keys)
    kw = _options(road_seeds, aggregate, cabin_objective, truck, cvar_alpha, truck_toml, stroke_margin_mm)
    d = _haulride.evaluate_designs(a, threads=_threads(threads), fast=_args.boolean(fast, "fast"), **kw, **ckw)
    return Evaluation._from_native(d)


CONTROL_KINDS = 'None, "passive", "semi-active" or "active"'


def _control_options(control: Any, max_power_kw: Any, power_objective: Any, passive_keypoints: Any) -> Dict[str, Any]:
    """The control keywords of the native evaluation, checked."""
    kind = _args.optional_text(control, "control", CONTROL_KINDS)
    if kind not in (None, "passive", "semi-active", "active"):
        raise InputError(f"control = {kind!r} must be {CONTROL_KINDS}")
    return dict(
        control=kind,
        max_power_kw=_args.optional_real(max_power_kw, "max_power_kw", "above 0 kW"),
        power_objective=_args.boolean(power_objective, "power_objective"),
        passive_keypoints=_args.path(passive_keypoints, "passive_keypoints"),
    )


def control_variables(kind: str) -> Tuple[Dict[str, Any], ...]:
    """The controller's decision variables of a controlled strut.

    Parameters
    ----------
    kind : {"semi-active", "active"}
        The controlled strut.

    Returns
    -------
    tuple of dict
        Per variable, in the order of the columns after the eight strut
        values: ``key``, ``unit``, ``label`` and ``bounds`` (lower, upper),
        the ranges ``haulride optimize --control`` searches.

    Raises
    ------
    InputError
        An unknown kind, or "passive" (no controller variables).
    """
    kind = _args.text(kind, "kind", '"semi-active" or "active"')
    return tuple(
        dict(key=k, unit=u, label=label, bounds=(lo, hi))
        for k, u, label, lo, hi in _haulride.control_variables(kind)
    )


def control_keys(kind: str) -> Tuple[str, ...]:
    """The columns of a controlled design: :data:`DESIGN_KEYS`, then the
    keys of :func:`control_variables`."""
    return DESIGN_KEYS + tuple(v["key"] for v in control_variables(kind))


def _design_dict(design: Any) -> Optional[Dict[str, float]]:
    if design is None:
        return None
    allowed = f"a dict of design keys ({', '.join(DESIGN_KEYS)}) or 8 values"
    if isinstance(design, dict):
        out = {}
        for k, v in design.items():
            if not isinstance(k, str):
                raise _args.type_error("design key", f"a str, one of {', '.join(DESIGN_KEYS)}", k)
            out[k] = _args.real(v, f"design[{k!r}]", "a finite number")
        return out
    try:
        a = np.asarray(design, dtype=np.float64)
    except (TypeError, ValueError):
        raise _args.type_error("design", allowed, design) from None
    if a.shape != (len(DESIGN_KEYS),):
        raise InputError(f"design must be {allowed}, got shape {a.shape}")
    for k, v in zip(DESIGN_KEYS, a.tolist()):
        _args.real(v, f"design[{k!r}]", "a finite number")
    return dict(zip(DESIGN_KEYS, a.tolist()))


def _load(load: Any) -> str:
    if isinstance(load, (int, float, np.integer, np.floating)) and not isinstance(load, (bool, np.bool_)):
        return repr(_args.real(load, "load", "a payload in tonnes from 0 to 1000"))
    return _args.text(load, "load", '"empty", "loaded" or a payload in tonnes such as 32')


def simulate(
    load: Union[str, float] = "empty",
    speed_kmh: float = 30.0,
    duration_s: float = 50.0,
    road_seed: int = 1,
    design: Any = None,
    *,
    road_class: Optional[str] = None,
    gd0_m3: Optional[float] = None,
    road_file: Optional[PathLike] = None,
    manoeuvres: str = "none",
    dt: float = 1e-3,
    output_hz: float = 200.0,
    truck: Optional[PathLike] = None,
    weighting: str = "Wk",
    exposure_h: float = 8.0,
    point: str = "seat",
) -> Run:
    """One run of the truck on a road, as ``haulride simulate``.

    Parameters
    ----------
    load : str or float
        ``"empty"``, ``"loaded"`` (or ``"full"``) or a payload in tonnes
        (0 to 1000), as a number or its text such as ``"32"``.
    speed_kmh : float
        Cruise speed (km/h), above 0 and at most 144.
    duration_s : float
        Simulated time (s), above 0 and at most 1e5.
    road_seed : int
        Seed of the generated road, 0 to 2**64 - 1.
    design : dict or array (8,), optional
        Strut design put into the truck: a dict of any of
        :data:`DESIGN_KEYS` (kPa, L, mm) or 8 values, each finite; default
        the truck's own (R).
    road_class : str, optional
        ISO 8608 class letter A-H.
    gd0_m3 : float, optional
        ISO 8608 level G_d(n0) (m^3), above 0 and at most 1. Default (no
        class, level or file): the paper's 2000e-6 m^3.
    road_file : path, optional
        A measured profile CSV (distance_m,left_m,right_m) instead of a
        generated road.
    manoeuvres : str
        ``"none"``, ``"standard"`` or a comma list such as
        ``"start,brake"``.
    dt : float
        Integration step (s), above 0 and at most 0.01.
    output_hz : float
        Sample rate of the series (Hz), above 0 and at most ``1 / dt``.
    truck : path, optional
        Truck file (TOML); default the built-in CAT 775 preset.
    weighting : {"Wk", "Wd", "We", "Wf", "none"}
        ISO 2631-1 frequency weighting of the vertical acceleration.
    exposure_h : float
        Daily exposure (h), above 0 and at most 24.
    point : {"seat", "cg"}
        Where the acceleration is evaluated: the driver seat or the cabin
        CG.

    Returns
    -------
    Run
        The time series at ``output_hz`` (``time`` s, ``q`` m and rad,
        ``stroke`` m, ``gas_pressure`` Pa, forces N, ...), ``cabin_accel``
        and ``seat_accel`` (m/s^2) at every integration step, and
        ``summary``: what ``haulride simulate --json`` prints.

    Raises
    ------
    InputError
        An argument out of range or of the wrong type (naming it and the
        allowed values), a missing file (naming the path).
    SimulationError
        No static equilibrium, or a run that became non-finite.
    """
    d = _haulride.simulate(
        load=_load(load),
        speed_kmh=_args.real(speed_kmh, "speed_kmh", "km/h, above 0 and at most 144"),
        duration_s=_args.real(duration_s, "duration_s", "s, above 0"),
        road_seed=_args.integer(road_seed, "road_seed", 0, _args.SEED_MAX),
        road_class=_args.optional_text(road_class, "road_class", "an ISO 8608 class letter A-H"),
        gd0_m3=_args.optional_real(gd0_m3, "gd0_m3", "m^3, above 0 and at most 1"),
        road_file=_args.path(road_file, "road_file"),
        manoeuvres=_args.text(manoeuvres, "manoeuvres", '"none", "standard" or a list such as "start,brake"'),
        dt=_args.real(dt, "dt", "s, above 0 and at most 0.01"),
        output_hz=_args.real(output_hz, "output_hz", "Hz, above 0 and at most 1 / dt"),
        design=_design_dict(design),
        truck=_args.path(truck, "truck"),
        weighting=_args.text(weighting, "weighting", WEIGHTINGS),
        exposure_h=_args.real(exposure_h, "exposure_h", "h, above 0 and at most 24"),
        point=_args.text(point, "point", '"seat" or "cg"'),
    )
    return Run(**d)


def road(
    road_class: Optional[str] = None,
    gd0_m3: Optional[float] = None,
    seed: int = 1,
    length_m: float = 1000.0,
    *,
    road_file: Optional[PathLike] = None,
    truck: Optional[PathLike] = None,
) -> RoadProfile:
    """An ISO 8608 road profile, generated or read from a CSV, as
    ``haulride road``.

    Parameters
    ----------
    road_class : str, optional
        ISO 8608 class letter A-H.
    gd0_m3 : float, optional
        ISO 8608 level G_d(n0) (m^3), above 0 and at most 1; default (no
        class, level or file) the paper's 2000e-6 m^3.
    seed : int
        Seed of the generated road, 0 to 2**64 - 1.
    length_m : float
        Road length (m), above 0 and at most 400 000.
    road_file : path, optional
        A measured profile CSV (distance_m,left_m,right_m) instead.
    truck : path, optional
        Truck file (TOML) whose track width sets the two tracks; default
        the CAT 775 preset.

    Returns
    -------
    RoadProfile
        ``distance``, ``left``, ``right`` (m, on a uniform grid ``dx_m``),
        ``length_m``, ``source``, ``requested_gd0_m3`` (m^3), ``fitted``
        (the level and waviness fitted to the profile's PSD),
        ``road_import`` (for a file: stationing, the offset and grade
        removed, the fade-in; None for a generated road) and ``warnings``.

    Raises
    ------
    InputError
        An argument out of range, both a class and a level, a missing or
        malformed road file (naming the path, line and column).
    """
    d = _haulride.road(
        road_class=_args.optional_text(road_class, "road_class", "an ISO 8608 class letter A-H"),
        gd0_m3=_args.optional_real(gd0_m3, "gd0_m3", "m^3, above 0 and at most 1"),
        road_file=_args.path(road_file, "road_file"),
        seed=_args.integer(seed, "seed", 0, _args.SEED_MAX),
        length_m=_args.real(length_m, "length_m", "m, above 0 and at most 400000"),
        truck=_args.path(truck, "truck"),
    )
    return RoadProfile(**d)


def wbv(signal: Any, fs: float, weighting: str = "Wk", exposure_h: float = 8.0) -> Vibration:
    """ISO 2631-1 evaluation of an acceleration record, as ``haulride wbv``.

    Parameters
    ----------
    signal : array (n,)
        Acceleration (m/s^2; rad/s^2 for ``We``), at least 2 s of finite
        samples that vary (a dead or DC-only channel is refused).
    fs : float
        Sampling rate (Hz), above 0 and at most 1e6.
    weighting : {"Wk", "Wd", "We", "Wf", "none"}
        ISO 2631-1 frequency weighting; ``Wd`` (horizontal seat axes)
        applies the axis factor 1.4 to the health values.
    exposure_h : float
        Daily exposure (h), above 0 and at most 24.

    Returns
    -------
    Vibration
        A dict (typed): the weighted r.m.s. ``a_w_mps2``, ``mtvv_mps2``,
        ``vdv_mps175``, the crest factor, the health zone for
        ``exposure_h`` hours a day, ``a8_mps2`` and the rest of ``haulride
        wbv --json``.

    Raises
    ------
    InputError
        A signal that is not one-dimensional, too short, constant or not
        finite; an argument out of range.
    """
    a = np.asarray(signal)
    if a.dtype.kind not in "biuf":
        raise InputTypeError(f"signal must hold real numbers (m/s^2), not dtype {a.dtype}")
    if a.ndim != 1:
        raise InputError(f"signal has shape {a.shape}, but it must be one-dimensional")
    return _haulride.wbv(
        np.ascontiguousarray(a, dtype=np.float64),
        fs=_args.real(fs, "fs", "Hz, above 0 and at most 1e6"),
        weighting=_args.text(weighting, "weighting", WEIGHTINGS),
        exposure_h=_args.real(exposure_h, "exposure_h", "h, above 0 and at most 24"),
    )


__all__ = [
    "BOUNDS",
    "CONTROL_KINDS",
    "DEFAULT_CVAR_ALPHA",
    "DESIGN_KEYS",
    "DESIGN_LABELS",
    "DESIGN_UNITS",
    "Evaluation",
    "FAILED_OBJECTIVE",
    "InputError",
    "InputTypeError",
    "MAX_MARGIN_MM",
    "MAX_SEEDS",
    "OBJECTIVE_NAMES",
    "OptimizeResult",
    "REFERENCE_DESIGN",
    "RoadProfile",
    "Run",
    "SEVERAL_SCENARIOS_MARGIN_MM",
    "STROKE_NAMES",
    "SimulationError",
    "Vibration",
    "control_keys",
    "control_variables",
    "design_space",
    "evaluate_designs",
    "road",
    "simulate",
    "wbv",
]
