//! The suspended seat (docs/wbv.md, "The suspended seat"): the linear
//! seat's transmissibility against the base-excited closed form, the
//! time-step convergence of the seat inside the truck's RK4, end stops
//! that engage only beyond the free travel, SEAT = 1 in the rigid-seat
//! limit, and the truck's own results unchanged by the seat.

use haulride::comfort::ExposureSettings;
use haulride::exposure::FloorAndPan;
use haulride::input::load::LoadCase;
use haulride::input::manoeuvre::{DrivingProfile, Manoeuvres};
use haulride::input::truck::{OccupantModel, SeatSpec, SeatSpring, TruckSpec};
use haulride::model::seat::{transmissibility, SeatParams};
use haulride::sim::scenario::{generated_road, Prepared, PAPER_GD0};
use haulride::sim::seat_alone::ride_record;
use std::f64::consts::PI;

fn linear(occupant: OccupantModel) -> SeatSpec {
    SeatSpec {
        spring: SeatSpring::Linear,
        occupant,
        ..SeatSpec::default()
    }
}

/// Steady-state amplitude ratio pan / floor of a sine at `f_hz`, from the
/// last 10 periods of a 60 s run at 2 kHz.
fn sine_ratio(p: &SeatParams, f_hz: f64, amplitude: f64) -> f64 {
    let fs = 2000.0;
    let n = (60.0 * fs) as usize;
    let floor: Vec<f64> = (0..n)
        .map(|i| amplitude * (2.0 * PI * f_hz * i as f64 / fs).sin())
        .collect();
    let pan = ride_record(p, &floor, fs).pan_accel;
    let tail = n - (10.0 * fs / f_hz) as usize;
    let rms = |x: &[f64]| (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt();
    rms(&pan[tail..]) / rms(&floor[tail..])
}

#[test]
fn the_linear_seat_follows_the_base_excited_closed_form() {
    // Rigid occupant: |T| = sqrt((1 + (2 z r)^2) / ((1 - r^2)^2 + (2 z r)^2)).
    let spec = linear(OccupantModel::Rigid);
    let p = SeatParams::new(&spec);
    let z = spec.zeta;
    for r in [0.5, 1.0, 1.5, 3.0] {
        let f = r * spec.f_n_hz;
        let closed = ((1.0 + (2.0 * z * r).powi(2))
            / ((1.0 - r * r).powi(2) + (2.0 * z * r).powi(2)))
        .sqrt();
        let sim = sine_ratio(&p, f, 0.5);
        assert!(
            (sim / closed - 1.0).abs() < 2e-3,
            "r = {r}: simulated {sim}, closed form {closed}"
        );
    }
    // Biodynamic occupant: the time integration against the two-DOF
    // closed form of model::seat::linear.
    let p = SeatParams::new(&linear(OccupantModel::Biodynamic));
    for f in [0.8, 1.4, 2.5, 5.0, 8.0] {
        let closed = transmissibility(&p, f).norm();
        let sim = sine_ratio(&p, f, 0.5);
        assert!(
            (sim / closed - 1.0).abs() < 2e-3,
            "{f} Hz: simulated {sim}, closed form {closed}"
        );
    }
}

#[test]
fn the_end_stops_engage_only_beyond_the_free_travel() {
    let spec = linear(OccupantModel::Rigid);
    let p = SeatParams::new(&spec);
    let fs = 1000.0;
    // Relative displacement amplitude at resonance: |a| |T| / w^2 ~ ... ;
    // choose floor amplitudes that keep the pan inside and push it beyond
    // the free travel (40 mm).
    let run = |amp: f64| {
        let n = (30.0 * fs) as usize;
        let floor: Vec<f64> = (0..n)
            .map(|i| amp * (2.0 * PI * spec.f_n_hz * i as f64 / fs).sin())
            .collect();
        let c = ride_record(&p, &floor, fs).compression;
        let max = c.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let engaged = c.iter().filter(|v| v.abs() > p.free).count();
        (max, engaged)
    };
    let (small, hits_small) = run(0.5);
    assert!(small < p.free, "{small}");
    assert_eq!(hits_small, 0);
    let (large, hits_large) = run(4.0);
    assert!(large > p.free && hits_large > 0, "{large} {hits_large}");
    // The stops hold the pan near the end of the travel.
    assert!(large < p.half_travel + 0.01, "{large}");
}

fn truck_with(seat: Option<SeatSpec>) -> TruckSpec {
    let mut t = TruckSpec::cat775();
    t.seat = seat;
    t
}

fn seat_run(
    truck: &TruckSpec,
    dt: f64,
    duration: f64,
) -> (haulride::sim::Statistics, haulride::sim::TimeSeries) {
    let p = Prepared::new(truck, LoadCase::Empty).unwrap();
    let road = generated_road(truck, PAPER_GD0, 7, 1000.0).unwrap();
    let profile = DrivingProfile::new(30.0 / 3.6, duration, Manoeuvres::NONE).unwrap();
    p.run_recorded(&road, &profile, dt, 10.0).unwrap()
}

#[test]
fn the_seat_leaves_every_truck_result_unchanged() {
    let (s0, t0) = seat_run(&truck_with(None), 1e-3, 20.0);
    let (mut s1, t1) = seat_run(&TruckSpec::cat775(), 1e-3, 20.0);
    assert!(TruckSpec::cat775().seat.is_some(), "the preset has a seat");
    assert!(s1.seat_ride.is_some() && s0.seat_ride.is_none());
    s1.seat_ride = None;
    assert_eq!(s0, s1);
    assert_eq!(t0.seat_accel, t1.seat_accel);
    assert_eq!(t0.q, t1.q);
    assert!(t0.seat.is_none() && t1.seat.is_some());
}

#[test]
fn the_seat_in_the_truck_loop_converges_with_the_time_step() {
    // The seat is integrated by the truck's own RK4 steps, so its
    // figures converge as the truck's: halving the step from 1 ms moves
    // the pan's a_w by under 0.5 % (the truck's test), and by no more than
    // the floor's a_w moves (plus rounding), then less again at 0.25 ms.
    let truck = TruckSpec::cat775();
    let a_w = |dt: f64| {
        let (stats, series) = seat_run(&truck, dt, 30.0);
        let e = FloorAndPan::evaluate(
            &series,
            stats.seat_ride.as_ref(),
            -0.5,
            &ExposureSettings::default(),
        )
        .unwrap()
        .unwrap();
        (e.floor.a_w_mps2, e.pan.a_w_mps2, e.ride.compression_max_m)
    };
    let (f1, p1, c1) = a_w(1e-3);
    let (f2, p2, c2) = a_w(5e-4);
    let (f4, p4, c4) = a_w(2.5e-4);
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    for ((fa, pa, ca), (fb, pb, cb)) in [((f1, p1, c1), (f2, p2, c2)), ((f2, p2, c2), (f4, p4, c4))]
    {
        assert!(rel(pa, pb) < 5e-3, "pan a_w {pa} {pb}");
        assert!(
            rel(pa, pb) <= 2.0 * rel(fa, fb) + 1e-4,
            "pan {pa} {pb}, floor {fa} {fb}"
        );
        assert!(rel(ca, cb) < 5e-3, "compression {ca} {cb}");
    }
}

#[test]
fn a_rigid_seat_has_a_seat_value_of_one() {
    // The stiff limit: a linear seat with a rigid occupant and a natural
    // frequency far above the floor's content follows the floor, SEAT - 1
    // falling as (f / f_n)^2 (the base-excited |T| - 1 ~ (1 - 2 zeta^2)
    // r^2 at small r): 20, 40, 80 Hz.
    let dev: Vec<f64> = [20.0, 40.0, 80.0]
        .iter()
        .map(|&f_n_hz| {
            let rigid = SeatSpec {
                f_n_hz,
                zeta: 0.3,
                ..linear(OccupantModel::Rigid)
            };
            let (stats, series) = seat_run(&truck_with(Some(rigid)), 1e-3, 30.0);
            let e = FloorAndPan::evaluate(
                &series,
                stats.seat_ride.as_ref(),
                -0.5,
                &ExposureSettings::default(),
            )
            .unwrap()
            .unwrap();
            (e.seat_value - 1.0).abs()
        })
        .collect();
    assert!(dev[2] < 3e-3, "{dev:?}");
    assert!(dev[0] / dev[1] > 3.0 && dev[1] / dev[2] > 3.0, "{dev:?}");
}

#[test]
fn the_time_series_csv_carries_the_seat_pan_at_the_output_samples() {
    let (_, with) = seat_run(&TruckSpec::cat775(), 1e-3, 5.0);
    let (_, without) = seat_run(&truck_with(None), 1e-3, 5.0);
    let header = |csv: &str| -> Vec<String> {
        csv.lines()
            .next()
            .unwrap()
            .split(',')
            .map(String::from)
            .collect()
    };
    let csv = with.to_csv();
    let h = header(&csv);
    let bare = header(&without.to_csv());
    assert_eq!(h.len(), bare.len() + 2, "two seat columns with a seat");
    assert_eq!(&h[..bare.len()], &bare[..], "the truck's columns unchanged");
    assert_eq!(h[bare.len()], "seat_pan_accel_mps2");
    assert_eq!(h[bare.len() + 1], "seat_compression_mm");
    // Output at 10 Hz of a 1 ms run: sample k is integration step 100 k.
    assert_eq!(with.decimation, 100);
    let seat = with.seat.as_ref().unwrap();
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(rows.len(), with.time.len());
    let mut moved = 0;
    for (k, row) in rows.iter().enumerate() {
        let cells: Vec<f64> = row.split(',').map(|c| c.parse().unwrap()).collect();
        let pan = cells[bare.len()];
        let comp = cells[bare.len() + 1];
        let i = k * 100;
        assert!((pan - seat.pan_accel[i]).abs() <= 1e-6 * seat.pan_accel[i].abs().max(1e-3));
        assert!((comp - seat.compression[i] * 1e3).abs() <= 5e-5);
        if pan != 0.0 {
            moved += 1;
        }
    }
    assert!(moved > rows.len() / 2, "the pan moves on a rough road");
}
