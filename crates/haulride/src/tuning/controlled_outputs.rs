//! The key points of a controlled study ([`super::controlled`]): O, A, B,
//! C with their controllers, on the training scenarios and the held-out
//! roads by the controlled path (R, the truck's own passive struts, by the
//! passive one), the `control` blocks of `keypoints.json`, the design files
//! `O.json`, `A.json`, `B.json`, `C.json` that `evaluate --design` and
//! `simulate --design` take, and the controller's section of
//! `keypoints.md`.

use super::campaign::{holdout_row, row_of, spread_rows, TuningStudy};
use super::controlled::{evaluate_controlled_set, ControlledProblem, CONTROL_EXTRA_NAMES};
use super::evaluator::Evaluator;
use super::holdout::{road_summaries, PointRoads, RoadSummary};
use super::keypoints::KeyPoints;
use super::spec::ScenarioSpec;
use crate::control::design::ControlDesign;
use crate::error::{Error, Result};
use crate::input::design::Design;
use crate::input::design_file::DesignFile;
use haulride_optim::ParetoFront;
use serde_json::{json, Map, Value};
use std::fmt::Write;
use std::path::Path;

/// One controlled key point.
#[derive(Clone, Debug)]
pub struct ControlledPoint {
    /// `O`, `A`, `B` or `C`.
    pub name: &'static str,
    /// The optimiser's vector (the eight strut values, then the
    /// controller's).
    pub x: Vec<f64>,
    /// The eight strut values.
    pub design: Design,
    /// The controller.
    pub control: ControlDesign,
    /// The front row's extras: strokes, lift-off per scenario, power.
    pub extras: Vec<f64>,
}

/// The controlled key points with their roads.
#[derive(Clone, Debug)]
pub struct ControlledKeyPoints {
    /// O, A, B, C.
    pub points: Vec<ControlledPoint>,
    /// R, O, A, B, C on the training scenarios and the held-out roads.
    pub roads: Vec<PointRoads>,
    variables: Vec<&'static str>,
}

/// Controlled designs over `spec`'s scenarios (no racing, margin 0), each
/// summarised; a stop request ends the stage.
fn controlled_summaries(
    c: &ControlledProblem,
    spec: &ScenarioSpec,
    designs: &[(Design, ControlDesign)],
) -> Result<Vec<RoadSummary>> {
    let ev = Evaluator::new(c.evaluator.truck(), spec)?;
    let outcomes = evaluate_controlled_set(&ev, designs, &c.hardware, None, false, true);
    if crate::stop::requested() {
        return Err(Error::Interrupted("the held-out validation".into()));
    }
    Ok(outcomes
        .iter()
        .map(|o| RoadSummary::of(&ev, &o.outcome))
        .collect())
}

impl ControlledKeyPoints {
    /// The controlled key points of `points` (picked on `front`) with R,
    /// O, A, B, C on the training scenarios and the held-out roads.
    pub fn of(
        study: &TuningStudy,
        c: &ControlledProblem,
        points: &KeyPoints,
        front: &ParetoFront,
    ) -> Result<ControlledKeyPoints> {
        let named = [
            ("O", &points.o),
            ("A", &points.a),
            ("B", &points.b),
            ("C", &points.c),
        ];
        let mut out = vec![];
        for (name, m) in named {
            let row = row_of(front, m).ok_or_else(|| {
                Error::Scenario(format!("key point {name} is not a member of the front"))
            })?;
            let (design, control) = c.design(&row.x);
            out.push(ControlledPoint {
                name,
                x: row.x.clone(),
                design,
                control,
                extras: row.evaluation.extras.clone(),
            });
        }
        let spec = study.training_spec();
        let truck = c.evaluator.truck();
        let training = spec.holdout(spec.set.seeds.clone());
        let holdout = spec.holdout(study.holdout_seeds.clone());
        let r_train = road_summaries(truck, &training, &[points.r.x])?.remove(0);
        let r_held = road_summaries(truck, &holdout, &[points.r.x])?.remove(0);
        let designs: Vec<(Design, ControlDesign)> =
            out.iter().map(|p| (p.design, p.control.clone())).collect();
        let train = controlled_summaries(c, &training, &designs)?;
        let held = controlled_summaries(c, &holdout, &designs)?;
        let mut roads = vec![PointRoads {
            point: "R".into(),
            training: r_train,
            holdout: r_held,
        }];
        for (p, (t, h)) in out.iter().zip(train.into_iter().zip(held)) {
            roads.push(PointRoads {
                point: p.name.into(),
                training: t,
                holdout: h,
            });
        }
        Ok(ControlledKeyPoints {
            points: out,
            roads,
            variables: c.tuning.kind.variables().iter().map(|v| v.key).collect(),
        })
    }

    /// The controller's values of a point by key, its `control` block and
    /// its lift-off and power.
    fn point_json(&self, p: &ControlledPoint, o: &mut Map<String, Value>) {
        for (k, v) in self.variables.iter().zip(&p.x[8..]) {
            o.insert(k.to_string(), json!(v));
        }
        for (k, v) in CONTROL_EXTRA_NAMES.iter().zip(&p.extras[4..]) {
            o.insert(k.to_string(), json!(v));
        }
        o.insert(
            "control".into(),
            serde_json::to_value(&p.control).unwrap_or_default(),
        );
    }

    /// Adds each point's controller to its object of `keypoints.json`.
    pub fn attach(&self, json: &mut Value) {
        for p in &self.points {
            if let Some(o) = json.get_mut(p.name).and_then(|v| v.as_object_mut()) {
                self.point_json(p, o);
            }
        }
    }

    /// The `front_holdout` rows: `n` front designs spread along the cabin
    /// objective, each with its eight values, its controller and its
    /// held-out summary.
    pub fn front_holdout(
        &self,
        study: &TuningStudy,
        c: &ControlledProblem,
        front: &ParetoFront,
        n: usize,
    ) -> Result<Vec<Value>> {
        let rows = spread_rows(front, n);
        if rows.is_empty() {
            return Ok(vec![]);
        }
        let designs: Vec<(Design, ControlDesign)> = rows.iter().map(|r| c.design(&r.x)).collect();
        let spec = study.training_spec().holdout(study.holdout_seeds.clone());
        let held = controlled_summaries(c, &spec, &designs)?;
        Ok(designs
            .iter()
            .zip(held)
            .map(|((x, control), h)| holdout_row(design_file(x, control), &h))
            .collect())
    }

    /// Writes `O.json`, `A.json`, `B.json` and `C.json` to `dir`: the eight
    /// strut values and the `control` block, a design file.
    pub fn write_design_files(&self, dir: &Path) -> Result<()> {
        for p in &self.points {
            DesignFile::of(&p.design, Some(p.control.clone()), None)
                .write(&dir.join(format!("{}.json", p.name)))?;
        }
        Ok(())
    }

    /// The controller's section of `keypoints.md`.
    pub fn markdown(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "\n## Controllers of the key points\n");
        let _ = writeln!(
            s,
            "Design files with the controller: O.json, A.json, B.json, C.json \
             (`haulride evaluate --design O.json`).\n"
        );
        let _ = write!(s, "| Parameter |");
        for p in &self.points {
            let _ = write!(s, " Point {} |", p.name);
        }
        let _ = writeln!(s);
        let _ = writeln!(s, "|---|{}", "---:|".repeat(self.points.len()));
        for (i, k) in self.variables.iter().enumerate() {
            let _ = write!(s, "| {k} |");
            for p in &self.points {
                let _ = write!(s, " {:.3} |", p.x[8 + i]);
            }
            let _ = writeln!(s);
        }
        let rows: [(&str, SummaryValue); 4] = [
            ("training tyre lift-off (s per road)", |r| {
                r.control.map(|c| c.tyre_liftoff_s.mean)
            }),
            ("training mean power (kW)", |r| {
                r.control.map(|c| c.mean_power_kw.mean)
            }),
            ("held-out tyre lift-off (s per road)", |r| {
                r.control.map(|c| c.tyre_liftoff_s.mean)
            }),
            ("held-out mean power (kW)", |r| {
                r.control.map(|c| c.mean_power_kw.mean)
            }),
        ];
        for (i, (label, f)) in rows.iter().enumerate() {
            let _ = write!(s, "| {label} |");
            for p in &self.points {
                let r = self.roads.iter().find(|r| r.point == p.name);
                let v = r.and_then(|r| f(if i < 2 { &r.training } else { &r.holdout }));
                let _ = write!(s, " {} |", v.map_or("-".to_string(), |v| format!("{v:.3}")));
            }
            let _ = writeln!(s);
        }
        s
    }
}

/// A figure read from a road summary.
type SummaryValue = fn(&RoadSummary) -> Option<f64>;

/// A design file's object: the eight strut values by key and the
/// `control` block.
fn design_file(x: &Design, control: &ControlDesign) -> Map<String, Value> {
    DesignFile::of(x, Some(control.clone()), None).to_json()
}
