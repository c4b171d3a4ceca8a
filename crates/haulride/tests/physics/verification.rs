//! Verification of the equations of motion (docs/model.md Sections 2-6, 11):
//! static equilibrium residual, energy conservation with damping off,
//! generalised forces against the potential energy, sign conventions of the
//! manoeuvre loads, symmetry, and RK4 time-step convergence.

#![allow(clippy::needless_range_loop)]

use haulride::input::load::LoadCase;
use haulride::input::manoeuvre::{DrivingProfile, Manoeuvres};
use haulride::input::truck::TruckSpec;
use haulride::model::{Inertial, Model, Params, RoadInput, N_DOF};
use haulride::road::RoadProfile;
use haulride::sim::scenario::{generated_road, Prepared, PAPER_GD0};
use haulride::sim::{integrate, Observer, StepView};

fn flat_road() -> RoadProfile {
    RoadProfile::new(0.05, vec![0.0; 40_001], vec![0.0; 40_001]).unwrap()
}

#[test]
fn static_equilibrium_residual_is_below_1e_6_of_the_largest_force() {
    let truck = TruckSpec::cat775();
    for load in [
        LoadCase::Empty,
        LoadCase::Loaded,
        LoadCase::Payload(32000.0),
    ] {
        let p = Prepared::new(&truck, load).unwrap();
        let eq = &p.equilibrium;
        let mut y = [0.0; 20];
        y[..N_DOF].copy_from_slice(&eq.q);
        let f = p.model.forces(&y, &RoadInput::default());
        let gf = p.model.generalised_forces(&f, &Inertial::default());
        let largest = f
            .tyre
            .iter()
            .chain(f.strut.iter())
            .fold(0.0f64, |m, v| m.max(v.abs()));
        let worst = gf.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(
            worst < 1e-6 * largest,
            "{load}: residual {worst} N vs {largest} N"
        );
        // Vertical balance: the tyres carry the whole truck.
        let total: f64 = f.tyre.iter().sum();
        let weight = p.model.params.total_mass() * 9.81;
        assert!((total / weight - 1.0).abs() < 1e-9, "{load}");
        // The accelerations vanish, so a run on a flat road stays put.
        let acc = p
            .model
            .accelerations(&y, &RoadInput::default(), &Inertial::default());
        assert!(acc.iter().all(|a| a.abs() < 1e-6), "{load}: {acc:?}");
    }
}

/// Records the total energy of a conservative model at every step.
struct EnergyProbe<'a> {
    model: &'a Model,
    energies: Vec<f64>,
}

impl Observer for EnergyProbe<'_> {
    fn observe(&mut self, s: &StepView) {
        self.energies.push(self.model.energy(s.state));
    }
}

#[test]
fn energy_is_conserved_with_damping_off_and_no_road() {
    let truck = TruckSpec::cat775();
    for load in [LoadCase::Empty, LoadCase::Loaded] {
        let model = Model::new(&Params::new(&truck, load)).without_damping();
        let mut p = Prepared::from_model(model).unwrap();
        let e_static = p.model.energy(&p.equilibrium.state());
        // Displace every body from rest: heave, roll and pitch.
        let kick = [
            0.01, 0.01, -0.01, 0.02, 0.005, 0.004, 0.005, -0.004, 0.006, 0.003,
        ];
        for i in 0..N_DOF {
            p.equilibrium.q[i] += kick[i];
        }
        let profile = DrivingProfile::new(1.0, 10.0, Manoeuvres::NONE).unwrap();
        let mut probe = EnergyProbe {
            model: &p.model,
            energies: vec![],
        };
        integrate(
            &p.model,
            &p.equilibrium,
            &flat_road(),
            &profile,
            1e-3,
            &mut probe,
        )
        .unwrap();
        let e0 = probe.energies[0];
        let oscillation = e0 - e_static;
        assert!(
            oscillation > 100.0,
            "{load}: the kick stores {oscillation} J"
        );
        let drift = probe
            .energies
            .iter()
            .fold(0.0f64, |m, e| m.max((e - e0).abs()));
        // Drift relative to the energy of the oscillation itself (far
        // stricter than relative to the total energy, whose gravity part
        // depends on the reference).
        assert!(
            drift / oscillation < 1e-3,
            "{load}: energy drift {drift} J of {oscillation} J"
        );
    }
}

#[test]
fn generalised_forces_are_minus_the_gradient_of_the_potential() {
    let truck = TruckSpec::cat775();
    let model = Model::new(&Params::new(&truck, LoadCase::Loaded)).without_damping();
    let p = Prepared::from_model(model).unwrap();
    let mut q = p.equilibrium.q;
    // A general configuration away from equilibrium, all tyres loaded.
    let off = [
        0.004, 0.003, -0.002, 0.01, 0.004, -0.003, 0.003, -0.002, 0.004, 0.002,
    ];
    for i in 0..N_DOF {
        q[i] += off[i];
    }
    let mut y = [0.0; 20];
    y[..N_DOF].copy_from_slice(&q);
    let f = p.model.forces(&y, &RoadInput::default());
    let gf = p.model.generalised_forces(&f, &Inertial::default());
    for i in 0..N_DOF {
        let h = 1e-6;
        let (mut yp, mut ym) = (y, y);
        yp[i] += h;
        ym[i] -= h;
        let dv = (p.model.energy(&yp) - p.model.energy(&ym)) / (2.0 * h);
        let scale = gf[i].abs().max(1e3);
        assert!(
            (gf[i] + dv).abs() < 1e-5 * scale.max(dv.abs()),
            "DOF {i}: Q = {} but -dV/dq = {}",
            gf[i],
            -dv
        );
    }
}

/// Keeps the state at chosen times.
struct Snapshots {
    times: Vec<f64>,
    states: Vec<[f64; 20]>,
}

impl Observer for Snapshots {
    fn observe(&mut self, s: &StepView) {
        if self.times.iter().any(|t| (s.time - t).abs() < 0.5e-3) {
            self.states.push(*s.state);
        }
    }
}

#[test]
fn manoeuvre_loads_follow_the_sign_conventions() {
    // Start from rest: the nose lifts (theta_b > 0) while accelerating;
    // a lane change to the left (a_y > 0) raises the left side (phi_b > 0).
    let truck = TruckSpec::cat775();
    let p = Prepared::new(&truck, LoadCase::Loaded).unwrap();
    let profile = DrivingProfile::new(20.0 / 3.6, 60.0, Manoeuvres::STANDARD).unwrap();
    // Peak a_y of the lane change: a quarter into the 8 s window on T/2.
    let t_left = 0.5 * (60.0 - 8.0) + 2.0;
    let mut snaps = Snapshots {
        times: vec![
            0.5 * profile.t_accel,
            t_left + 0.3,
            t_left + 4.3,
            60.0 - 0.5 * profile.t_accel,
        ],
        states: vec![],
    };
    integrate(
        &p.model,
        &p.equilibrium,
        &flat_road(),
        &profile,
        1e-3,
        &mut snaps,
    )
    .unwrap();
    let q0 = p.equilibrium.q;
    let [accel, left, right, brake] = &snaps.states[..] else {
        panic!("four snapshots expected, got {}", snaps.states.len());
    };
    assert!(accel[5] - q0[5] > 1e-4, "nose up while accelerating");
    assert!(brake[5] - q0[5] < -1e-4, "nose down while braking");
    assert!(left[4] - q0[4] > 1e-4, "left side up when a_y points left");
    assert!(
        right[4] - q0[4] < -1e-4,
        "left side down when a_y points right"
    );
}

#[test]
fn a_symmetric_truck_on_a_symmetric_road_does_not_roll() {
    let mut truck = TruckSpec::cat775();
    truck.cabin.y_c_m = 0.0;
    let p = Prepared::new(&truck, LoadCase::Empty).unwrap();
    let road = generated_road(&truck, PAPER_GD0, 3, 1000.0).unwrap();
    let road = RoadProfile::new(road.dx(), road.left().to_vec(), road.left().to_vec()).unwrap();
    let profile = DrivingProfile::new(30.0 / 3.6, 20.0, Manoeuvres::NONE).unwrap();
    let stats = p.run(&road, &profile, 1e-3).unwrap();
    assert!(p.equilibrium.q[4].abs() < 1e-12);
    assert!(stats.dof_rms(4) < 1e-9, "roll {}", stats.dof_rms(4));
    assert!(stats.dof_rms(9) < 1e-9);
    assert!(stats.cabin_accel_rms() > 0.1);
}

#[test]
fn halving_the_step_changes_the_outputs_by_less_than_half_a_percent() {
    // The optimisation scenario (docs/model.md Section 8): 50 s with start, lane change
    // and brake, empty at 30 km/h and loaded at 20 km/h.
    let truck = TruckSpec::cat775();
    let road = generated_road(&truck, PAPER_GD0, 1, 1000.0).unwrap();
    for (load, kmh) in [(LoadCase::Empty, 30.0), (LoadCase::Loaded, 20.0)] {
        let p = Prepared::new(&truck, load).unwrap();
        let profile = DrivingProfile::new(kmh / 3.6, 50.0, Manoeuvres::STANDARD).unwrap();
        let coarse = p.run(&road, &profile, 1e-3).unwrap();
        let fine = p.run(&road, &profile, 0.5e-3).unwrap();
        let pairs = [
            (
                "cabin acceleration",
                coarse.cabin_accel_rms(),
                fine.cabin_accel_rms(),
            ),
            ("chassis roll", coarse.dof_rms(4), fine.dof_rms(4)),
            ("chassis pitch", coarse.dof_rms(5), fine.dof_rms(5)),
            (
                "FL gas pressure",
                coarse.gas_pressure_rms()[0],
                fine.gas_pressure_rms()[0],
            ),
            (
                "RR gas pressure",
                coarse.gas_pressure_rms()[3],
                fine.gas_pressure_rms()[3],
            ),
            ("FL max stroke", coarse.stroke_max[0], fine.stroke_max[0]),
        ];
        for (name, a, b) in pairs {
            let rel = (a / b - 1.0).abs();
            assert!(rel < 5e-3, "{load}: {name} changes by {:.3} %", rel * 100.0);
        }
    }
}
