//! The suspension optimisation as a campaign: building the problem, the
//! checkpoint context it is rebuilt from, the fixed hypervolume frame and
//! the final key points.

use super::controlled::{ControlTuning, ControlledProblem};
use super::evaluator::{EvalMode, Evaluator};
use super::holdout::{attach_roads, road_summaries, roads_markdown, PointRoads, RoadSummary};
use super::keypoints::{key_points, FrontMember, KeyPoints};
use super::outcome::DesignOutcome;
use super::outputs::{keypoints_json, keypoints_markdown, tuning_columns};
use super::problem::TuningProblem;
use super::problem::FAILED_OBJECTIVE;
use super::scenario::{CabinObjective, TuningScenario};
use super::scenario_set::{check_disjoint, default_holdout_seeds, DEFAULT_HOLDOUT_COUNT};
use super::screening::{confirm, confirmation_runs, ScreeningProblem, ScreeningReport};
use super::seated::{SeatTuning, SeatedProblem};
use super::seated_outputs::SeatedKeyPoints;
use super::spec::ScenarioSpec;
use crate::error::{Error, Result};
use crate::input::design::Design;
use crate::input::seeds::SeedList;
use crate::input::truck::TruckSpec;
use haulride_optim::runner::{evaluation_rows, evaluations_header, write_pareto_csv, ArchiveRow};
use haulride_optim::runner::{CampaignFiles, Checkpoint, HypervolumeFn};
use haulride_optim::{hypervolume, Individual, ParetoFront, Problem};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Name of the suspension problem in checkpoints and on the command line.
pub const SUSPENSION_PROBLEM: &str = "suspension";

/// What a checkpoint of the tuning problem stores to rebuild the study
/// exactly, whoever started the run (the command line, the Python
/// package): the truck, the scenario, the training set of a run over
/// several scenarios and the held-out roads. Stored as the checkpoint's
/// `context` under the problem name [`SUSPENSION_PROBLEM`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StudyContext {
    /// The truck file's text (TOML) as used.
    pub truck_toml: String,
    /// The scenario (of a run over a scenario set: its first).
    pub scenario: TuningScenario,
    /// The training scenario set, aggregation, margin and racing of a run
    /// that was given one; absent for the paper's single road.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robust: Option<ScenarioSpec>,
    /// Seeds of the held-out roads; absent: [`DEFAULT_HOLDOUT_COUNT`] seeds
    /// from [`super::HOLDOUT_FIRST_SEED`] that are not training seeds.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub holdout_seeds: Option<SeedList>,
    /// How many front designs besides the key points are re-run on the
    /// held-out roads; absent: [`DEFAULT_HOLDOUT_FRONT`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub holdout_front: Option<usize>,
    /// The controlled strut tuned with the eight strut values and its
    /// constraints; absent: the passive problem. The hardware is the
    /// truck's `[control]` section, stored with the truck.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub control: Option<ControlTuning>,
    /// The RK4 step (ms) of the search's evaluations under screening
    /// ([`super::screening`]); absent: the scenarios' own step.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub screen_step_ms: Option<f64>,
    /// The seat's natural frequency and damping ratio tuned with the eight
    /// strut values and the seat-travel constraint ([`super::seated`]);
    /// absent: the truck's own seat, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seat: Option<SeatTuning>,
}

/// Front designs re-run on the held-out roads by default, besides the key
/// points: enough for the report's explorer to show robustness across the
/// front at about 20 x 20 x 2 extra runs (about a second on two cores).
pub const DEFAULT_HOLDOUT_FRONT: usize = 20;

/// Most front designs that may be re-run on the held-out roads.
pub const MAX_HOLDOUT_FRONT: usize = 1000;

impl StudyContext {
    /// The context of a checkpoint, or an error naming `file` when the
    /// checkpoint is not of the tuning problem or its context unreadable.
    pub fn of_checkpoint(cp: &Checkpoint, file: &str) -> Result<StudyContext> {
        if cp.problem != SUSPENSION_PROBLEM {
            return Err(Error::Parse {
                file: file.to_string(),
                message: format!(
                    "the checkpoint is of the problem `{}`, not of `{SUSPENSION_PROBLEM}`",
                    cp.problem
                ),
            });
        }
        StudyContext::from_value(&cp.context, file)
    }

    /// The context stored as `value` (a checkpoint's `context`); `file`
    /// names it in errors.
    pub fn from_value(value: &serde_json::Value, file: &str) -> Result<StudyContext> {
        serde_json::from_value(value.clone()).map_err(|e| Error::Parse {
            file: file.to_string(),
            message: format!("not a suspension checkpoint: {e}"),
        })
    }

    /// The context as a checkpoint stores it.
    pub fn to_value(&self) -> serde_json::Value {
        serde_json::to_value(self).unwrap_or(serde_json::Value::Null)
    }

    /// The truck of the context.
    pub fn truck(&self) -> Result<TruckSpec> {
        TruckSpec::from_toml_str(&self.truck_toml, "checkpoint truck")
    }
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
    /// R, O, A, B, C on the training scenarios and the held-out roads.
    pub roads: Vec<PointRoads>,
}

/// The tuning study of one truck: the problem NSGA-II optimises (on one
/// road or a scenario set), the reference design R, the held-out roads,
/// and what a checkpoint stores of them ([`StudyContext`]).
pub struct TuningStudy {
    /// The problem handed to the optimiser.
    pub problem: TuningProblem,
    /// The reference design R evaluated on every training scenario
    /// (aggregated over them) by the optimiser's kernel, without racing.
    pub reference: DesignOutcome,
    /// Seeds of the held-out roads (disjoint from the training seeds).
    pub holdout_seeds: SeedList,
    /// The training set as given (stored in the context); `None`: the
    /// single road of the scenario.
    given_spec: Option<ScenarioSpec>,
    /// Whether the held-out seeds were given (stored in the context).
    holdout_given: bool,
    /// Front designs re-run on the held-out roads, if given (stored in the
    /// context); `None`: [`DEFAULT_HOLDOUT_FRONT`].
    holdout_front: Option<usize>,
    /// The controlled problem, when the study tunes controlled struts
    /// (stored in the context); `None`: the passive problem.
    control: Option<Box<ControlledProblem>>,
    /// The search at a coarser step (stored in the context); `None`: the
    /// search runs at the scenarios' own step.
    screen: Option<Box<ScreeningProblem>>,
    /// The seated problem, when the study tunes the seat with the struts
    /// (stored in the context); `None`: the truck's own seat, if any.
    seat: Option<Box<SeatedProblem>>,
}

impl TuningStudy {
    /// Prepares the paper's single-road study (road generated once, R
    /// evaluated).
    pub fn new(truck: &TruckSpec, scenario: &TuningScenario) -> Result<TuningStudy> {
        TuningStudy::with_scenarios(truck, scenario, None, None)
    }

    /// Prepares a study over a training scenario set (`spec`; `None`: the
    /// single road of `scenario`) with its held-out roads (`None`: the
    /// default seeds). The held-out seeds must differ from the training
    /// seeds.
    pub fn with_scenarios(
        truck: &TruckSpec,
        scenario: &TuningScenario,
        spec: Option<ScenarioSpec>,
        holdout_seeds: Option<SeedList>,
    ) -> Result<TuningStudy> {
        let training = match &spec {
            Some(s) => s.clone(),
            None => ScenarioSpec::single(scenario),
        };
        training.validate("scenario set")?;
        let holdout_given = holdout_seeds.is_some();
        let holdout = match holdout_seeds {
            Some(h) => {
                check_disjoint(&training.set.seeds, &h, "--holdout-seeds")?;
                h
            }
            None => default_holdout_seeds(&training.set.seeds, DEFAULT_HOLDOUT_COUNT),
        };
        let evaluator = Evaluator::new(truck, &training)?;
        // Every scenario, no racing: R is the reference of the hypervolume
        // frame and of Table 4, infeasible or not. The kernel is the one the
        // optimiser runs, so R, the front and `haulride evaluate` agree bit
        // for bit on this machine.
        let reference = evaluator
            .evaluate_with(&[Design::of_truck(truck)], EvalMode::fastest(false))
            .remove(0);
        if !reference.objectives.iter().all(|v| v.is_finite()) {
            return Err(Error::Scenario(format!(
                "the truck's own struts (design R) cannot be simulated in the optimisation scenario: {}",
                reference.failure.clone().unwrap_or_default()
            )));
        }
        Ok(TuningStudy {
            problem: TuningProblem { evaluator },
            reference,
            holdout_seeds: holdout,
            given_spec: spec,
            holdout_given,
            holdout_front: None,
            control: None,
            screen: None,
            seat: None,
        })
    }

    /// The study of controlled struts on the same training scenarios: the
    /// controller's parameters tuned with the eight strut values under
    /// `tuning`'s constraints ([`ControlledProblem`]), with the hardware
    /// of the truck's `[control]` section. R stays the truck's own passive
    /// struts (the key point and the hypervolume frame).
    pub fn with_control(mut self, tuning: ControlTuning) -> Result<TuningStudy> {
        if self.scenario().cabin_objective != CabinObjective::Unweighted {
            return Err(Error::invalid(
                "command line",
                "--cabin-objective",
                self.scenario().cabin_objective.name(),
                "controlled struts are tuned on the unweighted cabin r.m.s. only (leave --cabin-objective out)",
            ));
        }
        if self.screen.is_some() {
            return Err(Error::invalid(
                "command line",
                "--control",
                tuning.kind.name(),
                "controlled struts are searched at the scenarios' own step (leave --screen-step-ms out)",
            ));
        }
        if self.seat.is_some() {
            return Err(Error::invalid(
                "command line",
                "--control",
                tuning.kind.name(),
                "controlled struts are tuned with the truck's own seat (leave --seat out)",
            ));
        }
        let hw = self.problem.evaluator.truck().control.hardware();
        let problem = ControlledProblem::new(self.problem.evaluator.clone(), tuning, hw)?;
        self.control = Some(Box::new(problem));
        Ok(self)
    }

    /// The search at `step_ms` (from 1, no screening, to
    /// [`super::MAX_SCREEN_STEP_MS`]) with the final population confirmed
    /// at the scenarios' own step ([`TuningStudy::final_front`]); passive
    /// struts only. Every reported number stays one of the scenarios' step.
    pub fn with_screening(mut self, step_ms: f64) -> Result<TuningStudy> {
        super::screening::check_screen_step_ms(step_ms, "command line", "--screen-step-ms")?;
        if self.control.is_some() {
            return Err(Error::invalid(
                "command line",
                "--screen-step-ms",
                step_ms,
                "applies to passive struts only (leave it out with --control)",
            ));
        }
        if self.seat.is_some() && step_ms != super::MIN_SCREEN_STEP_MS {
            return Err(Error::invalid(
                "command line",
                "--screen-step-ms",
                step_ms,
                "applies to the struts alone (leave it out with --seat)",
            ));
        }
        if step_ms == super::MIN_SCREEN_STEP_MS {
            self.screen = None;
            return Ok(self);
        }
        // The evaluator at the scenarios' step is used after the search
        // (confirmation, key points) and for the rare design the coarse
        // step cannot simulate: it builds each scenario's inputs as it
        // reaches them, so they are not held during the search beside the
        // coarse ones.
        let fine = Evaluator::new(self.problem.evaluator.truck(), self.training_spec())?.streamed();
        self.screen = Some(Box::new(ScreeningProblem::new(&fine, step_ms)?));
        self.problem.evaluator = fine;
        Ok(self)
    }

    /// The search at a coarser step, if the study screens.
    pub fn screening(&self) -> Option<&ScreeningProblem> {
        self.screen.as_deref()
    }

    /// The front whose numbers are reported, from the final population
    /// `population` (as the search evaluated it) and its front `front`.
    /// Without screening they are the search's own (nothing is run or
    /// written). With screening every design of `population` is run again
    /// at the scenarios' own step (every scenario, no racing), feasibility
    /// is decided and the front formed from those runs, and `dir` gets
    /// `pareto.csv` of that front and `confirmed.csv`, the runs in the
    /// format of `evaluations.csv` (generation `generation`).
    pub fn final_front(
        &self,
        dir: &Path,
        population: &[Individual],
        front: ParetoFront,
        generation: usize,
    ) -> Result<(ParetoFront, Option<ScreeningReport>)> {
        let Some(screen) = self.screening() else {
            return Ok((front, None));
        };
        let confirmed = confirmation_runs(self.evaluator(), population)?;
        let (front, report) = confirm(population, &confirmed, screen.step_ms(), screen.rescued());
        let columns = tuning_columns();
        write_pareto_csv(&dir.join("pareto.csv"), &front, &columns)?;
        let rows: Vec<ArchiveRow> = confirmed
            .into_iter()
            .map(|individual| ArchiveRow {
                generation,
                individual,
            })
            .collect();
        let mut text = evaluations_header(&columns);
        text.push_str(&evaluation_rows(&rows, &columns, FAILED_OBJECTIVE));
        haulride_io::write_atomic(dir.join("confirmed.csv"), text.as_bytes())?;
        Ok((front, Some(report)))
    }

    /// The controlled problem, if the study tunes controlled struts.
    pub fn control(&self) -> Option<&ControlledProblem> {
        self.control.as_deref()
    }

    /// The study with the seat's natural frequency and damping ratio tuned
    /// with the eight strut values under the seat-travel constraint
    /// ([`SeatedProblem`]); objective 1 must be the seat pan's a_w. R stays
    /// the truck's own struts and seat.
    pub fn with_seat(mut self, tuning: SeatTuning) -> Result<TuningStudy> {
        if let Some(c) = &self.control {
            return Err(Error::invalid(
                "command line",
                "--seat",
                "on",
                format!(
                    "the seat is tuned with passive struts (leave --control {} out)",
                    c.tuning.kind.name()
                ),
            ));
        }
        if let Some(s) = &self.screen {
            return Err(Error::invalid(
                "command line",
                "--seat",
                "on",
                format!(
                    "the seat is tuned at the scenarios' own step (leave --screen-step-ms {} out)",
                    s.step_ms()
                ),
            ));
        }
        self.seat = Some(Box::new(SeatedProblem::new(
            self.problem.evaluator.clone(),
            tuning,
        )?));
        Ok(self)
    }

    /// The seated problem, if the study tunes the seat.
    pub fn seat(&self) -> Option<&SeatedProblem> {
        self.seat.as_deref()
    }

    /// Re-runs `n` designs of the final front (spread evenly along the
    /// cabin objective) on the held-out roads besides the key points;
    /// from 0 to [`MAX_HOLDOUT_FRONT`].
    pub fn with_holdout_front(mut self, n: usize) -> Result<TuningStudy> {
        check_holdout_front(n, "command line", "--holdout-front")?;
        self.holdout_front = Some(n);
        Ok(self)
    }

    /// How many front designs are re-run on the held-out roads.
    pub fn holdout_front(&self) -> usize {
        self.holdout_front.unwrap_or(DEFAULT_HOLDOUT_FRONT)
    }

    /// Rebuilds the study a checkpoint's context describes.
    pub fn from_study_context(ctx: &StudyContext) -> Result<TuningStudy> {
        let mut study = TuningStudy::with_scenarios(
            &ctx.truck()?,
            &ctx.scenario,
            ctx.robust.clone(),
            ctx.holdout_seeds.clone(),
        )?;
        if let Some(c) = &ctx.control {
            study = study.with_control(c.clone())?;
        }
        if let Some(t) = ctx.seat {
            study = study.with_seat(t)?;
        }
        if let Some(ms) = ctx.screen_step_ms {
            super::screening::check_screen_step_ms(ms, "checkpoint", "screen_step_ms")?;
            study = study.with_screening(ms)?;
        }
        match ctx.holdout_front {
            Some(n) => {
                check_holdout_front(n, "checkpoint", "holdout_front")?;
                study.with_holdout_front(n)
            }
            None => Ok(study),
        }
    }

    /// Rebuilds the study of a checkpoint of the tuning problem; `file`
    /// names it in errors.
    pub fn from_checkpoint(cp: &Checkpoint, file: &str) -> Result<TuningStudy> {
        TuningStudy::from_study_context(&StudyContext::of_checkpoint(cp, file)?)
    }

    /// Rebuilds the study from a checkpoint's context value.
    pub fn from_context(value: &serde_json::Value) -> Result<TuningStudy> {
        TuningStudy::from_study_context(&StudyContext::from_value(value, "checkpoint")?)
    }

    /// The evaluator of the training scenarios.
    pub fn evaluator(&self) -> &Evaluator {
        &self.problem.evaluator
    }

    /// The problem the optimiser optimises.
    pub fn optimisation_problem(&self) -> &dyn Problem {
        match (&self.control, &self.screen, &self.seat) {
            (Some(c), _, _) => &**c,
            (None, Some(s), _) => &**s,
            (None, None, Some(s)) => &**s,
            (None, None, None) => &self.problem,
        }
    }

    /// The training scenario set (of one scenario for the paper's study).
    pub fn training_spec(&self) -> &ScenarioSpec {
        self.problem.evaluator.spec()
    }

    /// The training set as it was given, `None` for the paper's single
    /// road of the scenario.
    pub fn given_spec(&self) -> Option<&ScenarioSpec> {
        self.given_spec.as_ref()
    }

    /// The scenario (of a scenario set: its first).
    pub fn scenario(&self) -> &TuningScenario {
        &self.problem.evaluator.first().scenario
    }

    /// What a checkpoint stores to rebuild this study.
    pub fn study_context(&self) -> StudyContext {
        StudyContext {
            truck_toml: self.problem.evaluator.truck().to_toml_string(),
            scenario: self.scenario().clone(),
            robust: self.given_spec.clone(),
            holdout_seeds: self.holdout_given.then(|| self.holdout_seeds.clone()),
            holdout_front: self.holdout_front,
            control: self.control.as_ref().map(|c| c.tuning.clone()),
            screen_step_ms: self.screen.as_ref().map(|s| s.step_ms()),
            seat: self.seat.as_ref().map(|s| s.tuning),
        }
    }

    /// The context to store in checkpoints.
    pub fn context(&self) -> serde_json::Value {
        self.study_context().to_value()
    }

    /// Hypervolume in the fixed frame `[0, 2 f(R)]` per objective, i.e. of
    /// the objectives divided by twice R's, against the reference point
    /// `(1, 1, 1)`; 1 would be the whole box.
    ///
    /// With the power objective of a controlled study, the fourth axis is
    /// `[0, 2 P]` with `P` the power limit (or
    /// [`super::controlled::DEFAULT_MAX_POWER_KW`] without one).
    pub fn hypervolume_fn(&self) -> HypervolumeFn {
        let mut scale: Vec<f64> = self.reference.objectives.map(|v| 2.0 * v).to_vec();
        if let Some(c) = self.control.as_ref().filter(|c| c.tuning.power_objective) {
            let p = c
                .tuning
                .max_power_kw
                .unwrap_or(super::controlled::DEFAULT_MAX_POWER_KW);
            scale.push(2.0 * p);
        }
        let reference = vec![1.0; scale.len()];
        Box::new(move |points: &[Vec<f64>]| {
            let scaled: Vec<Vec<f64>> = points
                .iter()
                .map(|p| p.iter().zip(&scale).map(|(v, s)| v / s).collect())
                .collect();
            hypervolume(&scaled, &reference).unwrap_or(0.0)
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
                x: Design::from_slice(&m.x).expect("one value per variable"),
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
            columns: self.columns(),
            failed_objective: FAILED_OBJECTIVE,
        }
    }

    /// Columns of the campaign's CSV files.
    pub fn columns(&self) -> haulride_optim::runner::Columns {
        match (&self.control, &self.seat) {
            (Some(c), _) => c.tuning.columns(),
            (None, Some(_)) => SeatedProblem::columns(),
            (None, None) => tuning_columns(),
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
        let mut json = keypoints_json(&points);
        let mut extra_markdown = String::new();
        let roads = match (&self.control, &self.seat) {
            (None, Some(p)) => {
                let k = SeatedKeyPoints::of(self, p, &points, front)?;
                k.attach(&mut json);
                let held = SeatedKeyPoints::front_holdout(self, p, front, self.holdout_front())?;
                if !held.is_empty() {
                    json["front_holdout"] = serde_json::Value::Array(held);
                }
                k.write_design_files(dir)?;
                extra_markdown = k.markdown();
                k.roads
            }
            (None, None) => {
                let front_roads = self.front_roads(front)?;
                if !front_roads.is_empty() {
                    json["front_holdout"] = front_holdout_json(&front_roads);
                }
                self.point_roads(&points)?
            }
            (Some(c), _) => {
                let k =
                    super::controlled_outputs::ControlledKeyPoints::of(self, c, &points, front)?;
                k.attach(&mut json);
                let held = k.front_holdout(self, c, front, self.holdout_front())?;
                if !held.is_empty() {
                    json["front_holdout"] = serde_json::Value::Array(held);
                }
                k.write_design_files(dir)?;
                extra_markdown = k.markdown();
                k.roads
            }
        };
        attach_roads(&mut json, &roads);
        haulride_io::write_json(dir.join("keypoints.json"), &json)?;
        let mut markdown = keypoints_markdown(&points, self.reference.violation, front.len());
        markdown.push_str(&extra_markdown);
        let spec = self.training_spec();
        let training: Vec<(String, [f64; 3])> = [
            ("R", &points.r),
            ("O", &points.o),
            ("A", &points.a),
            ("B", &points.b),
            ("C", &points.c),
        ]
        .iter()
        .map(|(n, m)| (n.to_string(), m.objectives))
        .collect();
        markdown.push_str(&roads_markdown(
            &roads,
            &training,
            self.problem.evaluator.stroke_band_mm(),
            &spec.aggregate.label(),
        ));
        let cabin = self.scenario().cabin_objective;
        if cabin != CabinObjective::Unweighted {
            markdown = markdown.replacen(
                "\n\n",
                &format!(
                    "\n\nObjective 1 (`cabin_accel_rms_mps2`) is here {} \
                     (`--cabin-objective {}`), not the paper's unweighted RMS at the cabin CG: \
                     that row of the paper's table is not directly comparable.\n\n",
                    cabin.describe(),
                    cabin.name()
                ),
                1,
            );
        }
        haulride_io::write_atomic(dir.join("keypoints.md"), markdown.as_bytes())?;
        Ok(Some(KeyPointOutputs {
            points,
            json,
            markdown,
            roads,
        }))
    }

    /// The front designs chosen for the held-out roads
    /// ([`TuningStudy::holdout_front`] of them, evenly spaced along the
    /// cabin objective, the ends included), each with its held-out summary
    /// (margin 0, no racing).
    pub fn front_roads(&self, front: &ParetoFront) -> Result<Vec<(Design, RoadSummary)>> {
        let xs = spread_along_cabin(front, self.holdout_front());
        if xs.is_empty() {
            return Ok(vec![]);
        }
        let spec = self.training_spec();
        let truck = self.problem.evaluator.truck();
        let held = road_summaries(truck, &spec.holdout(self.holdout_seeds.clone()), &xs)?;
        Ok(xs.into_iter().zip(held).collect())
    }

    /// R, O, A, B, C on the training scenarios and on the held-out roads
    /// (margin 0, no racing: every scenario runs).
    pub fn point_roads(&self, points: &KeyPoints) -> Result<Vec<PointRoads>> {
        let named = [
            ("R", points.r.x),
            ("O", points.o.x),
            ("A", points.a.x),
            ("B", points.b.x),
            ("C", points.c.x),
        ];
        let xs: Vec<Design> = named.iter().map(|p| p.1).collect();
        let truck = self.problem.evaluator.truck();
        let spec = self.training_spec();
        let training = road_summaries(truck, &spec.holdout(spec.set.seeds.clone()), &xs)?;
        let holdout = road_summaries(truck, &spec.holdout(self.holdout_seeds.clone()), &xs)?;
        Ok(named
            .iter()
            .zip(training.into_iter().zip(holdout))
            .map(|(p, (training, holdout))| PointRoads {
                point: p.0.to_string(),
                training,
                holdout,
            })
            .collect())
    }
}

/// Checks a count of front designs for the held-out roads.
fn check_holdout_front(n: usize, source: &str, key: &str) -> Result<()> {
    if n > MAX_HOLDOUT_FRONT {
        return Err(Error::invalid(
            source,
            key,
            n,
            format!("must be from 0 to {MAX_HOLDOUT_FRONT} front designs"),
        ));
    }
    Ok(())
}

/// `n` designs of `front` evenly spaced in the order of the cabin
/// objective (ties by position on the front), both ends included; every
/// member when the front has at most `n`.
fn spread_along_cabin(front: &ParetoFront, n: usize) -> Vec<Design> {
    spread_indices(front, n)
        .into_iter()
        .filter_map(|i| Design::from_slice(&front.members[i].x))
        .collect()
}

/// The members of `front` [`spread_along_cabin`] picks.
pub(super) fn spread_rows(front: &ParetoFront, n: usize) -> Vec<&Individual> {
    spread_indices(front, n)
        .into_iter()
        .map(|i| &front.members[i])
        .collect()
}

/// The row of `front` that is the key point `m` (same strut values and
/// objectives), whose vector carries what a key point's eight values do
/// not (a controller's or a seat's values).
pub(super) fn row_of<'f>(front: &'f ParetoFront, m: &FrontMember) -> Option<&'f Individual> {
    front.members.iter().find(|f| {
        Design::from_slice(&f.x) == Some(m.x) && f.evaluation.objectives[..3] == m.objectives[..]
    })
}

/// A `front_holdout` row: a design file's object `o` with its held-out
/// summary `held`.
pub(super) fn holdout_row(
    mut o: serde_json::Map<String, serde_json::Value>,
    held: &RoadSummary,
) -> serde_json::Value {
    o.insert(
        "holdout".into(),
        serde_json::to_value(held).unwrap_or_default(),
    );
    serde_json::Value::Object(o)
}

/// The members of `front` [`spread_along_cabin`] picks, by index.
pub(super) fn spread_indices(front: &ParetoFront, n: usize) -> Vec<usize> {
    let mut order: Vec<usize> = (0..front.members.len()).collect();
    order.sort_by(|&a, &b| {
        let (fa, fb) = (
            front.members[a].evaluation.objectives[0],
            front.members[b].evaluation.objectives[0],
        );
        fa.total_cmp(&fb).then(a.cmp(&b))
    });
    match (order.len(), n) {
        (_, 0) | (0, _) => vec![],
        (len, n) if len <= n => order,
        (_, 1) => vec![order[0]],
        (len, n) => {
            let mut picked: Vec<usize> = (0..n)
                .map(|i| order[(i * (len - 1) + (n - 1) / 2) / (n - 1)])
                .collect();
            picked.dedup();
            picked
        }
    }
}

/// The `front_holdout` array of `keypoints.json`: per design its eight
/// values by key and its `holdout` summary.
fn front_holdout_json(rows: &[(Design, RoadSummary)]) -> serde_json::Value {
    serde_json::Value::Array(
        rows.iter()
            .map(|(x, held)| {
                let mut o = serde_json::Map::new();
                for (v, value) in x.named() {
                    o.insert(v.key.to_string(), serde_json::json!(value));
                }
                o.insert(
                    "holdout".into(),
                    serde_json::to_value(held).unwrap_or_default(),
                );
                serde_json::Value::Object(o)
            })
            .collect(),
    )
}

/// The designs and held-out summaries of a `keypoints.json` value's
/// `front_holdout` array (empty without one).
pub fn front_holdout(json: &serde_json::Value) -> Vec<(Design, RoadSummary)> {
    let Some(rows) = json.get("front_holdout").and_then(|v| v.as_array()) else {
        return vec![];
    };
    rows.iter()
        .filter_map(|row| {
            let values: Option<Vec<f64>> = crate::input::design::DESIGN_KEYS
                .iter()
                .map(|k| row.get(*k).and_then(|v| v.as_f64()))
                .collect();
            let x = Design::from_slice(&values?)?;
            let held = serde_json::from_value(row.get("holdout")?.clone()).ok()?;
            Some((x, held))
        })
        .collect()
}
