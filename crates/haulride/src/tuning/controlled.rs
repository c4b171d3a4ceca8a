//! The tuning problem with controlled struts (docs/control.md Section 7):
//! the eight strut values and the controller's parameters
//! ([`ControlKind::variables`]) tuned together, every design through every
//! training scenario of the passive problem's [`Evaluator`] (the same
//! aggregation, stroke margin and racing), with two constraints beside the
//! stroke band: no more tyre lift-off on a training scenario than a
//! reference passive design has there, and, for the active strut, a limit
//! on the mean pump power (or the power as a fourth objective).
//!
//! # The violation
//!
//! The optimiser ranks one aggregated violation. On each scenario it is the
//! stroke violation with the margin (m, [`super::spec`]) plus the lift-off
//! time beyond the reference's, weighted by [`LIFTOFF_VIOLATION_M_PER_S`];
//! the design's violation is the largest over the scenarios plus the mean
//! pump power beyond the limit, weighted by [`POWER_VIOLATION_M_PER_KW`].
//! It is zero exactly when every constraint holds.

use super::evaluator::Evaluator;
use super::one_road::RoadScenario;
use super::outcome::{ControlValue, DesignOutcome, ScenarioValue, FAILED_RUN_PENALTY};
use super::problem::{finite_evaluation, FAILED_OBJECTIVE, OBJECTIVE_NAMES, STROKE_NAMES};
use crate::control::design::{ActiveParams, ControlDesign, LawParams, SemiActiveParams};
use crate::control::evaluate::{evaluate_controlled_on, ControlledOutcome};
use crate::control::hardware::ControlHardware;
use crate::error::{Error, Result};
use crate::input::design::{Design, DESIGN_KEYS, N_STRUT_VARIABLES};
use haulride_optim::runner::Columns;
use haulride_optim::{Evaluation, Problem};
use serde::{Deserialize, Serialize};

/// Violation (m) per second of tyre lift-off beyond the reference's on a
/// scenario: a second weighs as 10 mm outside the stroke band.
pub const LIFTOFF_VIOLATION_M_PER_S: f64 = 0.01;
/// Violation (m) per kW of mean pump power beyond the limit: a kW weighs
/// as 1 mm outside the stroke band.
pub const POWER_VIOLATION_M_PER_KW: f64 = 0.001;
/// Default limit of the active truck's mean pump power (kW).
pub const DEFAULT_MAX_POWER_KW: f64 = 30.0;
/// Largest power limit accepted (kW): the four pumps at the hardware's
/// largest power limit.
pub const MAX_POWER_LIMIT_KW: f64 = 40_000.0;

/// Names of the extras of a controlled design (after [`STROKE_NAMES`]),
/// with units: the tyre lift-off time per training scenario (the mean over
/// them) and the truck's mean pump power.
pub const CONTROL_EXTRA_NAMES: [&str; 2] = ["tyre_liftoff_s_per_road", "mean_power_kw"];

/// Name of the fourth objective of `--power-objective`.
pub const POWER_OBJECTIVE_NAME: &str = "mean_power_kw";

/// Which controlled strut a study tunes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControlKind {
    /// Semi-active struts (docs/control.md Section 3).
    SemiActive,
    /// Active struts (docs/control.md Section 4).
    Active,
}

/// One decision variable of a controller: its key (CSV columns), unit,
/// meaning and bounds.
#[derive(Clone, Copy, Debug)]
pub struct ControlVariable {
    /// The key in CSV columns and `keypoints.json` (`beta_sky_f_per_s`).
    pub key: &'static str,
    /// Unit (ASCII).
    pub unit: &'static str,
    /// What it is, in words.
    pub label: &'static str,
    /// `[lower, upper]`.
    pub bounds: [f64; 2],
}

pub(super) const fn var(
    key: &'static str,
    unit: &'static str,
    label: &'static str,
    lo: f64,
    hi: f64,
) -> ControlVariable {
    ControlVariable {
        key,
        unit,
        label,
        bounds: [lo, hi],
    }
}

/// The law's variables (C.7), shared by both struts, in optimiser order.
const LAW_VARIABLES: [ControlVariable; 5] = [
    var(
        "beta_sky_f_per_s",
        "1/s",
        "Skyhook gain (front)",
        0.0,
        100.0,
    ),
    var("beta_sky_r_per_s", "1/s", "Skyhook gain (rear)", 0.0, 100.0),
    var(
        "c_gnd_kns_per_m",
        "kN s/m",
        "Groundhook damping (both axles)",
        0.0,
        150.0,
    ),
    var("beta_edge_per_s", "1/s", "Stroke-edge gain", 0.0, 400.0),
    var("edge_mm", "mm", "Stroke-edge zone width", 5.0, 60.0),
];

/// The semi-active controller's variables, after the eight strut values:
/// the law (C.7), the rest weight of (C.8) and the valve range.
pub const SEMI_ACTIVE_VARIABLES: [ControlVariable; 9] = [
    LAW_VARIABLES[0],
    LAW_VARIABLES[1],
    LAW_VARIABLES[2],
    LAW_VARIABLES[3],
    LAW_VARIABLES[4],
    var(
        "rest_weight",
        "-",
        "Weight of the rest area's force (C.8)",
        0.0,
        1.0,
    ),
    var(
        "valve_min_mm",
        "mm",
        "Smallest valve opening (both axles)",
        0.5,
        3.0,
    ),
    var(
        "valve_max_f_mm",
        "mm",
        "Largest valve opening (front)",
        9.0,
        20.0,
    ),
    var(
        "valve_max_r_mm",
        "mm",
        "Largest valve opening (rear)",
        9.0,
        20.0,
    ),
];

/// The active controller's variables, after the eight strut values (whose
/// damping orifices are the orifices the pump runs with): the law (C.7).
pub const ACTIVE_VARIABLES: [ControlVariable; 5] = LAW_VARIABLES;

impl ControlKind {
    /// The kind named `word` (`semi-active`, `active`); `None` for
    /// `passive`; an error naming `source`, `key` and the allowed words
    /// otherwise.
    pub fn parse(word: &str, source: &str, key: &str) -> Result<Option<ControlKind>> {
        match word {
            "passive" => Ok(None),
            "semi-active" => Ok(Some(ControlKind::SemiActive)),
            "active" => Ok(Some(ControlKind::Active)),
            _ => Err(Error::invalid(
                source,
                key,
                word,
                "must be passive, semi-active or active",
            )),
        }
    }

    /// `semi-active` or `active`.
    pub fn name(&self) -> &'static str {
        match self {
            ControlKind::SemiActive => "semi-active",
            ControlKind::Active => "active",
        }
    }

    /// The controller's decision variables, after the eight strut values.
    pub fn variables(&self) -> &'static [ControlVariable] {
        match self {
            ControlKind::SemiActive => &SEMI_ACTIVE_VARIABLES,
            ControlKind::Active => &ACTIVE_VARIABLES,
        }
    }

    /// The controller of the values `p` (one per [`ControlKind::variables`])
    /// for the struts `x`, keeping the stroke band `band_mm` (with its
    /// margin). The semi-active valve's range holds the strut's own
    /// damping orifice, its rest area: the smallest opening is at most and
    /// the largest at least the design's `D_dv`.
    pub fn controller(&self, x: &Design, p: &[f64], band_mm: [f64; 2]) -> ControlDesign {
        let law = LawParams {
            beta_sky: [p[0], p[1]],
            c_gnd_kns_per_m: [p[2], p[2]],
            beta_edge: p[3],
            edge_mm: p[4],
            band_mm,
        };
        match self {
            ControlKind::Active => ControlDesign::Active(ActiveParams { law }),
            ControlKind::SemiActive => {
                let d_dv = [x[6], x[7]];
                ControlDesign::SemiActive(SemiActiveParams {
                    law,
                    rest_weight: p[5],
                    valve_min_mm: [p[6].min(d_dv[0]), p[6].min(d_dv[1])],
                    valve_max_mm: [p[7].max(d_dv[0]), p[8].max(d_dv[1])],
                })
            }
        }
    }
}

/// Point O's eight strut values from a passive run's `keypoints.json` at
/// `path` (the lift-off reference of a controlled study); an error naming
/// the file when it cannot be read or holds no point O.
pub fn passive_point_o(path: &std::path::Path) -> Result<Design> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let json: serde_json::Value = serde_json::from_str(&text).map_err(|e| Error::Parse {
        file: file.clone(),
        message: format!("{e} (a keypoints.json of haulride optimize)"),
    })?;
    let values: Option<Vec<f64>> = DESIGN_KEYS
        .iter()
        .map(|k| json.get("O")?.get(*k)?.as_f64())
        .collect();
    values
        .and_then(|v| Design::from_slice(&v))
        .ok_or_else(|| Error::Parse {
            file,
            message: format!(
                "point O with its eight strut values ({}) is missing: not a keypoints.json of haulride optimize",
                DESIGN_KEYS.join(", ")
            ),
        })
}

/// How a controlled study constrains its designs: what a checkpoint stores
/// of it beside the passive study's context.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControlTuning {
    /// The controlled strut.
    pub kind: ControlKind,
    /// Limit of the truck's mean pump power (kW; active only); `None`: no
    /// limit.
    pub max_power_kw: Option<f64>,
    /// The mean pump power is a fourth objective (active only).
    pub power_objective: bool,
    /// The passive design whose tyre lift-off on each training scenario a
    /// controlled design may not exceed.
    pub liftoff_reference: Design,
    /// Where the reference comes from, in words (the truck's own struts,
    /// or point O of a passive run's `keypoints.json`).
    pub liftoff_reference_source: String,
}

impl ControlTuning {
    /// Checks the limit and that the power options go with the active
    /// strut; `source` names the options in errors.
    pub fn validate(&self, source: &str) -> Result<()> {
        if self.kind != ControlKind::Active {
            if let Some(p) = self.max_power_kw {
                return Err(Error::invalid(
                    source,
                    "--max-power-kw",
                    p,
                    "applies to --control active only (semi-active struts have no pump)",
                ));
            }
            if self.power_objective {
                return Err(Error::invalid(
                    source,
                    "--power-objective",
                    "on",
                    "applies to --control active only (semi-active struts have no pump)",
                ));
            }
        }
        if let Some(p) = self.max_power_kw {
            if !(p.is_finite() && p > 0.0 && p <= MAX_POWER_LIMIT_KW) {
                return Err(Error::invalid(
                    source,
                    "--max-power-kw",
                    p,
                    format!("must be above 0 and at most {MAX_POWER_LIMIT_KW} kW"),
                ));
            }
        }
        Ok(())
    }

    /// Number of objectives: three, four with the power objective.
    pub fn n_obj(&self) -> usize {
        if self.power_objective {
            4
        } else {
            3
        }
    }

    /// Columns of the CSV files: the eight strut values and the
    /// controller's, the objectives, the strokes, lift-off and power.
    pub fn columns(&self) -> Columns {
        let mut f: Vec<String> = OBJECTIVE_NAMES.iter().map(|s| s.to_string()).collect();
        if self.power_objective {
            f.push(POWER_OBJECTIVE_NAME.into());
        }
        Columns {
            x: DESIGN_KEYS
                .iter()
                .copied()
                .chain(self.kind.variables().iter().map(|v| v.key))
                .map(String::from)
                .collect(),
            f,
            extras: STROKE_NAMES
                .iter()
                .chain(&CONTROL_EXTRA_NAMES)
                .map(|s| s.to_string())
                .collect(),
        }
    }
}

/// A controlled design over a scenario set: the passive outcome's fields
/// (objectives aggregated, violation with the margin and the lift-off
/// constraint, strokes, per-scenario values with their
/// [`ControlValue`]s) and what the controller adds.
#[derive(Clone, Debug, PartialEq)]
pub struct ControlledDesignOutcome {
    /// The eight strut values' outcome.
    pub outcome: DesignOutcome,
    /// The controller.
    pub control: ControlDesign,
    /// Mean tyre lift-off time per scenario that ran (s).
    pub liftoff_s_per_road: f64,
    /// Mean over the scenarios that ran of the truck's mean pump power (kW).
    pub mean_power_kw: f64,
}

/// Runs controlled designs (all of one kind) through every scenario of
/// `ev` by [`Evaluator`]'s one evaluation (its margin and aggregation;
/// racing if `racing`, a stop between scenarios ending the stage if
/// `stoppable`), with the hardware `hw`. With `liftoff_reference` (one
/// value per scenario, s), the lift-off beyond it adds to each scenario's
/// violation ([`LIFTOFF_VIOLATION_M_PER_S`]).
pub fn evaluate_controlled_set(
    ev: &Evaluator,
    designs: &[(Design, ControlDesign)],
    hw: &ControlHardware,
    liftoff_reference: Option<&[f64]>,
    racing: bool,
    stoppable: bool,
) -> Vec<ControlledDesignOutcome> {
    let run = |j: usize, road: &RoadScenario, xs: &[(Design, ControlDesign)]| {
        let ds: Vec<([f64; 8], ControlDesign)> =
            xs.iter().map(|(x, c)| (*x.values(), c.clone())).collect();
        evaluate_controlled_on(road, &ds, hw)
            .into_iter()
            .map(|o| scenario_value(o, liftoff_reference.map(|r| r[j])))
            .collect()
    };
    let outcomes = ev.evaluate_by(designs, racing, stoppable, |d| d.0, run);
    outcomes
        .into_iter()
        .zip(designs)
        .map(|(outcome, (_, c))| {
            let values: Vec<ControlValue> = outcome
                .scenarios
                .iter()
                .flatten()
                .map(|s| {
                    s.control.unwrap_or(ControlValue {
                        liftoff_s: f64::INFINITY,
                        mean_power_kw: f64::INFINITY,
                    })
                })
                .collect();
            let n = values.len().max(1) as f64;
            ControlledDesignOutcome {
                liftoff_s_per_road: values.iter().map(|v| v.liftoff_s).sum::<f64>() / n,
                mean_power_kw: values.iter().map(|v| v.mean_power_kw).sum::<f64>() / n,
                outcome,
                control: c.clone(),
            }
        })
        .collect()
}

/// One controlled run's values on a scenario (no margin yet).
fn scenario_value(o: ControlledOutcome, liftoff_reference: Option<f64>) -> ScenarioValue {
    if let Some(f) = o.failed {
        // The passive evaluation's penalties: a design without static
        // equilibrium graded by how far its static strokes miss the band.
        let penalty = if o.violation.is_finite() {
            o.violation
        } else {
            FAILED_RUN_PENALTY
        };
        return ScenarioValue {
            objectives: [f64::INFINITY; 3],
            band_violation_m: penalty,
            violation_m: penalty,
            strokes_mm: [f64::NAN; 4],
            failure: Some(f),
            control: None,
            seat: None,
        };
    }
    let excess = liftoff_reference.map_or(0.0, |r| (o.liftoff_s - r).max(0.0));
    let band = if o.violation.is_finite() {
        o.violation
    } else {
        FAILED_RUN_PENALTY
    };
    ScenarioValue {
        objectives: o.objectives,
        band_violation_m: band,
        violation_m: band + excess * LIFTOFF_VIOLATION_M_PER_S,
        strokes_mm: o.strokes_mm,
        failure: None,
        control: Some(ControlValue {
            liftoff_s: o.liftoff_s,
            mean_power_kw: o.mean_power_kw,
        }),
        seat: None,
    }
}

/// The controlled tuning problem as an [`haulride_optim::Problem`]: the
/// eight strut values and the controller's in, three objectives (four with
/// the power objective) and one violation out; the strokes, the lift-off
/// per scenario and the power travel as extras.
pub struct ControlledProblem {
    /// The training scenarios (the passive problem's).
    pub evaluator: Evaluator,
    /// The constraints and the kind.
    pub tuning: ControlTuning,
    /// Sensors, valves and pumps (the truck's `[control]` section).
    pub hardware: ControlHardware,
    /// The reference design's tyre lift-off on each training scenario (s).
    pub reference_liftoff_s: Vec<f64>,
    bounds: Vec<(f64, f64)>,
}

impl ControlledProblem {
    /// The problem over `evaluator`'s training scenarios: the reference's
    /// lift-off is measured on each (passive struts, the controlled path),
    /// and an error names the reference when it cannot be run.
    pub fn new(
        evaluator: Evaluator,
        tuning: ControlTuning,
        hardware: ControlHardware,
    ) -> Result<ControlledProblem> {
        tuning.validate("command line")?;
        let reference = evaluate_controlled_set(
            &evaluator,
            &[(tuning.liftoff_reference, ControlDesign::Passive)],
            &hardware,
            None,
            false,
            false,
        )
        .remove(0);
        let reference_liftoff_s: Vec<f64> = reference
            .outcome
            .scenarios
            .iter()
            .map(|s| s.as_ref().and_then(|s| s.control).map(|c| c.liftoff_s))
            .collect::<Option<Vec<f64>>>()
            .ok_or_else(|| {
                Error::Scenario(format!(
                    "the lift-off reference ({}) cannot be run on every training scenario: {}",
                    tuning.liftoff_reference_source,
                    reference.outcome.failure.clone().unwrap_or_default()
                ))
            })?;
        let space = evaluator.space().bounds().to_vec();
        let bounds = space
            .into_iter()
            .chain(
                tuning
                    .kind
                    .variables()
                    .iter()
                    .map(|v| (v.bounds[0], v.bounds[1])),
            )
            .collect();
        Ok(ControlledProblem {
            evaluator,
            tuning,
            hardware,
            reference_liftoff_s,
            bounds,
        })
    }

    /// The stroke band the controller keeps (mm): the band with the
    /// training set's margin, as (C.7) wants it.
    pub fn law_band_mm(&self) -> [f64; 2] {
        let [lo, hi] = self.evaluator.stroke_band_mm();
        let m = self.evaluator.spec().stroke_margin_mm;
        [lo + m, hi - m]
    }

    /// The design of an optimiser's vector: the eight strut values and the
    /// controller.
    pub fn design(&self, x: &[f64]) -> (Design, ControlDesign) {
        let d = Design::from_slice(x).expect("one value per variable");
        let c = self
            .tuning
            .kind
            .controller(&d, &x[N_STRUT_VARIABLES..], self.law_band_mm());
        (d, c)
    }

    /// Evaluates optimiser vectors on the training scenarios, with the
    /// lift-off constraint and the spec's racing.
    pub fn evaluate_vectors(&self, xs: &[Vec<f64>]) -> Vec<ControlledDesignOutcome> {
        let designs: Vec<(Design, ControlDesign)> = xs.iter().map(|x| self.design(x)).collect();
        evaluate_controlled_set(
            &self.evaluator,
            &designs,
            &self.hardware,
            Some(&self.reference_liftoff_s),
            self.evaluator.spec().racing,
            false,
        )
    }

    /// The optimiser's evaluation of an outcome: the passive problem's
    /// ([`finite_evaluation`]) with the power limit's excess added to the
    /// violation, the power objective if asked for, and the lift-off and
    /// power extras.
    pub fn to_evaluation(&self, o: &ControlledDesignOutcome) -> Evaluation {
        let d = &o.outcome;
        let mut e = finite_evaluation(&d.objectives, d.violation, &d.strokes_mm);
        let power = if o.mean_power_kw.is_finite() {
            o.mean_power_kw
        } else {
            FAILED_OBJECTIVE
        };
        if let Some(limit) = self.tuning.max_power_kw {
            e.violation += (power - limit).max(0.0) * POWER_VIOLATION_M_PER_KW;
        }
        if self.tuning.power_objective {
            e.objectives.push(power);
        }
        let fin = |v: f64| if v.is_finite() { v } else { 0.0 };
        e.extras.push(fin(o.liftoff_s_per_road));
        e.extras.push(fin(o.mean_power_kw));
        e
    }
}

impl Problem for ControlledProblem {
    fn n_var(&self) -> usize {
        self.bounds.len()
    }
    fn n_obj(&self) -> usize {
        self.tuning.n_obj()
    }
    fn n_constr(&self) -> usize {
        1
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        self.bounds.clone()
    }
    fn evaluate_batch(&self, xs: &[Vec<f64>]) -> Vec<Evaluation> {
        self.evaluate_vectors(xs)
            .iter()
            .map(|o| self.to_evaluation(o))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_valve_range_holds_the_rest_area_and_kinds_parse() {
        let x = Design::new([2000.0, 1500.0, 6.0, 6.0, 18.0, 18.0, 3.5, 8.5]);
        let p = [10.0, 12.0, 5.0, 50.0, 30.0, 0.5, 3.0, 9.0, 12.0];
        let ControlDesign::SemiActive(s) = ControlKind::SemiActive.controller(&x, &p, [3.0, 247.0])
        else {
            panic!("semi-active")
        };
        assert_eq!(s.valve_min_mm, [3.0, 3.0]);
        assert_eq!(s.valve_max_mm, [9.0, 12.0]);
        assert_eq!(s.law.beta_sky, [10.0, 12.0]);
        assert!(ControlDesign::SemiActive(s)
            .validate("t", "control", [3.5, 8.5])
            .is_ok());
        let y = Design::new([2000.0, 1500.0, 6.0, 6.0, 18.0, 18.0, 2.0, 9.5]);
        let ControlDesign::SemiActive(s) = ControlKind::SemiActive.controller(&y, &p, [3.0, 247.0])
        else {
            panic!("semi-active")
        };
        assert_eq!(s.valve_min_mm, [2.0, 3.0]);
        assert_eq!(s.valve_max_mm, [9.0, 12.0]);
        assert_eq!(ControlKind::parse("passive", "t", "k").unwrap(), None);
        assert_eq!(
            ControlKind::parse("active", "t", "k").unwrap(),
            Some(ControlKind::Active)
        );
        let e = ControlKind::parse("full", "command line", "--control").unwrap_err();
        assert!(
            e.to_string().contains("passive, semi-active or active"),
            "{e}"
        );
    }

    #[test]
    fn power_options_belong_to_the_active_strut() {
        let t = |kind, max_power_kw, power_objective| ControlTuning {
            kind,
            max_power_kw,
            power_objective,
            liftoff_reference: Design::new([0.0; 8]),
            liftoff_reference_source: "R".into(),
        };
        assert!(t(ControlKind::Active, Some(30.0), false)
            .validate("c")
            .is_ok());
        assert!(t(ControlKind::Active, None, true).validate("c").is_ok());
        for bad in [0.0, -1.0, f64::NAN, 1e9] {
            let e = t(ControlKind::Active, Some(bad), false)
                .validate("command line")
                .unwrap_err();
            assert!(e.to_string().contains("--max-power-kw"), "{e}");
        }
        assert!(t(ControlKind::SemiActive, Some(30.0), false)
            .validate("c")
            .is_err());
        assert!(t(ControlKind::SemiActive, None, true)
            .validate("c")
            .is_err());
        let cols = t(ControlKind::Active, None, true).columns();
        assert_eq!(cols.x.len(), 8 + ACTIVE_VARIABLES.len());
        assert_eq!(cols.f.len(), 4);
        assert_eq!(cols.extras.len(), 6);
        assert_eq!(
            t(ControlKind::SemiActive, None, false).columns().x.len(),
            17
        );
    }
}
