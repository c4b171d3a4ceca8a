"""Typed stubs of the native module (see haulride/__init__.py for the
documented wrappers)."""

from typing import Any, Callable, Dict, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

__version__: str
DESIGN_KEYS: List[str]
OBJECTIVE_NAMES: List[str]
STROKE_NAMES: List[str]
LANES: int

def evaluate_designs(
    x: npt.NDArray[np.float64],
    road_seeds: List[int],
    aggregate: str,
    cvar_alpha: float,
    cabin_objective: str,
    truck: Optional[str],
    truck_toml: Optional[str],
    threads: Optional[int],
    fast: bool,
    stroke_margin_mm: Optional[float] = None,
) -> Dict[str, Any]: ...
def check_designs(x: npt.NDArray[np.float64], truck: Optional[str], truck_toml: Optional[str]) -> Optional[str]: ...
def truck_design_space(
    truck: Optional[str] = None, truck_toml: Optional[str] = None
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def simulate(
    load: str,
    speed_kmh: float,
    duration_s: float,
    road_seed: int,
    road_class: Optional[str],
    gd0_m3: Optional[float],
    road_file: Optional[str],
    manoeuvres: str,
    dt: float,
    output_hz: float,
    design: Optional[Dict[str, float]],
    truck: Optional[str],
    truck_toml: Optional[str],
    weighting: str,
    exposure_h: float,
    point: str,
) -> Dict[str, Any]: ...
def road(
    road_class: Optional[str],
    gd0_m3: Optional[float],
    road_file: Optional[str],
    seed: int,
    length_m: float,
    truck: Optional[str],
    truck_toml: Optional[str],
) -> Dict[str, Any]: ...
def wbv(signal: npt.NDArray[np.float64], fs: float, weighting: str, exposure_h: float) -> str: ...
def optimize(
    evaluate: Callable[[npt.NDArray[np.float64], Dict[str, Any]], Dict[str, Any]],
    out: Optional[str],
    resume: Optional[str],
    road_seeds: Optional[List[int]],
    aggregate: Optional[str],
    cvar_alpha: Optional[float],
    cabin_objective: Optional[str],
    truck: Optional[str],
    pop: Optional[int],
    gens: Optional[int],
    seed: Optional[int],
    stop_after_gen: Optional[int],
) -> Dict[str, Any]: ...
