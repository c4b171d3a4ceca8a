"""The paper's optimisation problem for pymoo.

>>> from pymoo.algorithms.moo.nsga2 import NSGA2
>>> from pymoo.optimize import minimize
>>> from haulride.pymoo import TuningProblem
>>> res = minimize(TuningProblem(), NSGA2(pop_size=40), ("n_gen", 3), seed=1)

Eight variables (:data:`haulride.DESIGN_KEYS`, bounds of the truck file),
three objectives (``F``: RMS cabin vertical acceleration m/s^2, chassis roll
deg, chassis pitch deg) and one inequality constraint ``G``: the
optimiser's constraint of ``haulride optimize`` (m: the stroke-band
violation, plus the penalties of a failed run and of a run beyond the
model's validity; ``G <= 0`` is feasible). A population is
evaluated as one batch by the Rust library (``elementwise=False``).

With ``control="semi-active"`` or ``"active"`` the problem is that of
``haulride optimize --control``: the eight strut values and the
controller's (:func:`haulride.control_variables`) as variables, the
optimiser's constraint with the tyre lift-off limit and, for the active
strut, the power limit, or the mean pump power (kW) as a fourth objective
with ``power_objective=True``.
"""

from __future__ import annotations

from typing import Any, Iterable, Optional, Union

import numpy as np
from pymoo.core.problem import Problem

import haulride


class TuningProblem(Problem):
    """pymoo ``Problem`` over :func:`haulride.evaluate_designs`.

    Eight variables (kPa, kPa, L, L, mm, mm, mm, mm; bounds of the truck
    file), three objectives (m/s^2, deg, deg) and one inequality
    constraint ``G`` (m, ``G <= 0`` feasible).

    Parameters
    ----------
    road_seeds, aggregate, cabin_objective, truck, threads, cvar_alpha, stroke_margin_mm
        As :func:`haulride.evaluate_designs`.
    fast : bool
        The batched SIMD path (default True: the optimiser's path of
        ``haulride optimize``); False for the scalar reference path.
    control, max_power_kw, power_objective, passive_keypoints
        Controlled struts, as :func:`haulride.evaluate_designs`: ``n_var``
        is 8 plus the controller's variables, ``n_obj`` 4 with
        ``power_objective``. A controlled problem evaluates here (no
        ``client``).
    client : distributed.Client, optional
        Evaluate every population on this Dask cluster
        (:func:`haulride.distributed.evaluate_designs`, chunks of ``chunk_s``
        seconds); the population's values are those of a local run.
    chunk_s : float
        Target wall time of one cluster task (s), above 0.
    **kwargs
        Passed to pymoo's ``Problem``.

    Raises
    ------
    InputError
        A bad option, naming it and the allowed values.

    Designs that cannot be simulated get objectives
    :data:`haulride.FAILED_OBJECTIVE` and a large violation, as in the Rust
    optimiser. The evaluation outputs ``strokes`` (n, 4 mm) and
    ``violation`` come along in ``out`` under those names.
    """

    def __init__(
        self,
        road_seeds: Union[int, Iterable[int]] = (1,),
        aggregate: str = "mean",
        cabin_objective: str = "unweighted",
        truck: Any = None,
        threads: Optional[int] = None,
        *,
        cvar_alpha: float = 0.8,
        fast: bool = True,
        client: Any = None,
        chunk_s: float = 5.0,
        stroke_margin_mm: Optional[float] = None,
        control: Optional[str] = None,
        max_power_kw: Optional[float] = None,
        power_objective: bool = False,
        passive_keypoints: Any = None,
        **kwargs: Any,
    ) -> None:
        from haulride import _args

        self.options = dict(
            road_seeds=road_seeds,
            aggregate=aggregate,
            cabin_objective=cabin_objective,
            truck=_args.path(truck, "truck"),
            cvar_alpha=cvar_alpha,
            fast=_args.boolean(fast, "fast"),
            stroke_margin_mm=stroke_margin_mm,
        )
        # Every option checked now, not at the first generation.
        haulride._options(road_seeds, aggregate, cabin_objective, truck, cvar_alpha, None, stroke_margin_mm)
        ckw = haulride._control_options(control, max_power_kw, power_objective, passive_keypoints)
        self.controlled = ckw["control"] not in (None, "passive")
        if self.controlled:
            self.options.update(ckw)
            if client is not None:
                raise haulride.InputError(
                    f"client: a controlled problem (control={ckw['control']!r}) evaluates here; give client=None"
                )
            # The options that belong to another strut fail now, not at
            # the first generation.
            haulride.evaluate_designs(np.empty((0, len(haulride.control_keys(ckw["control"])))), **self.options)
        elif any(v for k, v in ckw.items() if k != "control"):
            haulride.evaluate_designs(np.empty((0, 8)), **self.options, **ckw)
        self.threads = _args.threads(threads)
        self.client = _args.client(client)
        self.chunk_s = chunk_s
        if client is not None:
            from haulride import distributed

            distributed._check_chunk_s(chunk_s)
        bounds, _ = haulride.design_space(truck)
        xl, xu = list(bounds[:, 0]), list(bounds[:, 1])
        if self.controlled:
            for v in haulride.control_variables(ckw["control"]):
                xl.append(v["bounds"][0])
                xu.append(v["bounds"][1])
        self.power_objective = ckw["power_objective"]
        super().__init__(
            n_var=len(xl),
            n_obj=4 if self.power_objective else 3,
            n_ieq_constr=1,
            xl=np.array(xl),
            xu=np.array(xu),
            elementwise=False,
            **kwargs,
        )

    def _evaluate(self, X: np.ndarray, out: dict, *args: Any, **kwargs: Any) -> None:
        if self.client is None:
            r = haulride.evaluate_designs(X, threads=self.threads, **self.options)
        else:
            from haulride import distributed

            threads = 1 if self.threads is None else self.threads
            r = distributed.evaluate_designs(X, self.client, chunk_s=self.chunk_s, threads=threads, **self.options)
        F = r.F if not self.power_objective else np.column_stack([r.F, r.mean_power_kw])
        out["F"] = np.where(np.isfinite(F), F, haulride.FAILED_OBJECTIVE)
        # The optimiser's constraint: the violation plus the penalties of
        # a failed run and of a run beyond the model's validity.
        out["G"] = r.constraint[:, None]
        out["strokes"] = r.strokes
        out["violation"] = r.violation
        if self.controlled:
            out["liftoff_s_per_road"] = r.liftoff_s_per_road
            out["mean_power_kw"] = r.mean_power_kw


__all__ = ["TuningProblem"]
