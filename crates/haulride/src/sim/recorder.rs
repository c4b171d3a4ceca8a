//! Time histories of a run: every signal at a decimated output rate, and
//! the cabin vertical acceleration at the cabin CG and at the seat point at
//! the full integration rate (for the ISO 2631-1 filters).

use super::{Observer, StepView};
use crate::model::{DOF_NAMES, N_DOF, STRUT_NAMES, TYRE_NAMES};
use serde::Serialize;

/// Recorded signals, relative to the static equilibrium where docs/model.md
/// Section 1 asks for it (DOF positions), absolute for strokes, pressures
/// and forces.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct TimeSeries {
    /// Output times (s).
    pub time: Vec<f64>,
    /// DOF positions about static, `[sample][dof]` (m, rad).
    pub q: Vec<[f64; N_DOF]>,
    /// DOF velocities (m/s, rad/s).
    pub q_dot: Vec<[f64; N_DOF]>,
    /// DOF accelerations (m/s^2, rad/s^2).
    pub q_ddot: Vec<[f64; N_DOF]>,
    /// Strut strokes (m).
    pub stroke: Vec<[f64; 4]>,
    /// Gas pressures (Pa).
    pub gas_pressure: Vec<[f64; 4]>,
    /// Total strut forces (N).
    pub strut_force: Vec<[f64; 4]>,
    /// Tyre forces (N).
    pub tyre_force: Vec<[f64; 6]>,
    /// Road heights under the tyres `[FL, FR, RL, RR]` (m).
    pub road: Vec<[f64; 4]>,
    /// Speed (m/s).
    pub speed: Vec<f64>,
    /// Distance (m).
    pub distance: Vec<f64>,
    /// Lateral and longitudinal manoeuvre acceleration (m/s^2).
    pub manoeuvre: Vec<[f64; 2]>,
    /// Full-rate sampling frequency of `cabin_accel` and `seat_accel` (Hz).
    pub full_rate_hz: f64,
    /// Cabin vertical acceleration at the cabin CG, `z_ddot_c`, at every
    /// integration step (m/s^2).
    pub cabin_accel: Vec<f64>,
    /// Seat-point vertical acceleration at every integration step (m/s^2).
    pub seat_accel: Vec<f64>,
    /// Cabin roll and pitch about static and their accelerations,
    /// `[phi_c, theta_c, phi_ddot_c, theta_ddot_c]` (rad, rad/s^2), at every
    /// integration step: with `manoeuvre_full` the input of the fore-aft
    /// and lateral seat acceleration (`exposure::SeatAxes`).
    pub cabin_rotation: Vec<[f64; 4]>,
    /// Longitudinal and lateral manoeuvre acceleration `[a_x, a_y]`
    /// (m/s^2) at every integration step.
    pub manoeuvre_full: Vec<[f64; 2]>,
    /// The suspended seat's pan acceleration and compression at every
    /// integration step, when the run had a seat.
    #[serde(skip)]
    pub seat: Option<super::SeatSignals>,
    /// Integration steps per output sample: output sample `k` is step
    /// `k * decimation` of the full-rate signals.
    pub decimation: usize,
}

/// Observer that fills a [`TimeSeries`], keeping every `decimation`-th step.
pub struct Recorder {
    /// The signals recorded so far.
    pub series: TimeSeries,
    q_static: [f64; N_DOF],
    seat: (f64, f64),
    decimation: usize,
}

impl Recorder {
    /// Records every `decimation`-th step (>= 1), relative to `q_static`.
    pub fn new(q_static: [f64; N_DOF], seat: (f64, f64), dt: f64, decimation: usize) -> Recorder {
        Recorder {
            series: TimeSeries {
                full_rate_hz: 1.0 / dt,
                decimation: decimation.max(1),
                ..TimeSeries::default()
            },
            q_static,
            seat,
            decimation: decimation.max(1),
        }
    }
}

impl Observer for Recorder {
    fn observe(&mut self, s: &StepView) {
        let a = s.accel;
        self.series.cabin_accel.push(a[0]);
        self.series
            .seat_accel
            .push(a[0] + self.seat.0 * a[2] + self.seat.1 * a[1]);
        self.series.cabin_rotation.push([
            s.state[1] - self.q_static[1],
            s.state[2] - self.q_static[2],
            a[1],
            a[2],
        ]);
        self.series
            .manoeuvre_full
            .push([s.kinematics.inertial.a_x, s.kinematics.inertial.a_y]);
        if !s.index.is_multiple_of(self.decimation) {
            return;
        }
        let ts = &mut self.series;
        ts.time.push(s.time);
        let mut q = [0.0; N_DOF];
        let mut v = [0.0; N_DOF];
        for i in 0..N_DOF {
            q[i] = s.state[i] - self.q_static[i];
            v[i] = s.state[N_DOF + i];
        }
        ts.q.push(q);
        ts.q_dot.push(v);
        ts.q_ddot.push(*a);
        ts.stroke.push(s.forces.stroke);
        ts.gas_pressure.push(s.forces.gas_pressure);
        ts.strut_force.push(s.forces.strut);
        ts.tyre_force.push(s.forces.tyre);
        ts.road.push(s.road.q);
        ts.speed.push(s.kinematics.speed);
        ts.distance.push(s.kinematics.distance);
        ts.manoeuvre
            .push([s.kinematics.inertial.a_x, s.kinematics.inertial.a_y]);
    }
}

fn is_angle(i: usize) -> bool {
    matches!(i, 1 | 2 | 4 | 5 | 9)
}

impl TimeSeries {
    /// CSV with units in every header: positions about static (m, deg),
    /// velocities (m/s, deg/s), accelerations (m/s^2, deg/s^2), strokes
    /// (mm, absolute), gas pressures (kPa), forces (kN), road (m); with a
    /// suspended seat, the seat pan's absolute vertical acceleration
    /// (m/s^2) and the seat suspension's compression (mm) at the output
    /// samples.
    pub fn to_csv(&self) -> String {
        let mut h: Vec<String> = vec!["t_s".into(), "distance_m".into(), "speed_kmh".into()];
        h.push("a_x_mps2".into());
        h.push("a_y_mps2".into());
        for (i, n) in DOF_NAMES.iter().enumerate() {
            h.push(format!("{n}_{}", if is_angle(i) { "deg" } else { "m" }));
        }
        for (i, n) in DOF_NAMES.iter().enumerate() {
            h.push(format!(
                "{n}_dot_{}",
                if is_angle(i) { "degps" } else { "mps" }
            ));
        }
        for (i, n) in DOF_NAMES.iter().enumerate() {
            h.push(format!(
                "{n}_ddot_{}",
                if is_angle(i) { "degps2" } else { "mps2" }
            ));
        }
        for n in STRUT_NAMES {
            h.push(format!("stroke_{n}_mm"));
        }
        for n in STRUT_NAMES {
            h.push(format!("gas_pressure_{n}_kpa"));
        }
        for n in STRUT_NAMES {
            h.push(format!("strut_force_{n}_kn"));
        }
        for n in TYRE_NAMES {
            h.push(format!("tyre_force_{n}_kn"));
        }
        for n in ["FL", "FR", "RL", "RR"] {
            h.push(format!("road_{n}_m"));
        }
        let seat = self.seat.as_ref().filter(|s| !s.pan_accel.is_empty());
        if seat.is_some() {
            h.push("seat_pan_accel_mps2".into());
            h.push("seat_compression_mm".into());
        }
        let mut out = h.join(",");
        out.push('\n');
        let deg = 180.0 / std::f64::consts::PI;
        let conv = |i: usize, v: f64| if is_angle(i) { v * deg } else { v };
        use std::fmt::Write;
        for k in 0..self.time.len() {
            let mut row: Vec<String> = vec![
                format!("{:.4}", self.time[k]),
                format!("{:.4}", self.distance[k]),
                format!("{:.4}", self.speed[k] * 3.6),
                format!("{:.6}", self.manoeuvre[k][0]),
                format!("{:.6}", self.manoeuvre[k][1]),
            ];
            for i in 0..N_DOF {
                row.push(format!("{:.6e}", conv(i, self.q[k][i])));
            }
            for i in 0..N_DOF {
                row.push(format!("{:.6e}", conv(i, self.q_dot[k][i])));
            }
            for i in 0..N_DOF {
                row.push(format!("{:.6e}", conv(i, self.q_ddot[k][i])));
            }
            row.extend(self.stroke[k].iter().map(|v| format!("{:.4}", v * 1e3)));
            row.extend(
                self.gas_pressure[k]
                    .iter()
                    .map(|v| format!("{:.3}", v / 1e3)),
            );
            row.extend(
                self.strut_force[k]
                    .iter()
                    .map(|v| format!("{:.4}", v / 1e3)),
            );
            row.extend(self.tyre_force[k].iter().map(|v| format!("{:.4}", v / 1e3)));
            row.extend(self.road[k].iter().map(|v| format!("{:.6e}", v)));
            if let Some(s) = seat {
                let i = k * self.decimation.max(1);
                row.push(format!("{:.6e}", s.pan_accel[i]));
                row.push(format!("{:.4}", s.compression[i] * 1e3));
            }
            let _ = writeln!(out, "{}", row.join(","));
        }
        out
    }
}
