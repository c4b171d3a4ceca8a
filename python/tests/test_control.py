"""Controlled struts from Python: evaluate_designs(control=...) against
`haulride evaluate --design FILE.json` with a control block, the pymoo
problem under a real NSGA-II run, and the errors."""

import json

import numpy as np
import pytest

import haulride

# The preset's stroke band (mm): with one road the stroke margin is 0, so
# the controller keeps the band itself.
BAND_MM = [0.0, 250.0]


def controller_rows(kind, n, seed):
    """The reference struts with n controllers drawn inside the bounds."""
    rng = np.random.default_rng(seed)
    b = np.array([v["bounds"] for v in haulride.control_variables(kind)])
    p = rng.uniform(b[:, 0], b[:, 1], (n, len(b)))
    return np.hstack([np.tile(haulride.REFERENCE_DESIGN, (n, 1)), p])


def design_file(path, kind, row):
    """The design file of one controlled row, its controller written out as
    docs/control.md gives a design file's control block."""
    x, p = row[:8], row[8:]
    law = dict(
        beta_sky=[p[0], p[1]],
        c_gnd_kns_per_m=[p[2], p[2]],
        beta_edge=p[3],
        edge_mm=p[4],
        band_mm=BAND_MM,
    )
    control = dict(kind=kind, law=law)
    if kind == "semi-active":
        control.update(
            rest_weight=p[5],
            valve_min_mm=[min(p[6], x[6]), min(p[6], x[7])],
            valve_max_mm=[max(p[7], x[6]), max(p[8], x[7])],
        )
    d = dict(zip(haulride.DESIGN_KEYS, map(float, x)))
    d["control"] = json.loads(json.dumps(control, default=float))
    path.write_text(json.dumps(d))
    return path


def close(a, b):
    if b is None:
        return not np.isfinite(a)
    return abs(a - b) <= 1e-12 * max(abs(a), abs(b))


def test_control_variables_are_the_optimisers_columns():
    semi = haulride.control_variables("semi-active")
    active = haulride.control_variables("active")
    assert len(semi) == 9 and len(active) == 5
    assert [v["key"] for v in active] == [v["key"] for v in semi[:5]]
    for v in semi:
        assert v["bounds"][0] < v["bounds"][1] and v["unit"] and v["label"]
    assert haulride.control_keys("active")[:8] == haulride.DESIGN_KEYS


@pytest.mark.parametrize("seed", [2])
def test_semi_active_rows_equal_the_cli(cli, tmp_path, seed):
    X = controller_rows("semi-active", 3, seed)
    r = haulride.evaluate_designs(X, road_seeds=seed, control="semi-active")
    assert r.F.shape == (3, 3) and r.liftoff_s_per_road.shape == (3,)
    assert r.keys()[-2:] == ["liftoff_s_per_road", "mean_power_kw"]
    assert np.isfinite(r.F).all()
    for i, row in enumerate(X):
        f = design_file(tmp_path / f"d{i}.json", "semi-active", row)
        c = cli("evaluate", "--design", f, "--road-seed", seed, "--json", failed_ok=True)
        assert c["control"]["kind"] == "semi-active"
        assert c["control"]["law"]["band_mm"] == BAND_MM
        for k, v in zip(haulride.OBJECTIVE_NAMES, r.F[i]):
            assert close(v, c[k]), (i, k, v, c[k])
        for k, v in zip(haulride.STROKE_NAMES, r.strokes[i]):
            assert close(v, c[k]), (i, k, v, c[k])
        assert close(r.liftoff_s_per_road[i], c["tyre_liftoff_s_per_road"])
        assert close(r.mean_power_kw[i], c["mean_power_kw"])
        assert r.failure[i] == c["failure"]


def test_passive_rows_are_unchanged_by_the_control_keywords():
    X = haulride.REFERENCE_DESIGN[None, :]
    a = haulride.evaluate_designs(X, road_seeds=3)
    b = haulride.evaluate_designs(X, road_seeds=3, control="passive")
    np.testing.assert_array_equal(a.F, b.F)
    assert a.liftoff_s_per_road is None and b.mean_power_kw is None
    assert "mean_power_kw" not in a.keys()


def test_active_pymoo_run_has_finite_objectives():
    pytest.importorskip("pymoo")
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.optimize import minimize

    from haulride.pymoo import TuningProblem

    p = TuningProblem(road_seeds=4, control="active", power_objective=True)
    assert (p.n_var, p.n_obj, p.n_ieq_constr) == (13, 4, 1)
    res = minimize(p, NSGA2(pop_size=8), ("n_gen", 2), seed=1)
    X, F, G = res.pop.get("X"), res.pop.get("F"), res.pop.get("G")
    assert X.shape == (8, 13) and F.shape == (8, 4) and G.shape == (8, 1)
    assert np.isfinite(F).all() and np.isfinite(G).all()
    # The population's values are the library's, the power its fourth
    # objective.
    r = haulride.evaluate_designs(X, road_seeds=4, control="active", power_objective=True)
    F4 = np.column_stack([r.F, r.mean_power_kw])
    np.testing.assert_array_equal(F, np.where(np.isfinite(F4), F4, haulride.FAILED_OBJECTIVE))
    np.testing.assert_array_equal(G[:, 0], r.constraint)
    assert (r.mean_power_kw >= 0).all()
    assert TuningProblem(control="semi-active").n_var == 17


def test_bad_control_input_is_named():
    R = haulride.REFERENCE_DESIGN[None, :]
    with pytest.raises(haulride.InputError, match=r"control = 'full' must be None"):
        haulride.evaluate_designs(R, control="full")
    with pytest.raises(haulride.InputError, match=r"X has shape \(1, 8\).*valve_max_r_mm"):
        haulride.evaluate_designs(R, control="semi-active")
    X = controller_rows("active", 1, 1)
    X[0, 8 + 3] = 1e4
    with pytest.raises(haulride.InputError, match=r"X\[0, 11\] \(beta_edge_per_s\) = 10000.* \[0, 400\]"):
        haulride.evaluate_designs(X, control="active")
    with pytest.raises(haulride.InputError, match="max_power_kw = 30.*active.* only"):
        haulride.evaluate_designs(controller_rows("semi-active", 1, 1), control="semi-active", max_power_kw=30)
    with pytest.raises(haulride.InputError, match="max_power_kw = -1.*above 0"):
        haulride.evaluate_designs(X[:, :], control="active", max_power_kw=-1)
    with pytest.raises(haulride.InputError, match="power_objective applies to controlled struts only"):
        haulride.evaluate_designs(R, power_objective=True)
    with pytest.raises(haulride.InputError, match="missing.json"):
        haulride.evaluate_designs(
            controller_rows("active", 1, 1), control="active", passive_keypoints="missing.json"
        )
    with pytest.raises(haulride.InputError, match="passive"):
        haulride.control_variables("passive")
    from haulride.pymoo import TuningProblem

    with pytest.raises(haulride.InputError, match="power_objective"):
        TuningProblem(control="semi-active", power_objective=True)
