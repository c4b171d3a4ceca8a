//! Verification of the controlled struts (docs/control.md Section 9): a
//! controller with zero gains is the passive model bit for bit, every
//! kernel gives the same bits, the semi-active valve only dissipates, and
//! the active strut's pump work is the change of the stored energy.

use haulride::control::active::ActiveLanes;
use haulride::control::design::{ActiveParams, LawParams, SemiActiveParams};
use haulride::control::hardware::ControlHardware;
use haulride::control::semi_active::SemiActiveLanes;
use haulride::input::load::LoadCase;
use haulride::input::manoeuvre::{DrivingProfile, Manoeuvres};
use haulride::input::truck::TruckSpec;
use haulride::lanes::Kernel;
use haulride::model::kernel::pack_states;
use haulride::model::{solve_equilibrium, Inertial, Model, Params, RoadInput, State, N_DOF};
use haulride::sim::controlled::{integrate_batch_controlled, ControlLanes, ControlSetup};
use haulride::sim::rk4::{run_controlled, Drive, LaneObserver, LaneStep};
use haulride::sim::scenario::generated_road;
use haulride::sim::side_by_side::{integrate_batch_with, DriveTable};

/// Eight designs of the empty truck, bump stops at 250 mm, with their
/// equilibria.
fn designs() -> (TruckSpec, Vec<Model>, Vec<State>) {
    let truck = TruckSpec::cat775();
    let mut models = vec![];
    let mut states = vec![];
    for l in 0..8 {
        let mut t = truck.clone();
        t.strut.front.P_g0_kpa = 2200.0 + 100.0 * l as f64;
        t.strut.rear.V_g0_l = 3.0 + 0.35 * l as f64;
        t.strut.front.D_dv_mm = 3.0 + 0.7 * l as f64;
        let m = Model::new(&Params::new(&t, LoadCase::Empty)).with_bump_stops_at(0.25);
        states.push(solve_equilibrium(&m).unwrap().state());
        models.push(m);
    }
    (truck, models, states)
}

fn law(beta_sky: f64, c_gnd: f64, beta_edge: f64) -> LawParams {
    LawParams {
        beta_sky: [beta_sky, 0.8 * beta_sky],
        c_gnd_kns_per_m: [c_gnd, c_gnd],
        beta_edge,
        edge_mm: 30.0,
        band_mm: [3.0, 247.0],
    }
}

fn semi(beta_sky: f64, c_gnd: f64, beta_edge: f64, rest_weight: f64) -> SemiActiveParams {
    SemiActiveParams {
        law: law(beta_sky, c_gnd, beta_edge),
        rest_weight,
        valve_min_mm: [1.5, 1.5],
        valve_max_mm: [12.0, 12.0],
    }
}

/// Every output of a recorded run (the statistics and every sample of the
/// time series) with the control section absent, and with a controller
/// present whose gains are zero (semi-active at its rest area; active with
/// levelling off), is the same bit for bit.
#[test]
fn control_off_gives_every_passive_sample() {
    use haulride::control::design::ControlDesign;
    use haulride::control::section::ControlSection;
    use haulride::sim::scenario::Prepared;
    // The truck alone (the seat rides a controlled truck as a passive one:
    // `a_controlled_truck_carries_the_seat_without_feeling_it`).
    let mut truck = TruckSpec::cat775();
    truck.seat = None;
    let profile = DrivingProfile::new(30.0 / 3.6, 8.0, Manoeuvres::NONE).unwrap();
    let road = generated_road(&truck, 2000e-6, 5, 200.0).unwrap();
    let prepared = Prepared::new(&truck, LoadCase::Empty).unwrap();
    let (stats, series) = prepared
        .run_recorded(&road, &profile, 1e-3, 1000.0)
        .unwrap();
    assert!(series.time.len() > 7000);
    let mut sections = vec![ControlSection::default()];
    let mut semi_off = ControlSection {
        controller: ControlDesign::SemiActive(Default::default()),
        ..Default::default()
    };
    semi_off.sensor.accel_bias_mps2 = 0.3;
    sections.push(semi_off);
    let mut active_off = ControlSection {
        controller: ControlDesign::Active(Default::default()),
        ..Default::default()
    };
    active_off.pump.levelling_s = 0.0;
    sections.push(active_off);
    for section in &sections {
        let run = prepared
            .run_recorded_controlled(&road, &profile, 1e-3, 1000.0, section, 5)
            .unwrap();
        let kind = section.controller.kind();
        assert_eq!(run.stats, stats, "{kind}");
        assert_eq!(run.series, series, "{kind}");
        assert_eq!(run.control.is_some(), kind != "passive");
    }
    // A controller that acts changes the ride (the comparison can fail).
    let mut on = ControlSection {
        controller: ControlDesign::SemiActive(semi(10.0, 0.0, 0.0, 0.5)),
        ..Default::default()
    };
    on.sensor.accel_noise_mps2 = 0.0;
    let run = prepared
        .run_recorded_controlled(&road, &profile, 1e-3, 1000.0, &on, 5)
        .unwrap();
    assert_ne!(run.series, series);
}

/// The suspended seat rides a controlled truck as it rides a passive one:
/// the truck's every statistic and sample are those of the controlled run
/// without a seat, and the seat's own signals and statistics are there.
#[test]
fn a_controlled_truck_carries_the_seat_without_feeling_it() {
    use haulride::control::design::ControlDesign;
    use haulride::control::section::ControlSection;
    use haulride::sim::scenario::Prepared;
    let with_seat = TruckSpec::cat775();
    assert!(with_seat.seat.is_some());
    let mut bare = with_seat.clone();
    bare.seat = None;
    let profile = DrivingProfile::new(30.0 / 3.6, 8.0, Manoeuvres::NONE).unwrap();
    let road = generated_road(&bare, 2000e-6, 5, 200.0).unwrap();
    let sections = [
        ControlSection {
            controller: ControlDesign::SemiActive(semi(10.0, 0.0, 0.0, 0.5)),
            ..Default::default()
        },
        ControlSection {
            controller: ControlDesign::Active(ActiveParams {
                law: law(8.0, 0.0, 0.0),
            }),
            ..Default::default()
        },
    ];
    for section in &sections {
        let kind = section.controller.kind();
        let run = |truck: &TruckSpec| {
            Prepared::new(truck, LoadCase::Empty)
                .unwrap()
                .run_recorded_controlled(&road, &profile, 1e-3, 100.0, section, 5)
                .unwrap()
        };
        let (seated, alone) = (run(&with_seat), run(&bare));
        let mut stats = seated.stats.clone();
        assert!(
            stats.seat_ride.is_some() && alone.stats.seat_ride.is_none(),
            "{kind}"
        );
        stats.seat_ride = None;
        assert_eq!(stats, alone.stats, "{kind}");
        let signals = seated.series.seat.clone().expect("the seat's signals");
        assert_eq!(
            signals.pan_accel.len(),
            seated.series.seat_accel.len(),
            "{kind}"
        );
        let mut series = seated.series.clone();
        series.seat = None;
        assert_eq!(series, alone.series, "{kind}");
        assert_eq!(seated.control, alone.control, "{kind}");
        // The pan moves, and not as the floor does.
        assert!(signals.pan_accel.iter().any(|a| a.abs() > 0.1), "{kind}");
        assert_ne!(signals.pan_accel, seated.series.seat_accel, "{kind}");
    }
}

fn kernels() -> Vec<Kernel> {
    Kernel::ALL.into_iter().filter(|k| k.available()).collect()
}

#[test]
fn zero_gains_give_the_passive_bits_on_every_kernel() {
    let (truck, models, states) = designs();
    let profile = DrivingProfile::new(30.0 / 3.6, 12.0, Manoeuvres::NONE).unwrap();
    let road = generated_road(&truck, 2000e-6, 3, 200.0).unwrap();
    let table = DriveTable::new(&road, models[0].params.L, &profile, 1e-3).unwrap();
    let refs: Vec<&Model> = models.iter().collect();
    let ys: Vec<&State> = states.iter().collect();
    let batch = Model::side_by_side(&refs);
    let y0 = pack_states(&ys);
    let hw = ControlHardware {
        pump: haulride::control::hardware::PumpSpec {
            levelling_s: 0.0,
            ..Default::default()
        },
        ..Default::default()
    };
    let zero_semi = semi(0.0, 0.0, 0.0, 1.0);
    let zero_active = ActiveParams {
        law: law(0.0, 0.0, 0.0),
    };
    for kernel in kernels() {
        let mut first_liftoff: Option<Vec<[f64; 6]>> = None;
        let passive = integrate_batch_with(kernel, &batch, &y0, &table, None);
        let setups = [
            ControlLanes::SemiActive(
                refs.iter()
                    .zip(&ys)
                    .map(|(m, y)| (*m, *y, &zero_semi))
                    .collect(),
            ),
            ControlLanes::Active(
                refs.iter()
                    .zip(&ys)
                    .map(|(m, y)| (*m, *y, &zero_active))
                    .collect(),
            ),
        ];
        for lanes in setups {
            let setup = ControlSetup {
                hardware: &hw,
                noise_seed: 3,
                lanes,
            };
            let (run, ctl) = integrate_batch_controlled(kernel, &batch, &y0, &table, None, &setup);
            assert_eq!(run, passive, "{}", kernel.name());
            // Both controllers count the passive run's lift-off alike.
            let liftoff: Vec<[f64; 6]> = ctl.iter().map(|c| c.liftoff_s).collect();
            match &first_liftoff {
                None => first_liftoff = Some(liftoff),
                Some(l) => assert_eq!(&liftoff, l),
            }
        }
    }
}

#[test]
fn a_controlled_batch_gives_the_same_bits_on_every_kernel() {
    let (truck, models, states) = designs();
    let profile = DrivingProfile::new(30.0 / 3.6, 12.0, Manoeuvres::NONE).unwrap();
    let road = generated_road(&truck, 2000e-6, 4, 200.0).unwrap();
    let table = DriveTable::new(&road, models[0].params.L, &profile, 1e-3).unwrap();
    let refs: Vec<&Model> = models.iter().collect();
    let ys: Vec<&State> = states.iter().collect();
    let batch = Model::side_by_side(&refs);
    let y0 = pack_states(&ys);
    let hw = ControlHardware::default();
    let s: Vec<SemiActiveParams> = (0..8)
        .map(|l| semi(4.0 + 2.0 * l as f64, 20.0, 30.0, 0.5))
        .collect();
    let a: Vec<ActiveParams> = (0..8)
        .map(|l| ActiveParams {
            law: law(2.0 + l as f64, 10.0, 20.0),
        })
        .collect();
    let semi_lanes = || ControlLanes::SemiActive((0..8).map(|l| (refs[l], ys[l], &s[l])).collect());
    let active_lanes = || ControlLanes::Active((0..8).map(|l| (refs[l], ys[l], &a[l])).collect());
    for which in 0..2 {
        let make = || {
            if which == 0 {
                semi_lanes()
            } else {
                active_lanes()
            }
        };
        let runs: Vec<_> = kernels()
            .into_iter()
            .map(|k| {
                let setup = ControlSetup {
                    hardware: &hw,
                    noise_seed: 4,
                    lanes: make(),
                };
                integrate_batch_controlled(k, &batch, &y0, &table, None, &setup)
            })
            .collect();
        // The kernels of one arithmetic (fused multiply-adds or not) give
        // the same bits.
        let ks = kernels();
        for i in 0..ks.len() {
            for k in i + 1..ks.len() {
                if ks[i].fused() == ks[k].fused() {
                    assert_eq!(runs[i], runs[k], "{} vs {}", ks[i].name(), ks[k].name());
                }
            }
        }
        // The controller changed the ride.
        let passive = integrate_batch_with(Kernel::Scalar, &batch, &y0, &table, None);
        assert_ne!(
            runs[0].0.runs[3].int_cabin_acc2,
            passive.runs[3].int_cabin_acc2
        );
    }
}

/// A flat road, no manoeuvre.
struct Flat;

impl Drive for Flat {
    type Input = (RoadInput, Inertial);
    fn input(&mut self, _: usize) -> (RoadInput, Inertial) {
        (RoadInput::default(), Inertial::default())
    }
}

/// The energy of `model` at every step point, with the gas of strut `j`
/// at its gas stroke `s + V_oil/A` (`oil` per step point, or none), and
/// the oil's dissipation `int F_oil s_dot dt` (trapezoid).
struct Energy<'a> {
    model: &'a Model,
    strokes: Vec<[f64; 4]>,
    energy: Vec<f64>,
    oil_power: Vec<f64>,
}

impl LaneObserver<f64, (RoadInput, Inertial)> for Energy<'_> {
    fn observe(&mut self, s: &LaneStep<'_, f64, (RoadInput, Inertial)>) {
        self.energy.push(self.model.energy(s.state));
        self.strokes.push(s.forces.stroke);
        self.oil_power.push(
            (0..4)
                .map(|j| s.forces.oil[j] * s.forces.stroke_rate[j])
                .sum(),
        );
    }
}

/// The empty truck, every damper off, set moving from its equilibrium
/// (chassis heave, pitch and roll rates, a wheel moving).
fn conservative_start() -> (Model, State) {
    let truck = TruckSpec::cat775();
    let m = Model::new(&Params::new(&truck, LoadCase::Empty))
        .with_bump_stops_at(0.25)
        .without_damping();
    let mut y = solve_equilibrium(&m).unwrap().state();
    y[N_DOF + 3] = 0.25;
    y[N_DOF + 4] = 0.05;
    y[N_DOF + 5] = -0.04;
    y[N_DOF + 6] = -0.3;
    (m, y)
}

/// The semi-active run of [`conservative_start`] at a step `dt` over 4 s:
/// checks that the valve only dissipates and returns the relative
/// difference between the energy lost and the oil's dissipation.
fn semi_dissipation(dt: f64) -> f64 {
    let (m, y0) = conservative_start();
    let params = semi(12.0, 30.0, 40.0, 0.3);
    let hw = ControlHardware::default();
    let n = (4.0 / dt).round() as usize;
    let mut c = SemiActiveLanes::<f64>::new(&[(&m, &y0, &params)], &hw, dt, n, 1, true);
    let mut probe = Energy {
        model: &m,
        strokes: vec![],
        energy: vec![],
        oil_power: vec![],
    };
    let failure = run_controlled(m.kernel(), &y0, dt, n, &mut Flat, &mut probe, &mut c);
    assert!(failure[0].is_none());
    let e = &probe.energy;
    let scale = e[0] - e.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!(scale > 100.0, "the valve took {scale} J");
    // The oil force always opposes the stroke rate ...
    assert!(probe.oil_power.iter().all(|p| *p >= 0.0));
    // ... so the energy never grows (up to RK4's error per step) ...
    for i in 1..e.len() {
        assert!(
            e[i] <= e[i - 1] + 1e-9 * scale,
            "step {i}: {} -> {}",
            e[i - 1],
            e[i]
        );
    }
    // ... and what it loses is the oil's dissipation.
    let p = &probe.oil_power;
    let dissipated: f64 = (1..p.len()).map(|i| 0.5 * (p[i - 1] + p[i]) * dt).sum();
    let lost = e[0] - e[e.len() - 1];
    // The valve moved over its range.
    let rows = &c.trace().unwrap().rows;
    let areas: Vec<f64> = rows.iter().map(|r| r.valve_area_m2[0]).collect();
    let (lo, hi) = areas
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), v| (a.min(*v), b.max(*v)));
    assert!(hi > 3.0 * lo, "{lo} .. {hi}");
    lost / dissipated - 1.0
}

#[test]
fn the_semi_active_valve_only_dissipates() {
    // The energy lost is the oil's dissipation up to the trapezoid rule's
    // error across the valve's held steps (the coefficient jumps at each
    // step point), which is first order in the step.
    let e1 = semi_dissipation(1e-3);
    let e2 = semi_dissipation(0.5e-3);
    assert!(e1.abs() < 2e-2, "{e1}");
    let ratio = e2 / e1;
    assert!((0.35..0.65).contains(&ratio), "{e1} then {e2}");
}

/// The pump's hydraulic work against the change of the stored energy
/// (the gas at its gas stroke), relative, for a step `dt`.
fn active_balance(dt: f64) -> f64 {
    let (m, y0) = conservative_start();
    let params = ActiveParams {
        law: law(8.0, 20.0, 30.0),
    };
    let hw = ControlHardware::default();
    let n = (3.0 / dt).round() as usize;
    let mut c = ActiveLanes::<f64>::new(&[(&m, &y0, &params)], &hw, dt, n, 1, true);
    let mut probe = Energy {
        model: &m,
        strokes: vec![],
        energy: vec![],
        oil_power: vec![],
    };
    let failure = run_controlled(m.kernel(), &y0, dt, n, &mut Flat, &mut probe, &mut c);
    assert!(failure[0].is_none());
    let rows = &c.trace().unwrap().rows;
    assert_eq!(rows.len(), probe.energy.len());
    let stored = |i: usize| {
        let mut e = probe.energy[i];
        for j in 0..4 {
            let (g, s, v) = (&m.gas[j], probe.strokes[i][j], rows[i].oil_volume_m3[j]);
            e += g.energy(s + v / g.area) - g.energy(s);
        }
        e
    };
    let change = stored(n) - stored(0);
    let stats = &c.statistics()[0];
    let work: f64 = stats.hydraulic_work_j.unwrap().iter().sum();
    let pump: f64 = stats.pump_work_j.unwrap().iter().sum();
    assert!(work.abs() > 50.0 && pump > work, "{work} J, pump {pump} J");
    assert!(rows.iter().any(|r| r.oil_volume_m3[0].abs() > 1e-5));
    (change - work) / pump
}

#[test]
fn the_active_strut_balances_pump_work_and_stored_energy() {
    let e1 = active_balance(1e-3);
    let e2 = active_balance(0.5e-3);
    // To 1e-4 of the pump work at both steps.
    assert!(e1.abs() < 1e-4, "{e1}");
    assert!(e2.abs() < 1e-4, "{e2}");
}

/// A truck file's `[control]` section: read with its defaults, written
/// back, and every value out of range named with the file, the key, the
/// value and the range.
#[test]
fn the_control_section_of_a_truck_file() {
    use haulride::control::design::ControlDesign;
    use haulride::input::truck::CAT775_TOML;
    let with = |extra: &str| TruckSpec::from_toml_str(&format!("{CAT775_TOML}\n{extra}"), "t.toml");
    let t = with(
        "[control.controller]\nkind = \"semi-active\"\nrest_weight = 0.4\n\
         [control.controller.law]\nbeta_sky = [8.0, 6.0]\n[control.valve]\nlag_s = 0.01\n",
    )
    .unwrap();
    match &t.control.controller {
        ControlDesign::SemiActive(p) => {
            assert_eq!(p.rest_weight, 0.4);
            assert_eq!(p.law.beta_sky, [8.0, 6.0]);
            assert_eq!(p.law.band_mm, [3.0, 247.0]);
            assert_eq!(p.valve_max_mm, [12.0, 12.0]);
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(t.control.valve.lag_s, 0.01);
    assert_eq!(t.control.pump.flow_max_lps, 1.5);
    let back = TruckSpec::from_toml_str(&t.to_toml_string(), "back.toml").unwrap();
    assert_eq!(back, t);
    // The preset has no section and writes none.
    assert!(!TruckSpec::cat775().to_toml_string().contains("[control"));
    for (extra, key, value) in [
        ("[control.pump]\npower_max_kw = -1.0\n", "control.pump.power_max_kw", "-1"),
        ("[control.valve]\nlag_s = 2.0\n", "control.valve.lag_s", "2"),
        (
            "[control.controller]\nkind = \"active\"\n[control.controller.law]\nbeta_sky = [500.0, 1.0]\n",
            "control.controller.law.beta_sky[0]",
            "500",
        ),
        (
            "[control.controller]\nkind = \"semi-active\"\nvalve_max_mm = [4.0, 12.0]\n",
            "control.controller.valve_max_mm[0]",
            "4",
        ),
    ] {
        let e = with(extra).unwrap_err().to_string();
        assert!(e.contains("t.toml") && e.contains(key) && e.contains(value), "{e}");
        assert!(e.contains("is not allowed"), "{e}");
    }
    let e = with("[control.controller]\nkind = \"magic\"\n")
        .unwrap_err()
        .to_string();
    assert!(e.contains("t.toml") && e.contains("magic"), "{e}");
}

/// A design file may carry a controller beside the strut values.
#[test]
fn a_design_file_with_a_control_block() {
    use haulride::control::design::ControlDesign;
    use haulride::input::design_file::DesignFile;
    let dir = std::env::temp_dir().join(format!("haulride-ctl-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("d.json");
    std::fs::write(
        &path,
        r#"{"D_dvf_mm": 5.0, "control": {"kind": "active", "law": {"beta_sky": [9, 7]}}}"#,
    )
    .unwrap();
    let file = DesignFile::read(&path).unwrap();
    assert_eq!(file.struts.get("D_dvf_mm"), Some(5.0));
    assert_eq!(file.seat, None);
    match file.control {
        Some(ControlDesign::Active(a)) => assert_eq!(a.law.beta_sky, [9.0, 7.0]),
        other => panic!("{other:?}"),
    }
    std::fs::write(
        &path,
        r#"{"D_dvf_mm": 5.0, "control": {"kind": "active", "lawz": 1}}"#,
    )
    .unwrap();
    let e = DesignFile::read(&path).unwrap_err().to_string();
    assert!(e.contains("d.json") && e.contains("lawz"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Controlled designs through a scenario give the same outcomes on one
/// thread and on three (the groups of lanes are independent).
#[test]
fn controlled_outcomes_do_not_depend_on_the_thread_count() {
    use haulride::control::design::ControlDesign;
    use haulride::control::evaluate::evaluate_controlled;
    use haulride::input::design::Design;
    use haulride::tuning::{Evaluator, RunCase, TuningScenario};
    let truck = TruckSpec::cat775();
    let scenario = TuningScenario {
        cases: vec![RunCase {
            load: LoadCase::Empty,
            speed_kmh: 30.0,
            duration_s: 4.0,
        }],
        road_seed: 7,
        manoeuvres: Manoeuvres::NONE,
        ..TuningScenario::default()
    };
    let ev = Evaluator::single(&truck, &scenario).unwrap();
    let r = *Design::of_truck(&truck).values();
    let designs: Vec<([f64; 8], ControlDesign)> = (0..11)
        .map(|i| {
            let mut x = r;
            x[6] = 3.0 + 0.4 * i as f64;
            (
                x,
                ControlDesign::SemiActive(semi(2.0 * i as f64, 10.0, 20.0, 0.5)),
            )
        })
        .collect();
    let hw = ControlHardware::default();
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| evaluate_controlled(&ev, &designs, &hw))
    };
    let one = run(1);
    assert_eq!(one.len(), 11);
    assert!(one.iter().all(|o| o.failed.is_none()));
    assert_eq!(run(3), one);
    // The gains differ, so do the outcomes.
    assert_ne!(one[0].objectives, one[10].objectives);
}

/// A design that cannot be run fails alone: the other lanes of its group
/// give the values they give without it, and a design without static
/// equilibrium carries the passive evaluation's graded penalty.
#[test]
fn a_failing_design_leaves_the_rest_of_its_group_unchanged() {
    use haulride::control::design::ControlDesign;
    use haulride::control::evaluate::evaluate_controlled;
    use haulride::input::design::Design;
    use haulride::tuning::{Evaluator, RunCase, TuningScenario, NO_EQUILIBRIUM_PENALTY};
    let truck = TruckSpec::cat775();
    let scenario = TuningScenario {
        cases: vec![RunCase {
            load: LoadCase::Empty,
            speed_kmh: 30.0,
            duration_s: 4.0,
        }],
        road_seed: 7,
        manoeuvres: Manoeuvres::NONE,
        ..TuningScenario::default()
    };
    let ev = Evaluator::single(&truck, &scenario).unwrap();
    let r = *Design::of_truck(&truck).values();
    // The rear gas charge at the top of its range lifts the empty truck's
    // rear axle off its struts' rest: no static equilibrium.
    let mut bad = r;
    bad[1] = 3000.0;
    let c = ControlDesign::SemiActive(semi(10.0, 10.0, 20.0, 0.5));
    let good = vec![(r, c.clone()), (r, c.clone())];
    let mixed = vec![(r, c.clone()), (bad, c.clone()), (r, c)];
    let hw = ControlHardware::default();
    let alone = evaluate_controlled(&ev, &good, &hw);
    let with = evaluate_controlled(&ev, &mixed, &hw);
    assert!(alone.iter().all(|o| o.failed.is_none()));
    assert_eq!(with[0], alone[0]);
    assert_eq!(with[2], alone[1]);
    let f = &with[1];
    assert!(
        f.failed.as_deref().unwrap().contains("equilibrium"),
        "{f:?}"
    );
    assert!(
        f.violation.is_finite() && f.violation >= NO_EQUILIBRIUM_PENALTY,
        "{}",
        f.violation
    );
}
