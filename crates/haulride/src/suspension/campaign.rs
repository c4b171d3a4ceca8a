//! The suspension optimisation as a campaign: building the problem, the
//! checkpoint context it is rebuilt from, the fixed hypervolume frame and
//! the final key points.

use super::evaluate::{CabinObjective, DesignOutcome, Evaluator, TuningScenario};
use super::keypoints::{key_points, FrontMember, KeyPoints};
use super::outputs::{keypoints_json, keypoints_markdown, suspension_columns};
use super::problem::SuspensionProblem;
use super::problem::FAILED_OBJECTIVE;
use crate::error::{Error, Result};
use crate::input::design::Design;
use crate::input::truck::TruckSpec;
use haulride_optim::runner::{CampaignFiles, HypervolumeFn};
use haulride_optim::{hypervolume, ParetoFront};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Name of the suspension problem in checkpoints and on the command line.
pub const SUSPENSION_PROBLEM: &str = "suspension";

/// What a checkpoint stores to rebuild the problem exactly.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct StudyContext {
    /// The truck file's text (TOML) as used.
    pub truck_toml: String,
    /// The scenario.
    pub scenario: TuningScenario,
}

/// The key points of a final front and their two files.
#[derive(Clone, Debug)]
pub struct KeyPointOutputs {
    /// R, E, O, A, B, C.
    pub points: KeyPoints,
    /// The content of `keypoints.json`.
    pub json: serde_json::Value,
    /// The content of `keypoints.md`.
    pub markdown: String,
}

/// The paper's optimisation for one truck.
pub struct SuspensionStudy {
    /// The problem handed to NSGA-II.
    pub problem: SuspensionProblem,
    /// The reference design R evaluated by the scalar reference path.
    pub reference: DesignOutcome,
}

impl SuspensionStudy {
    /// Prepares the study (road generated once, R evaluated).
    pub fn new(truck: &TruckSpec, scenario: &TuningScenario) -> Result<SuspensionStudy> {
        let evaluator = Evaluator::new(truck, scenario)?;
        let reference = evaluator.evaluate(&Design::of_truck(truck));
        if !reference.objectives.iter().all(|v| v.is_finite()) {
            return Err(Error::Scenario(format!(
                "the truck's own struts (design R) cannot be simulated in the optimisation scenario: {}",
                reference.failure.clone().unwrap_or_default()
            )));
        }
        Ok(SuspensionStudy {
            problem: SuspensionProblem { evaluator },
            reference,
        })
    }

    /// Rebuilds the study from a checkpoint's context.
    pub fn from_context(value: &serde_json::Value) -> Result<SuspensionStudy> {
        let ctx: StudyContext =
            serde_json::from_value(value.clone()).map_err(|e| Error::Parse {
                file: "checkpoint".into(),
                message: format!("the suspension context is unreadable: {e}"),
            })?;
        let truck = TruckSpec::from_toml_str(&ctx.truck_toml, "checkpoint truck")?;
        SuspensionStudy::new(&truck, &ctx.scenario)
    }

    /// The context to store in checkpoints.
    pub fn context(&self) -> serde_json::Value {
        let ctx = StudyContext {
            truck_toml: self.problem.evaluator.truck.to_toml_string(),
            scenario: self.problem.evaluator.scenario.clone(),
        };
        serde_json::to_value(ctx).unwrap_or(serde_json::Value::Null)
    }

    /// Hypervolume in the fixed frame `[0, 2 f(R)]` per objective, i.e. of
    /// the objectives divided by twice R's, against the reference point
    /// `(1, 1, 1)`; 1 would be the whole box.
    pub fn hypervolume_fn(&self) -> HypervolumeFn {
        let scale = self.reference.objectives.map(|v| 2.0 * v);
        Box::new(move |points: &[Vec<f64>]| {
            let scaled: Vec<Vec<f64>> = points
                .iter()
                .map(|p| p.iter().zip(scale).map(|(v, s)| v / s).collect())
                .collect();
            hypervolume(&scaled, &[1.0, 1.0, 1.0]).unwrap_or(0.0)
        })
    }

    /// The reference design as a front member.
    pub fn reference_member(&self) -> FrontMember {
        FrontMember {
            x: self.reference.x,
            objectives: self.reference.objectives,
            strokes_mm: self.reference.strokes_mm,
        }
    }

    /// Key points R, E, O, A, B, C of a final front.
    pub fn key_points(&self, front: &ParetoFront) -> Option<KeyPoints> {
        let members: Vec<FrontMember> = front
            .members
            .iter()
            .map(|m| FrontMember {
                x: std::array::from_fn(|i| m.x[i]),
                objectives: std::array::from_fn(|i| m.evaluation.objectives[i]),
                strokes_mm: std::array::from_fn(|i| m.evaluation.extras[i]),
            })
            .collect();
        key_points(&members, &self.reference_member())
    }

    /// Where and how a campaign over this study writes its files.
    pub fn campaign_files(&self, dir: &Path) -> CampaignFiles {
        CampaignFiles {
            dir: dir.to_path_buf(),
            problem: SUSPENSION_PROBLEM.into(),
            context: self.context(),
            columns: suspension_columns(),
            failed_objective: FAILED_OBJECTIVE,
        }
    }

    /// Picks the key points of a final front and writes `keypoints.json`
    /// and `keypoints.md` to `dir`; `None` (and no files) when the front
    /// is empty.
    pub fn write_key_points(
        &self,
        dir: &Path,
        front: &ParetoFront,
    ) -> Result<Option<KeyPointOutputs>> {
        let Some(points) = self.key_points(front) else {
            return Ok(None);
        };
        let json = keypoints_json(&points);
        haulride_io::write_json(dir.join("keypoints.json"), &json)?;
        let mut markdown = keypoints_markdown(&points, self.reference.violation, front.len());
        if self.problem.evaluator.scenario.cabin_objective == CabinObjective::Weighted {
            markdown = markdown.replacen(
                "\n\n",
                "\n\nObjective 1 (`cabin_accel_rms_mps2`) is here the ISO 2631-1 Wk-weighted \
                 RMS a_w at the driver seat (`--cabin-objective weighted`), not the paper's \
                 unweighted RMS at the cabin CG: that row of the paper's table is not directly \
                 comparable.\n\n",
                1,
            );
        }
        haulride_io::write_atomic(dir.join("keypoints.md"), markdown.as_bytes())?;
        Ok(Some(KeyPointOutputs {
            points,
            json,
            markdown,
        }))
    }
}
