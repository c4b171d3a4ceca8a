"""haulride.simulate, road and wbv against `haulride simulate/road/wbv --json`."""

import json

import numpy as np
import pytest

import haulride


def test_simulate_matches_the_cli(cli, tmp_path):
    design = {"P_g0f_kpa": 2400.0, "D_dvr_mm": 6.0}
    p = tmp_path / "design.json"
    p.write_text(json.dumps(design))
    r = haulride.simulate("loaded", speed_kmh=20, duration_s=12, road_seed=3, design=design, manoeuvres="standard")
    c = cli(
        "simulate", "--load", "loaded", "--speed-kmh", 20, "--duration-s", 12, "--seed", 3,
        "--design", p, "--manoeuvres", "standard", "--json", "--out", tmp_path,
    )
    s = r["summary"]
    for k, v in s["summary"].items():
        assert c[k] == v, k
    assert s["wbv"] == c["wbv"]
    assert s["road"] == c["road"] and s["load"] == c["load"]
    n = len(r["time"])
    assert n in (12 * 200, 12 * 200 + 1)
    assert r["q"].shape == (n, 10) and r["stroke"].shape == (n, 4) and r["tyre_force"].shape == (n, 6)
    assert len(r["dof_names"]) == 10 and r["full_rate_hz"] == 1000.0
    assert len(r["seat_accel"]) == len(r["cabin_accel"]) > n
    # The time series are the CLI's CSV (kPa, mm, kN there, rounded).
    csv = np.genfromtxt(tmp_path / "timeseries.csv", delimiter=",", names=True)
    np.testing.assert_allclose(csv["t_s"], r["time"], atol=5e-5)
    for col, ours, scale in [
        ("gas_pressure_FL_kpa", r["gas_pressure"][:, 0], 1e-3),
        ("stroke_RR_mm", r["stroke"][:, 3], 1e3),
        ("strut_force_FR_kn", r["strut_force"][:, 1], 1e-3),
    ]:
        # Printed with 3 or 4 decimals.
        np.testing.assert_allclose(csv[col], ours * scale, rtol=0, atol=6e-4, err_msg=col)
    assert np.ptp(r["stroke"][:, 3]) > 1e-3  # the truck moves
    # The preset's suspended seat: the CLI's seat block, and the pan's
    # signals at every step, sampled into the CSV's seat columns.
    assert s["seat"] == c["seat"] and s["seat"] is not None
    assert len(r["pan_accel"]) == len(r["seat_compression"]) == len(r["cabin_accel"])
    step = round(r["full_rate_hz"] / 200)  # output_hz 200
    np.testing.assert_allclose(csv["seat_pan_accel_mps2"], r["pan_accel"][::step][:n], rtol=2e-6, atol=1e-9)
    np.testing.assert_allclose(csv["seat_compression_mm"], r["seat_compression"][::step][:n] * 1e3, atol=6e-5)
    assert np.ptp(r["seat_compression"]) > 1e-4  # the seat moves


def test_simulate_rejects_bad_input():
    with pytest.raises(ValueError, match="speed_kmh"):
        haulride.simulate(speed_kmh=-1)
    with pytest.raises(ValueError, match="design"):
        haulride.simulate(duration_s=1, design={"P_g0_kpa": 1.0})
    with pytest.raises(ValueError, match="weighting"):
        haulride.simulate(duration_s=1, weighting="Wq")
    with pytest.raises(ValueError, match="road_class"):
        haulride.simulate(duration_s=1, road_class="Z")


def test_road_matches_the_cli(cli, tmp_path):
    r = haulride.road(road_class="D", seed=7, length_m=300)
    out = tmp_path / "road.csv"
    c = cli("road", "--road-class", "D", "--seed", 7, "--length-m", 300, "--out", out, "--json")
    assert r["fitted"] == c["fitted"]
    assert r["dx_m"] == c["dx_m"] and r["length_m"] == c["length_m"]
    assert r["requested_gd0_m3"] == c["requested_gd0_m3"]
    csv = np.loadtxt(out, delimiter=",", skiprows=1)
    np.testing.assert_array_equal(csv[:, 0], r["distance"])
    np.testing.assert_array_equal(csv[:, 1], r["left"])
    np.testing.assert_array_equal(csv[:, 2], r["right"])
    # A profile read back from the file is the same road less the straight
    # line its import removes (reported), with what is left of the first
    # height faded in over 10 m.
    back = haulride.road(road_file=out)
    assert r["road_import"] is None and back["road_import"]["first_distance_m"] == 0.0
    for side in ["left", "right"]:
        line = back["road_import"][f"removed_{side}"]
        s = np.asarray(r["distance"])
        fitted = line["height_at_first_m"] + 0.01 * line["grade_percent"] * s
        h0 = r[side][0] - fitted[0]
        fade = np.where(s < 10.0, 0.5 * (1.0 - np.cos(np.pi * s / 10.0)), 1.0)
        want = np.asarray(r[side]) - fitted - (1.0 - fade) * h0
        np.testing.assert_allclose(back[side], want, rtol=0, atol=1e-12)
    with pytest.raises(ValueError, match="not both"):
        haulride.road(road_class="D", gd0_m3=1e-4)


@pytest.mark.parametrize("weighting", ["Wk", "Wd", "none"])
def test_wbv_matches_the_cli(cli, tmp_path, weighting):
    run = haulride.simulate(duration_s=8, road_seed=2)
    a = run["seat_accel"]
    p = tmp_path / "log.csv"
    np.savetxt(p, a, fmt="%.17g", header="a", comments="")
    ours = haulride.wbv(a, run["full_rate_hz"], weighting=weighting)
    c = cli("wbv", "--input", p, "--column", "a", "--fs", run["full_rate_hz"], "--weighting", weighting.lower(), "--json")
    for k, v in ours.items():
        assert c[k] == v, k
    assert ours["a_w_mps2"] > 0


def test_wbv_rejects_bad_input():
    with pytest.raises(ValueError, match="one-dimensional"):
        haulride.wbv(np.zeros((10, 2)), 100.0)
    with pytest.raises(ValueError, match="fs"):
        haulride.wbv(np.zeros(1000), -1.0)
    with pytest.raises(ValueError):
        haulride.wbv(np.zeros(10), 100.0)  # shorter than 2 s
    with pytest.raises(TypeError):
        haulride.wbv(["x"] * 300, 100.0)
    # A signal without variation (a dead or DC-only channel) gives no
    # numbers that would read as results.
    for flat in (np.full(1000, 9.81), np.zeros(1000)):
        with pytest.raises(ValueError, match="constant"):
            haulride.wbv(flat, 100.0)
