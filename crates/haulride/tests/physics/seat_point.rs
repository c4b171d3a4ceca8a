//! The seat point of the whole-body vibration evaluation (docs/model.md
//! Sections 1 and 9): its signal is `z_ddot_c + x*theta_ddot_c +
//! y*phi_ddot_c`, and moving it changes the seat figures but never the
//! cabin-CG ones.

use haulride::comfort::{ExposureSettings, Weighting};
use haulride::input::load::LoadCase;
use haulride::input::manoeuvre::{DrivingProfile, Manoeuvres};
use haulride::input::truck::TruckSpec;
use haulride::sim::scenario::{generated_road, Prepared, PAPER_GD0};
use haulride::sim::{CabinWbv, MeasurementPoint, Statistics, TimeSeries};

fn run(seat_x: f64, seat_y: f64) -> (Prepared, Statistics, TimeSeries) {
    let mut truck = TruckSpec::cat775();
    truck.cabin.seat_x_m = seat_x;
    truck.cabin.seat_y_m = seat_y;
    let p = Prepared::new(&truck, LoadCase::Empty).unwrap();
    let road = generated_road(&truck, PAPER_GD0, 7, 1000.0).unwrap();
    let profile = DrivingProfile::new(30.0 / 3.6, 10.0, Manoeuvres::NONE).unwrap();
    // Output at the integration rate, so every step has its q_ddot.
    let (stats, series) = p.run_recorded(&road, &profile, 1e-3, 1000.0).unwrap();
    (p, stats, series)
}

fn wbv(series: &TimeSeries, stats: &Statistics, point: MeasurementPoint) -> CabinWbv {
    CabinWbv::evaluate(
        series,
        stats,
        point,
        Weighting::Wk,
        &ExposureSettings::default(),
    )
    .unwrap()
}

#[test]
fn the_preset_seat_point_is_the_documented_driver_seat() {
    let truck = TruckSpec::cat775();
    assert_eq!((truck.cabin.seat_x_m, truck.cabin.seat_y_m), (-0.30, 0.20));
    let p = Prepared::new(&truck, LoadCase::Empty).unwrap();
    assert_eq!(p.seat(), (-0.30, 0.20));
}

#[test]
fn the_seat_signal_is_heave_plus_pitch_and_roll_lever_arms() {
    let (x, y) = (-0.45, 0.35);
    let (_, _, s) = run(x, y);
    assert_eq!(s.seat_accel.len(), s.q_ddot.len());
    assert_eq!(s.cabin_accel.len(), s.q_ddot.len());
    for (k, a) in s.q_ddot.iter().enumerate() {
        // DOF order (docs/model.md Section 2): 0 z_c, 1 phi_c, 2 theta_c.
        let expected = a[0] + x * a[2] + y * a[1];
        assert!((s.seat_accel[k] - expected).abs() <= 1e-12 * (1.0 + expected.abs()));
        assert_eq!(s.cabin_accel[k], a[0]);
    }
}

#[test]
fn a_seat_offset_changes_the_seat_figures_but_not_the_cg_ones() {
    let (_, stats0, series0) = run(0.0, 0.0);
    let (_, stats1, series1) = run(-0.45, 0.35);

    // The CG: the same signal and the same evaluation whatever the seat.
    assert_eq!(series0.cabin_accel, series1.cabin_accel);
    assert_eq!(stats0.cabin_accel_rms(), stats1.cabin_accel_rms());
    let cg0 = wbv(&series0, &stats0, MeasurementPoint::Cg);
    let cg1 = wbv(&series1, &stats1, MeasurementPoint::Cg);
    assert_eq!(cg0, cg1);
    assert_eq!((cg1.point_x_m, cg1.point_y_m), (0.0, 0.0));
    assert_eq!(cg1.unweighted_rms_mps2, stats1.cabin_accel_rms());

    // A seat at the CG is the CG.
    let seat0 = wbv(&series0, &stats0, MeasurementPoint::Seat);
    assert_eq!(seat0.evaluation, cg0.evaluation);
    assert_eq!(stats0.seat_accel_rms(), stats0.cabin_accel_rms());

    // An offset seat adds roll and pitch: other numbers, both unweighted
    // and weighted.
    let seat1 = wbv(&series1, &stats1, MeasurementPoint::Seat);
    assert_eq!((seat1.point_x_m, seat1.point_y_m), (-0.45, 0.35));
    assert_eq!(seat1.unweighted_rms_mps2, stats1.seat_accel_rms());
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    assert!(
        rel(stats1.seat_accel_rms(), stats1.cabin_accel_rms()) > 1e-3,
        "seat {} vs CG {}",
        stats1.seat_accel_rms(),
        stats1.cabin_accel_rms()
    );
    assert!(rel(seat1.evaluation.a_w_mps2, cg1.evaluation.a_w_mps2) > 1e-3);
    assert!(seat1.describe_point().contains("x = -0.45 m, y = +0.35 m"));
}
