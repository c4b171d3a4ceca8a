//! `simulate`, `road` and `wbv`: one run, one road and one ISO 2631-1
//! evaluation, over the library's `sim`, `road` and `comfort` APIs as the
//! CLI's `simulate`, `road` and `wbv` use them.

use crate::json::value_to_py;
use crate::{input_err, py_err, truck_source};
use haulride::comfort::{ComfortError, ExposureSettings, Weighting};
use haulride::error::Error;
use haulride::exposure::FloorAndPan;
use haulride::input::design::PartialDesign;
use haulride::input::manoeuvre::DrivingProfile;
use haulride::model::{DOF_NAMES, N_DOF, STRUT_NAMES, TYRE_NAMES};
use haulride::road::source::RoadSource;
use haulride::road::Iso8608Class;
use haulride::sim::scenario::{road_length_for, Prepared, PAPER_GD0};
use haulride::sim::{CabinWbv, MeasurementPoint, Summary};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::collections::BTreeMap;

/// Checks a positive finite number not above `max`.
fn positive(key: &str, v: f64, max: f64, unit: &str) -> PyResult<f64> {
    if v.is_finite() && v > 0.0 && v <= max {
        Ok(v)
    } else {
        Err(input_err(format!(
            "{key} = {v} must be greater than 0 and at most {max} {unit}"
        )))
    }
}

/// The road source: a file, an ISO 8608 class letter or a level `gd0_m3`.
fn road_source(
    road_class: Option<String>,
    gd0_m3: Option<f64>,
    road_file: Option<String>,
    seed: u64,
) -> PyResult<RoadSource> {
    if let Some(p) = road_file {
        if road_class.is_some() || gd0_m3.is_some() {
            return Err(input_err(
                "give road_file or a generated road (road_class / gd0_m3), not both",
            ));
        }
        return Ok(RoadSource::File(p.into()));
    }
    let gd0 = match (road_class, gd0_m3) {
        (Some(_), Some(_)) => return Err(input_err("give road_class or gd0_m3, not both")),
        (Some(c), None) => c
            .parse::<Iso8608Class>()
            .map_err(|e| input_err(format!("road_class = {c:?}: {e}")))?
            .gd0_m3(),
        (None, Some(g)) => positive("gd0_m3", g, 1.0, "m^3")?,
        (None, None) => PAPER_GD0,
    };
    Ok(RoadSource::Generated { gd0_m3: gd0, seed })
}

/// A `[sample][k]` series as an `(n, K)` array.
fn rows<'py, const K: usize>(py: Python<'py>, v: &[[f64; K]]) -> Bound<'py, numpy::PyArray2<f64>> {
    Array2::from_shape_fn((v.len(), K), |(i, j)| v[i][j]).into_pyarray(py)
}

/// See `haulride.simulate`.
#[pyfunction]
#[pyo3(signature = (*, load="empty", speed_kmh=30.0, duration_s=50.0, road_seed=1, road_class=None, gd0_m3=None, road_file=None, manoeuvres="none", dt=1e-3, output_hz=200.0, design=None, truck=None, truck_toml=None, weighting="Wk", exposure_h=8.0, point="seat"))]
#[allow(clippy::too_many_arguments)]
pub fn simulate<'py>(
    py: Python<'py>,
    load: &str,
    speed_kmh: f64,
    duration_s: f64,
    road_seed: u64,
    road_class: Option<String>,
    gd0_m3: Option<f64>,
    road_file: Option<String>,
    manoeuvres: &str,
    dt: f64,
    output_hz: f64,
    design: Option<BTreeMap<String, f64>>,
    truck: Option<String>,
    truck_toml: Option<String>,
    weighting: &str,
    exposure_h: f64,
    point: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let (base, _) = truck_source(truck, truck_toml)?.read().map_err(py_err)?;
    let truck = match design {
        Some(map) => {
            // A value that is not a number would be dropped by the JSON
            // below (NaN becomes null, read as "not given"): refused here.
            if let Some((k, v)) = map.iter().find(|(_, v)| !v.is_finite()) {
                return Err(input_err(format!(
                    "design[{k:?}] = {v}: every design value must be a finite number"
                )));
            }
            let value = serde_json::to_value(&map).map_err(|e| input_err(e.to_string()))?;
            let d: PartialDesign = serde_json::from_value(value).map_err(|e| {
                input_err(format!(
                    "design: {e} (keys: {})",
                    haulride::input::design::DESIGN_KEYS.join(", ")
                ))
            })?;
            d.apply(&base, "design").map_err(py_err)?
        }
        None => base,
    };
    let load = crate::options::load_case(load)?;
    let speed = positive("speed_kmh", speed_kmh, 144.0, "km/h")? / 3.6;
    let duration = positive("duration_s", duration_s, 1e5, "s")?;
    let dt = positive("dt", dt, 0.01, "s")?;
    let output_hz = positive(
        "output_hz",
        output_hz,
        1.0 / dt,
        "Hz (the integration rate)",
    )?;
    let weighting: Weighting = weighting
        .parse()
        .map_err(|e: ComfortError| input_err(format!("weighting: {e}")))?;
    let hours = positive("exposure_h", exposure_h, 24.0, "h (one day)")?;
    let exposure = ExposureSettings {
        daily_exposure_h: hours,
        k_factor: 1.0,
        ..ExposureSettings::default()
    };
    let point = match point.trim().to_ascii_lowercase().as_str() {
        "seat" => MeasurementPoint::Seat,
        "cg" => MeasurementPoint::Cg,
        _ => {
            return Err(input_err(format!(
                "point = {point:?} must be \"seat\" or \"cg\""
            )))
        }
    };
    let manoeuvres = crate::options::manoeuvres(manoeuvres)?;
    let source = road_source(road_class, gd0_m3, road_file, road_seed)?;
    let (series, summary) = py
        .allow_threads(|| -> haulride::error::Result<_> {
            let profile = DrivingProfile::new(speed, duration, manoeuvres)?;
            let road = source.profile(&truck, road_length_for(profile.total_distance()))?;
            let prepared = Prepared::new(&truck, load)?;
            let (stats, series) = prepared.run_recorded(&road, &profile, dt, output_hz)?;
            let summary = Summary::new(&stats, &prepared.equilibrium);
            let (wbv, why) = match CabinWbv::evaluate(&series, &stats, point, weighting, &exposure)
            {
                Ok(w) => (Some(w), None),
                Err(Error::Comfort(e @ ComfortError::SignalTooShort { .. })) => {
                    (None, Some(e.to_string()))
                }
                Err(e) => return Err(e),
            };
            // The suspended seat: ISO 2631-1 at the floor under it and at
            // its pan, SEAT, travel and end stops (None without a seat or
            // on a run too short to evaluate), as `simulate --json` gives it.
            let seat = match FloorAndPan::evaluate(
                &series,
                stats.seat_ride.as_ref(),
                truck.cabin.seat_z_m,
                &exposure,
            ) {
                Ok(s) => s,
                Err(Error::Comfort(ComfortError::SignalTooShort { .. })) => None,
                Err(e) => return Err(e),
            };
            let info = serde_json::json!({
                "truck": truck.name,
                "load": load.to_string(),
                "speed_kmh": speed * 3.6,
                "manoeuvres": manoeuvres.label(),
                "road": source.describe(),
                "seed": road_seed,
                "dt_s": dt,
                "summary": summary,
                "wbv": wbv,
                "wbv_not_evaluated": why,
                "seat": seat,
            });
            Ok((series, info))
        })
        .map_err(py_err)?;
    let d = PyDict::new(py);
    d.set_item("time", PyArray1::from_slice(py, &series.time))?;
    d.set_item("distance", PyArray1::from_slice(py, &series.distance))?;
    d.set_item("speed", PyArray1::from_slice(py, &series.speed))?;
    d.set_item("manoeuvre_accel", rows(py, &series.manoeuvre))?;
    d.set_item("q", rows::<N_DOF>(py, &series.q))?;
    d.set_item("q_dot", rows::<N_DOF>(py, &series.q_dot))?;
    d.set_item("q_ddot", rows::<N_DOF>(py, &series.q_ddot))?;
    d.set_item("stroke", rows(py, &series.stroke))?;
    d.set_item("gas_pressure", rows(py, &series.gas_pressure))?;
    d.set_item("strut_force", rows(py, &series.strut_force))?;
    d.set_item("tyre_force", rows(py, &series.tyre_force))?;
    d.set_item("road", rows(py, &series.road))?;
    d.set_item("full_rate_hz", series.full_rate_hz)?;
    d.set_item("cabin_accel", PyArray1::from_slice(py, &series.cabin_accel))?;
    d.set_item("seat_accel", PyArray1::from_slice(py, &series.seat_accel))?;
    let pan = series.seat.as_ref().filter(|s| !s.pan_accel.is_empty());
    match pan {
        Some(p) => {
            d.set_item("pan_accel", PyArray1::from_slice(py, &p.pan_accel))?;
            d.set_item("seat_compression", PyArray1::from_slice(py, &p.compression))?;
        }
        None => {
            d.set_item("pan_accel", py.None())?;
            d.set_item("seat_compression", py.None())?;
        }
    }
    d.set_item("dof_names", DOF_NAMES.to_vec())?;
    d.set_item("strut_names", STRUT_NAMES.to_vec())?;
    d.set_item("tyre_names", TYRE_NAMES.to_vec())?;
    d.set_item("summary", crate::json::to_py(py, &summary)?)?;
    Ok(d)
}

/// See `haulride.road`.
#[pyfunction]
#[pyo3(signature = (*, road_class=None, gd0_m3=None, road_file=None, seed=1, length_m=1000.0, truck=None, truck_toml=None))]
#[allow(clippy::too_many_arguments)]
pub fn road<'py>(
    py: Python<'py>,
    road_class: Option<String>,
    gd0_m3: Option<f64>,
    road_file: Option<String>,
    seed: u64,
    length_m: f64,
    truck: Option<String>,
    truck_toml: Option<String>,
) -> PyResult<Bound<'py, PyDict>> {
    let (truck, _) = truck_source(truck, truck_toml)?.read().map_err(py_err)?;
    let source = road_source(road_class, gd0_m3, road_file, seed)?;
    let length = positive("length_m", length_m, 400_000.0, "m")?;
    let (road, fitted) = py
        .allow_threads(|| -> haulride::error::Result<_> {
            let road = source.load(&truck, length)?;
            let fitted = road.roughness()?;
            Ok((road, fitted))
        })
        .map_err(py_err)?;
    let profile = &road.profile;
    let dx = profile.dx();
    let n = profile.n_points();
    let distance: Vec<f64> = (0..n).map(|i| i as f64 * dx).collect();
    let requested = match &source {
        RoadSource::Generated { gd0_m3, .. } => Some(*gd0_m3),
        RoadSource::File(_) => None,
    };
    let d = PyDict::new(py);
    d.set_item("distance", PyArray1::from_vec(py, distance))?;
    d.set_item("left", PyArray1::from_slice(py, profile.left()))?;
    d.set_item("right", PyArray1::from_slice(py, profile.right()))?;
    d.set_item("dx_m", dx)?;
    d.set_item("length_m", profile.length())?;
    d.set_item("source", source.describe())?;
    d.set_item("requested_gd0_m3", requested)?;
    d.set_item("fitted", value_to_py(py, &fitted)?)?;
    d.set_item("road_import", value_to_py(py, &road.import)?)?;
    d.set_item("warnings", road.warnings.clone())?;
    Ok(d)
}

/// See `haulride.wbv`.
#[pyfunction]
#[pyo3(signature = (signal, *, fs, weighting="Wk", exposure_h=8.0))]
pub fn wbv<'py>(
    py: Python<'py>,
    signal: PyReadonlyArray1<'_, f64>,
    fs: f64,
    weighting: &str,
    exposure_h: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let weighting: Weighting = weighting
        .parse()
        .map_err(|e: ComfortError| input_err(format!("weighting: {e}")))?;
    // Horizontal seat axes count 1.4 times in the health evaluation
    // (ISO 2631-1, 7.2.3), as `haulride wbv`.
    let k = if weighting == Weighting::Wd { 1.4 } else { 1.0 };
    let hours = positive("exposure_h", exposure_h, 24.0, "h (one day)")?;
    let fs = positive("fs", fs, 1e6, "Hz")?;
    let settings = ExposureSettings {
        daily_exposure_h: hours,
        k_factor: k,
        ..ExposureSettings::default()
    };
    let signal = signal.as_slice()?.to_vec();
    // A signal without variation has no vibration to evaluate: refused,
    // as by `haulride wbv`, rather than zeros that read as results.
    haulride::comfort::check_varies(&signal).map_err(|e| input_err(format!("signal: {e}")))?;
    let summary = py
        .allow_threads(|| haulride::comfort::evaluate(&signal, fs, weighting, &settings))
        .map_err(|e| py_err(Error::Comfort(e)))?;
    value_to_py(py, &summary)
}
