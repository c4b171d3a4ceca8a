//! Running statistics of a run, accumulated step by step without storing
//! signals: the objectives of MODEL.md Section 8 and the summary's figures.

use super::{Observer, StepView};
use crate::model::N_DOF;

/// Integrals and extremes over one run (trapezoid rule in time).
#[derive(Clone, Debug, PartialEq)]
pub struct Statistics {
    /// Static positions the angles are measured from (MODEL.md Section 1).
    pub q_static: [f64; N_DOF],
    /// Seat point in the cabin frame `(x, y)` (m).
    pub seat: (f64, f64),
    /// Integrated time (s).
    pub duration: f64,
    /// Integral of `z_ddot_c^2` (m^2/s^3).
    pub int_cabin_acc2: f64,
    /// Integral of the squared vertical acceleration at the seat point.
    pub int_seat_acc2: f64,
    /// ISO 2631-1 filter applied on the fly to the seat acceleration, if any.
    pub seat_filter: Option<crate::comfort::WeightingFilter>,
    /// Integral of the squared weighted seat acceleration (with `seat_filter`).
    pub int_seat_weighted2: f64,
    /// Integral of `(q_i - q_i,static)^2` for every DOF.
    pub int_dq2: [f64; N_DOF],
    /// Integral of the squared gas pressure per strut (Pa^2 s).
    pub int_p2: [f64; 4],
    /// Smallest and largest stroke per strut (m).
    pub stroke_min: [f64; 4],
    /// Largest stroke per strut (m).
    pub stroke_max: [f64; 4],
    /// Time in the gas low-volume continuation per strut (s).
    pub bottoming: [f64; 4],
    /// Time on an end stop per strut (s).
    pub end_stop: [f64; 4],
    /// Largest total strut force (N).
    pub strut_force_peak: [f64; 4],
    /// Time with zero tyre force per tyre (s).
    pub liftoff: [f64; 6],
    /// Largest tyre force (N).
    pub tyre_peak: [f64; 6],
}

impl Statistics {
    /// Empty statistics about the static positions `q_static`.
    pub fn new(q_static: [f64; N_DOF], seat: (f64, f64)) -> Statistics {
        Statistics {
            q_static,
            seat,
            duration: 0.0,
            int_cabin_acc2: 0.0,
            int_seat_acc2: 0.0,
            seat_filter: None,
            int_seat_weighted2: 0.0,
            int_dq2: [0.0; N_DOF],
            int_p2: [0.0; 4],
            stroke_min: [f64::INFINITY; 4],
            stroke_max: [f64::NEG_INFINITY; 4],
            bottoming: [0.0; 4],
            end_stop: [0.0; 4],
            strut_force_peak: [f64::NEG_INFINITY; 4],
            liftoff: [0.0; 6],
            tyre_peak: [0.0; 6],
        }
    }

    /// Also integrates the seat acceleration weighted on the fly by
    /// `filter` (ISO 2631-1 Annex A, at the integration rate).
    pub fn with_seat_filter(mut self, filter: crate::comfort::WeightingFilter) -> Statistics {
        self.seat_filter = Some(filter);
        self
    }

    /// RMS of `z_ddot_c` (m/s^2).
    pub fn cabin_accel_rms(&self) -> f64 {
        (self.int_cabin_acc2 / self.duration).sqrt()
    }

    /// RMS of the vertical acceleration at the seat point (m/s^2).
    pub fn seat_accel_rms(&self) -> f64 {
        (self.int_seat_acc2 / self.duration).sqrt()
    }

    /// RMS of DOF `i` about its static value (m or rad).
    pub fn dof_rms(&self, i: usize) -> f64 {
        (self.int_dq2[i] / self.duration).sqrt()
    }

    /// RMS gas pressure per strut, static level included (Pa).
    pub fn gas_pressure_rms(&self) -> [f64; 4] {
        self.int_p2.map(|v| (v / self.duration).sqrt())
    }
}

impl Observer for Statistics {
    #[inline]
    fn observe(&mut self, s: &StepView) {
        let w = s.weight;
        let q = &s.state[..N_DOF];
        let a = s.accel;
        self.duration += w;
        self.int_cabin_acc2 += w * a[0] * a[0];
        let seat = a[0] + self.seat.0 * a[2] + self.seat.1 * a[1];
        self.int_seat_acc2 += w * seat * seat;
        if let Some(f) = &mut self.seat_filter {
            let aw = f.process(seat);
            self.int_seat_weighted2 += w * aw * aw;
        }
        for i in 0..N_DOF {
            let d = q[i] - self.q_static[i];
            self.int_dq2[i] += w * d * d;
        }
        let f = s.forces;
        for j in 0..4 {
            self.int_p2[j] += w * f.gas_pressure[j] * f.gas_pressure[j];
            self.stroke_min[j] = self.stroke_min[j].min(f.stroke[j]);
            self.stroke_max[j] = self.stroke_max[j].max(f.stroke[j]);
            if f.bottomed[j] {
                self.bottoming[j] += w;
            }
            if f.on_stop[j] {
                self.end_stop[j] += w;
            }
            self.strut_force_peak[j] = self.strut_force_peak[j].max(f.strut[j]);
        }
        for k in 0..6 {
            if f.tyre[k] <= 0.0 {
                self.liftoff[k] += w;
            }
            self.tyre_peak[k] = self.tyre_peak[k].max(f.tyre[k]);
        }
    }
}
