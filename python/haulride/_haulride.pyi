"""Typed stubs of the native module (see haulride/__init__.py for the
documented wrappers). Every option is keyword-only."""

from typing import Any, Callable, Dict, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

__version__: str
DESIGN_KEYS: List[str]
DESIGN_UNITS: List[str]
DESIGN_LABELS: List[str]
OBJECTIVE_NAMES: List[str]
STROKE_NAMES: List[str]
FAILED_OBJECTIVE: float
MAX_MARGIN_MM: float
SEVERAL_SCENARIOS_MARGIN_MM: float
MAX_SEEDS: int
MAX_THREADS: int
DEFAULT_CVAR_ALPHA: float
LANES: int

class InputError(ValueError): ...
class SimulationError(RuntimeError): ...

def evaluate_designs(
    x: npt.NDArray[np.float64],
    *,
    road_seeds: List[int] = ...,
    aggregate: str = "mean",
    cvar_alpha: float = ...,
    cabin_objective: str = "unweighted",
    truck: Optional[str] = None,
    truck_toml: Optional[str] = None,
    threads: Optional[int] = None,
    fast: bool = False,
    stroke_margin_mm: Optional[float] = None,
    control: Optional[str] = None,
    max_power_kw: Optional[float] = None,
    power_objective: bool = False,
    passive_keypoints: Optional[str] = None,
) -> Dict[str, Any]: ...
def control_variables(kind: str) -> List[Tuple[str, str, str, float, float]]: ...
def evaluate_study(x: npt.NDArray[np.float64], *, study: str, threads: Optional[int] = None) -> Dict[str, Any]: ...
def check_designs(
    x: npt.NDArray[np.float64], *, truck: Optional[str] = None, truck_toml: Optional[str] = None
) -> Optional[str]: ...
def truck_design_space(
    *, truck: Optional[str] = None, truck_toml: Optional[str] = None
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def simulate(
    *,
    load: str = "empty",
    speed_kmh: float = 30.0,
    duration_s: float = 50.0,
    road_seed: int = 1,
    road_class: Optional[str] = None,
    gd0_m3: Optional[float] = None,
    road_file: Optional[str] = None,
    manoeuvres: str = "none",
    dt: float = 1e-3,
    output_hz: float = 200.0,
    design: Optional[Dict[str, float]] = None,
    truck: Optional[str] = None,
    truck_toml: Optional[str] = None,
    weighting: str = "Wk",
    exposure_h: float = 8.0,
    point: str = "seat",
) -> Dict[str, Any]: ...
def road(
    *,
    road_class: Optional[str] = None,
    gd0_m3: Optional[float] = None,
    road_file: Optional[str] = None,
    seed: int = 1,
    length_m: float = 1000.0,
    truck: Optional[str] = None,
    truck_toml: Optional[str] = None,
) -> Dict[str, Any]: ...
def wbv(signal: npt.NDArray[np.float64], *, fs: float, weighting: str = "Wk", exposure_h: float = 8.0) -> Dict[str, Any]: ...
def optimize(
    evaluate: Callable[[npt.NDArray[np.float64], Dict[str, Any]], Any],
    *,
    out: Optional[str] = None,
    resume: Optional[str] = None,
    force: bool = False,
    road_seeds: Optional[List[int]] = None,
    holdout_seeds: Optional[List[int]] = None,
    aggregate: Optional[str] = None,
    cvar_alpha: Optional[float] = None,
    stroke_margin_mm: Optional[float] = None,
    cabin_objective: Optional[str] = None,
    truck: Optional[str] = None,
    pop: Optional[int] = None,
    gens: Optional[int] = None,
    seed: Optional[int] = None,
    stop_after_gen: Optional[int] = None,
    yes: bool = False,
) -> Dict[str, Any]: ...
