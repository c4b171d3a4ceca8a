"""Errors as a Python library gives them: haulride.InputError (a
ValueError) for bad input, naming the argument and what is allowed;
haulride.SimulationError (a RuntimeError) for a failed computation; and
an import that computes nothing."""

import pickle
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import haulride
from haulride import InputError, InputTypeError, SimulationError


def test_the_exceptions_are_exported_and_typed():
    assert issubclass(InputError, ValueError) and issubclass(SimulationError, RuntimeError)
    assert not issubclass(InputError, RuntimeError) and not issubclass(SimulationError, ValueError)
    assert issubclass(InputTypeError, InputError) and issubclass(InputTypeError, TypeError)
    assert InputError is haulride._haulride.InputError
    assert InputError.__module__ == "haulride" and SimulationError.__module__ == "haulride"
    # Dask sends a worker's exception back pickled: it must come back as itself.
    for cls in (InputError, SimulationError, InputTypeError):
        e = pickle.loads(pickle.dumps(cls("why")))
        assert type(e) is cls and str(e) == "why"


def test_nan_design_is_input_error():
    with pytest.raises(InputError, match=r"X\[0, 0\] \(P_g0f_kpa\) is NaN"):
        haulride.evaluate_designs(np.full((1, 8), np.nan))


@pytest.mark.parametrize("value", [np.inf, -np.inf, np.nan])
@pytest.mark.parametrize("column", [0, 5, 7])
def test_non_finite_anywhere_in_a_design_is_refused(value, column):
    X = np.repeat(haulride.REFERENCE_DESIGN[None, :], 3, axis=0)
    X[2, column] = value
    key = haulride.DESIGN_KEYS[column]
    with pytest.raises(InputError, match=rf"X\[2, {column}\] \({key}\) is .*finite"):
        haulride.evaluate_designs(X)
    with pytest.raises(InputError, match=rf"design\['{key}'\] = .*finite"):
        haulride.simulate(duration_s=1, design={key: value})
    with pytest.raises(InputError, match=rf"design\['{key}'\] = .*finite"):
        haulride.simulate(duration_s=1, design=X[2])


def test_a_missing_truck_file_is_input_error_naming_the_path(tmp_path):
    missing = tmp_path / "no-such-truck.toml"
    X = haulride.REFERENCE_DESIGN[None, :]
    calls = [
        lambda: haulride.evaluate_designs(X, truck=missing),
        lambda: haulride.design_space(missing),
        lambda: haulride.simulate(duration_s=1, truck=missing),
        lambda: haulride.road(truck=missing),
    ]
    for call in calls:
        with pytest.raises(InputError, match="no-such-truck.toml"):
            call()
    with pytest.raises(InputError, match="no-such-road.csv"):
        haulride.road(road_file=tmp_path / "no-such-road.csv")


def test_a_failed_computation_is_simulation_error():
    # A front gas pressure the truck file allows but whose struts cannot
    # settle: the input is valid, the truck has no static equilibrium.
    try:
        haulride.simulate(design={"P_g0f_kpa": 9000}, duration_s=1)
    except SimulationError as e:
        assert "equilibrium" in str(e)
    except InputError as e:  # a design the library refuses as input
        pytest.fail(f"a valid design was refused as input: {e}")
    else:
        pytest.fail("9000 kPa front struts found an equilibrium")


def test_a_payload_beyond_the_truck_is_input_error_naming_the_limit():
    with pytest.raises(InputError, match=r"900 t.*from 0 to 76\.8 t.*payload\.m_p_kg"):
        haulride.simulate(load=900, duration_s=1)



def _x():
    return haulride.REFERENCE_DESIGN[None, :]


# (call, what the message must name)
BAD = [
    (lambda: haulride.evaluate_designs(_x(), aggregate="median"), r"aggregate.*mean.*cvar.*worst"),
    (lambda: haulride.evaluate_designs(_x(), aggregate=3), r"aggregate must be a str: \"mean\""),
    (lambda: haulride.evaluate_designs(_x(), cabin_objective="seat"), r"cabin_objective.*unweighted"),
    (lambda: haulride.evaluate_designs(_x(), cvar_alpha=1.5, aggregate="cvar"), r"cvar_alpha = 1.5.*\[0, 1\)"),
    (lambda: haulride.evaluate_designs(_x(), cvar_alpha=np.nan), r"cvar_alpha = nan must be a finite"),
    (lambda: haulride.evaluate_designs(_x(), road_seeds=[]), r"road_seeds.*from 1 to 10000 seeds"),
    (lambda: haulride.evaluate_designs(_x(), road_seeds=[3, 3]), r"road_seeds.*distinct"),
    (lambda: haulride.evaluate_designs(_x(), road_seeds=[-1]), r"road seed -1 must be from 0 to 2\*\*64 - 1"),
    (lambda: haulride.evaluate_designs(_x(), road_seeds="1,2"), r"road_seeds must be an int or a sequence"),
    (lambda: haulride.evaluate_designs(_x(), road_seeds=[1.5]), r"road_seeds .*an int"),
    (lambda: haulride.evaluate_designs(_x(), threads=0), r"threads = 0 must be from 1 to 1024"),
    (lambda: haulride.evaluate_designs(_x(), threads=-1), r"threads = -1 must be from 1 to 1024"),
    (lambda: haulride.evaluate_designs(_x(), threads="4"), r"threads must be an int"),
    (lambda: haulride.evaluate_designs(_x(), stroke_margin_mm=-1), r"stroke_margin_mm.*from 0 to 100 mm"),
    (lambda: haulride.evaluate_designs(_x(), fast="yes"), r"fast must be True or False"),
    (lambda: haulride.evaluate_designs(_x(), truck=3), r"truck must be a path"),
    (lambda: haulride.evaluate_designs(_x(), truck="a.toml", truck_toml="x"), r"truck.*truck_toml.*not both"),
    (lambda: haulride.simulate(load=[32]), r"load must be a str: \"empty\", \"loaded\" or a payload"),
    (lambda: haulride.simulate(load=2000), r"load = \"2000.0\" must be .* from 0 to 1000"),
    (lambda: haulride.simulate(load="heavy"), r"load = \"heavy\""),
    (lambda: haulride.simulate(speed_kmh=-1), r"speed_kmh = -1 must be greater than 0 and at most 144 km/h"),
    (lambda: haulride.simulate(speed_kmh="fast"), r"speed_kmh must be a number"),
    (lambda: haulride.simulate(duration_s=0), r"duration_s = 0"),
    (lambda: haulride.simulate(road_seed=-3), r"road_seed = -3 must be from 0"),
    (lambda: haulride.simulate(dt=0.5), r"dt = 0.5 .*at most 0.01 s"),
    (lambda: haulride.simulate(duration_s=1, design={"P_g0_kpa": 1.0}), r"design.*P_g0f_kpa"),
    (lambda: haulride.simulate(duration_s=1, design=[1.0, 2.0]), r"design must be a dict of design keys .* or 8 values"),
    (lambda: haulride.simulate(duration_s=1, weighting="Wq"), r"weighting"),
    (lambda: haulride.simulate(duration_s=1, point="roof"), r"point = \"roof\" must be \"seat\" or \"cg\""),
    (lambda: haulride.simulate(duration_s=1, road_class="Z"), r"road_class = \"Z\""),
    (lambda: haulride.simulate(duration_s=1, manoeuvres="jump"), r"manoeuvres = \"jump\""),
    (lambda: haulride.simulate(duration_s=1, exposure_h=30), r"exposure_h = 30 .*at most 24"),
    (lambda: haulride.road(road_class="D", gd0_m3=1e-4), r"road_class or gd0_m3, not both"),
    (lambda: haulride.road(length_m=-5), r"length_m = -5"),
    (lambda: haulride.road(seed=2.5), r"seed must be an int"),
    (lambda: haulride.wbv(np.zeros((10, 2)), 100.0), r"signal has shape \(10, 2\).*one-dimensional"),
    (lambda: haulride.wbv(np.sin(np.arange(1000.0)), -1.0), r"fs = -1 must be greater than 0"),
    (lambda: haulride.wbv(np.full(1000, 9.81), 100.0), r"signal.*constant"),
    (lambda: haulride.wbv(["x"] * 300, 100.0), r"signal must hold real numbers"),
    (lambda: haulride.wbv(np.sin(np.arange(1000.0)), 100.0, weighting="Wz"), r"weighting"),
    (lambda: haulride.design_space(truck=1.0), r"truck must be a path"),
]


@pytest.mark.parametrize("call,named", BAD, ids=[m for _, m in BAD])
def test_bad_arguments_are_input_errors_naming_them(call, named):
    with pytest.raises(InputError, match=named):
        call()


def test_wrong_types_are_also_type_errors():
    with pytest.raises(TypeError, match="real numbers"):
        haulride.evaluate_designs([["a"] * 8])
    with pytest.raises(TypeError):
        haulride.evaluate_designs("X")
    with pytest.raises(TypeError, match="load"):
        haulride.simulate(load=None)


def test_import_computes_nothing():
    # Every call into the native module while `haulride` and its
    # submodules are imported is recorded; the preset's bounds are read on
    # first use, which the recorder must see (so it would see an import
    # that calls in).
    script = textwrap.dedent(
        """
        import sys
        calls = []
        def record(frame, event, arg):
            if event == "c_call":
                owner = getattr(arg, "__self__", None)
                if getattr(owner, "__name__", "").endswith("_haulride"):
                    calls.append(arg.__name__)
        sys.setprofile(record)
        import haulride, haulride.distributed, haulride.results
        try:
            import haulride.pymoo
        except ImportError:
            pass
        sys.setprofile(None)
        assert calls == [], calls
        sys.setprofile(record)
        b = haulride.BOUNDS
        r = haulride.REFERENCE_DESIGN
        sys.setprofile(None)
        assert calls == ["truck_design_space"], calls
        assert b.shape == (8, 2) and r.shape == (8,)
        print("ok")
        """
    )
    p = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert p.returncode == 0 and p.stdout.strip() == "ok", p.stderr


def test_constants_come_from_the_library(cli):
    assert haulride.FAILED_OBJECTIVE == 1.0e6
    assert haulride.DESIGN_UNITS == ("kPa", "kPa", "L", "L", "mm", "mm", "mm", "mm")
    assert len(haulride.DESIGN_LABELS) == 8
    assert haulride.MAX_MARGIN_MM == 100.0 and haulride.SEVERAL_SCENARIOS_MARGIN_MM == 3.0
    # The bounds are the truck file's: those `haulride evaluate` checks.
    b = haulride.BOUNDS
    assert not b.flags.writeable


def test_every_public_function_has_a_numpydoc_docstring():
    import haulride.distributed as hd

    public = [haulride.design_space, haulride.evaluate_designs, haulride.simulate, haulride.road, haulride.wbv,
              hd.evaluate_designs, hd.optimize, hd.chunk_size_for, hd.seconds_per_design]
    for f in public:
        doc = f.__doc__ or ""
        assert "Parameters\n    ----------" in doc and "Returns\n    -------" in doc, f.__qualname__


def test_optimize_refuses_a_budget_past_the_limits_before_any_work(tmp_path):
    from haulride import distributed as hd

    out = tmp_path / "run"
    # 4000 x 200 designs of two 50 s runs: 8e7 s of driving.
    with pytest.raises(InputError, match=r"pop x gens x road_seeds: .*8\.000e7 s.*2\.5e7 s.*yes=True"):
        hd.optimize(None, pop=4000, gens=200, out=str(out))
    assert not out.exists(), "refused before the folder is claimed"
    with pytest.raises(InputError, match="yes"):
        hd.optimize(None, pop=4, gens=2, out=str(out), yes="no")
