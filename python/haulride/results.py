"""The results of the package as typed objects: dataclasses of NumPy
arrays (and, for the summaries the command line prints as JSON, plain
dicts). Each also reads like the dict it replaces: ``r["F"]`` is ``r.F``,
and ``keys()``, ``items()``, ``in`` and ``get`` work on its fields."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any, Dict, Iterator, List, Optional, Sequence, Tuple

import numpy as np

try:  # Python >= 3.11, or typing_extensions where installed
    from typing import TypedDict
except ImportError:  # pragma: no cover
    from typing_extensions import TypedDict  # type: ignore


class _Fields:
    """Dict-style access to a dataclass's fields."""

    def keys(self) -> List[str]:
        return [f.name for f in dataclasses.fields(self)]  # type: ignore[arg-type]

    def __getitem__(self, key: str) -> Any:
        if key in self.keys():
            return getattr(self, key)
        raise KeyError(key)

    def __contains__(self, key: object) -> bool:
        return key in self.keys()

    def __iter__(self) -> Iterator[str]:
        return iter(self.keys())

    def get(self, key: str, default: Any = None) -> Any:
        return getattr(self, key) if key in self.keys() else default

    def items(self) -> List[Tuple[str, Any]]:
        return [(k, getattr(self, k)) for k in self.keys()]


@dataclass(frozen=True, eq=False)
class Evaluation(_Fields):
    """Designs through the optimisation scenario, one row per design.

    Attributes
    ----------
    F : ndarray (n, 3)
        RMS cabin acceleration (m/s^2; what objective 1 measures is the
        ``cabin_objective``), chassis roll RMS (deg), chassis pitch RMS
        (deg); columns :data:`haulride.OBJECTIVE_NAMES`. ``inf`` for a
        design that could not be simulated.
    violation : ndarray (n,)
        Stroke-band violation (m), 0 when the struts stay inside the band
        (less the stroke margin) on every road.
    constraint : ndarray (n,)
        The optimiser's constraint (m): the violation, a failed run's
        penalty instead of ``inf``, plus the penalty of a run beyond the
        model's small-angle validity; what ``haulride optimize`` and the
        pymoo problem use as ``G``.
    strokes : ndarray (n, 4)
        Max front, max rear, min front, min rear strut stroke (mm), the
        envelope over the roads; columns :data:`haulride.STROKE_NAMES`;
        NaN when a run failed.
    feasible : ndarray (n,) of bool
        Whether the design keeps the stroke band on every road.
    failure : list of (str or None)
        Per design, why it could not be simulated, or None.
    liftoff_s_per_road : ndarray (n,) or None
        Controlled struts only: the mean tyre lift-off time per road (s).
        With controlled struts the violation also counts the lift-off
        beyond the reference's, the constraint also the power beyond the
        limit, and ``feasible`` means every constraint holds.
    mean_power_kw : ndarray (n,) or None
        Controlled struts only: the truck's mean pump power (kW, 0 for
        semi-active struts), the mean over the roads.
    """

    F: np.ndarray
    violation: np.ndarray
    constraint: np.ndarray
    strokes: np.ndarray
    feasible: np.ndarray
    failure: List[Optional[str]]
    liftoff_s_per_road: Optional[np.ndarray] = None
    mean_power_kw: Optional[np.ndarray] = None

    def keys(self) -> List[str]:
        """The fields, without the controlled struts' fields of a passive
        evaluation."""
        return [f.name for f in dataclasses.fields(self) if getattr(self, f.name) is not None]

    def __len__(self) -> int:
        return len(self.violation)

    @classmethod
    def _from_native(cls, d: Dict[str, Any]) -> "Evaluation":
        return cls(**{f.name: d[f.name] for f in dataclasses.fields(cls) if f.name in d})

    @classmethod
    def concat(cls, parts: Sequence["Evaluation"]) -> "Evaluation":
        """The evaluations of consecutive chunks of designs as one, every
        field joined in order."""
        fields = {}
        for f in dataclasses.fields(cls):
            if f.name == "failure":
                fields[f.name] = [x for p in parts for x in p.failure]
            elif any(getattr(p, f.name) is None for p in parts):
                fields[f.name] = None
            else:
                fields[f.name] = np.concatenate([getattr(p, f.name) for p in parts])
        return cls(**fields)


@dataclass(frozen=True, eq=False)
class Run(_Fields):
    """One simulated run (:func:`haulride.simulate`).

    Attributes
    ----------
    time : ndarray (n,)
        Sample times (s) at ``output_hz``.
    distance : ndarray (n,)
        Distance travelled (m).
    speed : ndarray (n,)
        Forward speed (m/s).
    manoeuvre_accel : ndarray (n, 2)
        Commanded longitudinal and lateral acceleration (m/s^2).
    q, q_dot, q_ddot : ndarray (n, 10)
        Every degree of freedom about static equilibrium: positions (m,
        rad), velocities (m/s, rad/s), accelerations (m/s^2, rad/s^2);
        columns ``dof_names``.
    stroke : ndarray (n, 4)
        Strut strokes (m), columns ``strut_names``.
    gas_pressure : ndarray (n, 4)
        Strut gas pressures (Pa).
    strut_force, tyre_force : ndarray (n, 4), (n, 6)
        Strut and tyre forces (N), columns ``strut_names``, ``tyre_names``.
    road : ndarray (n, 4)
        Road height under each wheel track point (m).
    full_rate_hz : float
        Integration rate (Hz) of ``cabin_accel`` and ``seat_accel``.
    cabin_accel, seat_accel : ndarray
        Vertical acceleration at the cabin CG and at the seat point
        (m/s^2), at every integration step.
    pan_accel, seat_compression : ndarray or None
        With the truck's suspended seat (``[seat]``): the seat pan's
        absolute vertical acceleration (m/s^2) and the seat suspension's
        compression (m) at every integration step; None without a seat.
    dof_names, strut_names, tyre_names : list of str
        Column names.
    summary : dict
        What ``haulride simulate --json`` prints: the truck, load, speed,
        road, the run summary (``summary``), the ISO 2631-1 evaluation
        (``wbv``, or None with the reason in ``wbv_not_evaluated``) and,
        with a suspended seat, ``seat``: ISO 2631-1 at the floor under the
        seat and at its pan, the SEAT value, travel and end stops (None
        without a seat or on a run too short to evaluate).
    """

    time: np.ndarray
    distance: np.ndarray
    speed: np.ndarray
    manoeuvre_accel: np.ndarray
    q: np.ndarray
    q_dot: np.ndarray
    q_ddot: np.ndarray
    stroke: np.ndarray
    gas_pressure: np.ndarray
    strut_force: np.ndarray
    tyre_force: np.ndarray
    road: np.ndarray
    full_rate_hz: float
    cabin_accel: np.ndarray
    seat_accel: np.ndarray
    pan_accel: Optional[np.ndarray]
    seat_compression: Optional[np.ndarray]
    dof_names: List[str]
    strut_names: List[str]
    tyre_names: List[str]
    summary: Dict[str, Any]


@dataclass(frozen=True, eq=False)
class RoadProfile(_Fields):
    """A road profile (:func:`haulride.road`).

    Attributes
    ----------
    distance, left, right : ndarray (n,)
        Distance along the road and the left and right track heights (m),
        on a uniform grid.
    dx_m, length_m : float
        Grid spacing and length (m).
    source : str
        Where the road comes from, in words.
    requested_gd0_m3 : float or None
        The ISO 8608 level asked for (m^3); None for a file.
    fitted : dict
        The level and waviness fitted to the profile's PSD, and its class.
    road_import : dict or None
        For a file: what its import did (stationing, the offset and grade
        removed, the fade-in); None for a generated road.
    warnings : list of str
        Remarks about a file's numbers.
    """

    distance: np.ndarray
    left: np.ndarray
    right: np.ndarray
    dx_m: float
    length_m: float
    source: str
    requested_gd0_m3: Optional[float]
    fitted: Dict[str, Any]
    road_import: Optional[Dict[str, Any]]
    warnings: List[str]


class Vibration(TypedDict):
    """The ISO 2631-1 evaluation of one record (:func:`haulride.wbv`), as
    ``haulride wbv --json`` prints it."""

    weighting: str
    fs_hz: float
    duration_s: float
    a_w_mps2: float
    mtvv_mps2: float
    vdv_mps175: float
    peak_mps2: float
    crest_factor: float
    mtvv_ratio: float
    vdv_ratio: float
    basic_method_sufficient: bool
    k_factor: float
    exposure_h: float
    zone: str
    zone_lower_mps2: float
    zone_upper_mps2: float
    hours_to_enter_zone: Optional[float]
    hours_to_leave_zone: Optional[float]
    vdv_exposure_mps175: float
    vdv_zone: str
    a8_mps2: float
    eu_assessment: str
    warnings: List[str]


@dataclass(frozen=True, eq=False)
class OptimizeResult(_Fields):
    """A run of :func:`haulride.distributed.optimize`.

    Attributes
    ----------
    out : str
        The run's folder.
    finished : bool
        False when the run stopped early (``stop_after_gen``); resume it.
    X : ndarray (m, 8) or None
        The final front's designs, sorted by objective 1 (units of
        :data:`haulride.DESIGN_UNITS`).
    F : ndarray (m, 3) or None
        Their objectives (m/s^2, deg, deg).
    strokes : ndarray (m, 4) or None
        Their extreme strokes (mm).
    summary : dict or None
        The content of ``run.json``.
    """

    out: str
    finished: bool
    X: Optional[np.ndarray] = None
    F: Optional[np.ndarray] = None
    strokes: Optional[np.ndarray] = None
    summary: Optional[Dict[str, Any]] = None


__all__ = ["Evaluation", "OptimizeResult", "RoadProfile", "Run", "Vibration"]
