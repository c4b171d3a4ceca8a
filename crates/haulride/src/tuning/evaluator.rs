//! The one evaluator of the tuning problem: every design through every
//! scenario of a [`ScenarioSpec`]'s set (common random numbers), its
//! objectives aggregated ([`Aggregate`](super::Aggregate)) and its stroke
//! constraint required on every scenario with the spec's margin (see
//! [`super::spec`] for the margin and racing). The paper's single road is
//! the set of one scenario ([`Evaluator::single`]).

use super::one_road::RoadScenario;
use super::outcome::{DesignOutcome, ScenarioValue};
use super::scenario::TuningScenario;
use super::scenario_set::ScenarioLabel;
use super::spec::ScenarioSpec;
use crate::error::Result;
use crate::input::design::{Design, DesignSpace};
use crate::input::truck::TruckSpec;
use crate::lanes::Kernel;
use rayon::prelude::*;

/// How an evaluation runs: the lane kernel and whether a design leaves
/// the remaining scenarios once it is infeasible. Every mode gives the same
/// value of every scenario a design runs; without racing a design runs them
/// all.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EvalMode {
    /// The lane kernel ([`Kernel::detect`]: the fastest this CPU runs; the
    /// kernels of one arithmetic give bitwise the same values, a fused one
    /// ([`Kernel::fused`]) agrees with the unfused ones to rounding).
    pub kernel: Kernel,
    /// Racing: skip a design's remaining scenarios once it is infeasible.
    pub racing: bool,
}

impl EvalMode {
    /// The scalar reference path: one `f64` lane per design, every
    /// scenario run.
    pub const REFERENCE: EvalMode = EvalMode {
        kernel: Kernel::Scalar,
        racing: false,
    };

    /// The fastest kernel of this CPU, with or without racing.
    pub fn fastest(racing: bool) -> EvalMode {
        EvalMode {
            kernel: Kernel::detect(),
            racing,
        }
    }
}

/// A [`ScenarioSpec`] made ready for many designs: one [`RoadScenario`]
/// (and road) per scenario.
///
/// The road inputs of every step of a scenario's runs (a drive table per
/// run, docs/performance.md "Memory") are by default built on the
/// scenario's first evaluation and kept for the next ones, as an
/// optimisation evaluates every generation on the same scenarios. An
/// evaluator made [`Evaluator::streamed`] builds them as it reaches a
/// scenario and drops them after it, so that an evaluation visiting many
/// scenarios once (a held-out validation) holds the inputs of at most one
/// scenario per thread, whatever the number of scenarios.
#[derive(Clone, Debug)]
pub struct Evaluator {
    spec: ScenarioSpec,
    space: DesignSpace,
    roads: Vec<RoadScenario>,
    labels: Vec<ScenarioLabel>,
    keep_inputs: bool,
}

impl Evaluator {
    /// Prepares every scenario of `spec` for `truck` (roads generated once).
    pub fn new(truck: &TruckSpec, spec: &ScenarioSpec) -> Result<Evaluator> {
        spec.validate("scenario set")?;
        let roads = spec
            .set
            .scenarios()
            .iter()
            .map(|sc| RoadScenario::new(truck, sc))
            .collect::<Result<Vec<_>>>()?;
        Ok(Evaluator {
            spec: spec.clone(),
            space: DesignSpace::of_truck(truck),
            roads,
            labels: spec.set.labels(),
            keep_inputs: true,
        })
    }

    /// This evaluator with each scenario's road inputs built when an
    /// evaluation reaches the scenario and dropped after it (without
    /// racing, the scenarios then run in rounds of one per thread of the
    /// rayon pool). The values are bitwise those of the evaluator that
    /// keeps them; only memory and the cost of building the inputs again
    /// on a later evaluation differ.
    pub fn streamed(mut self) -> Evaluator {
        self.keep_inputs = false;
        self
    }

    /// The paper's single-road evaluation of `scenario` (the set of its one
    /// scenario, [`ScenarioSpec::single`]).
    pub fn single(truck: &TruckSpec, scenario: &TuningScenario) -> Result<Evaluator> {
        Evaluator::new(truck, &ScenarioSpec::single(scenario))
    }

    /// Whether the scenarios' road inputs are kept between evaluations
    /// (not [`Evaluator::streamed`]).
    pub fn keeps_inputs(&self) -> bool {
        self.keep_inputs
    }

    /// The set, aggregation, margin and racing.
    pub fn spec(&self) -> &ScenarioSpec {
        &self.spec
    }

    /// The decision variables and their bounds.
    pub fn space(&self) -> &DesignSpace {
        &self.space
    }

    /// The baseline truck (its struts give the reference design R).
    pub fn truck(&self) -> &TruckSpec {
        &self.roads[0].truck
    }

    /// The prepared scenarios, in the set's order.
    pub fn roads(&self) -> &[RoadScenario] {
        &self.roads
    }

    /// The first scenario (of the paper's study: its one road).
    pub fn first(&self) -> &RoadScenario {
        &self.roads[0]
    }

    /// Seed, level and group of each scenario.
    pub fn labels(&self) -> &[ScenarioLabel] {
        &self.labels
    }

    /// Stroke band `[lower, upper]` (m).
    pub fn stroke_band(&self) -> [f64; 2] {
        self.roads[0].stroke_band
    }

    /// Stroke band `[lower, upper]` (mm).
    pub fn stroke_band_mm(&self) -> [f64; 2] {
        self.stroke_band().map(|v| v * 1e3)
    }

    /// One design over every scenario by the scalar reference path
    /// ([`EvalMode::REFERENCE`]): [`Evaluator::evaluate_with`] of one
    /// design.
    pub fn evaluate_one(&self, design: &Design) -> DesignOutcome {
        self.evaluate_with(std::slice::from_ref(design), EvalMode::REFERENCE)
            .pop()
            .expect("one outcome per design")
    }

    /// Evaluates many designs over every scenario with the fastest kernel
    /// and the spec's racing; see [`Evaluator::evaluate_with`].
    pub fn evaluate(&self, designs: &[Design]) -> Vec<DesignOutcome> {
        self.evaluate_with(designs, EvalMode::fastest(self.spec.racing))
    }

    /// Evaluates many designs over every scenario (each design leaves the
    /// remaining scenarios once infeasible if `mode.racing`); in the order
    /// of `designs`, deterministic and independent of the thread count.
    /// Without racing the scenarios run in parallel, and each scenario's
    /// value is exactly what the evaluation of that scenario alone gives.
    ///
    /// # Panics
    ///
    /// If the CPU lacks the instruction set of `mode.kernel`.
    pub fn evaluate_with(&self, designs: &[Design], mode: EvalMode) -> Vec<DesignOutcome> {
        self.evaluate_inner(designs, mode, false)
    }

    /// [`Evaluator::evaluate_with`] without racing for a stage that a stop
    /// request ([`crate::stop`]) ends between scenarios: once one is asked
    /// for, no further scenario starts and the stage ends with
    /// [`crate::error::Error::Interrupted`] naming `stage`.
    pub fn evaluate_stoppable(
        &self,
        designs: &[Design],
        stage: &str,
    ) -> crate::error::Result<Vec<DesignOutcome>> {
        let outcomes = self.evaluate_inner(designs, EvalMode::fastest(false), true);
        if crate::stop::requested() {
            return Err(crate::error::Error::Interrupted(stage.into()));
        }
        Ok(outcomes)
    }

    fn evaluate_inner(
        &self,
        designs: &[Design],
        mode: EvalMode,
        stoppable: bool,
    ) -> Vec<DesignOutcome> {
        self.evaluate_by(
            designs,
            mode.racing,
            stoppable,
            |x| *x,
            |_, road, xs| self.road_values(road, mode.kernel, xs),
        )
    }

    /// The one evaluation over the set, for designs of any kind `D`:
    /// `run(j, road, xs)` gives the values (without margin) of the designs
    /// `xs` on scenario `j`, `road`; `x_of` the eight strut values of a
    /// design. The spec's margin, racing (if `racing`), the aggregation and
    /// the stop between scenarios (if `stoppable`) are those of
    /// [`Evaluator::evaluate_with`], so a controlled design is held to the
    /// same rules as a passive one.
    pub(crate) fn evaluate_by<D: Clone + Sync>(
        &self,
        designs: &[D],
        racing: bool,
        stoppable: bool,
        x_of: impl Fn(&D) -> Design,
        run: impl Fn(usize, &RoadScenario, &[D]) -> Vec<ScenarioValue> + Sync,
    ) -> Vec<DesignOutcome> {
        let n = designs.len();
        let k = self.roads.len();
        let mut values: Vec<Vec<Option<ScenarioValue>>> = vec![vec![None; k]; n];
        if !racing {
            // Kept inputs: every scenario at once. Streamed: one scenario
            // per thread at a time, so that only their inputs are held.
            let round = if self.keep_inputs {
                k.max(1)
            } else {
                rayon::current_num_threads().max(1)
            };
            let mut per_scenario: Vec<Vec<ScenarioValue>> = Vec::with_capacity(k);
            for (c, roads) in self.roads.chunks(round).enumerate() {
                let outs: Vec<Vec<ScenarioValue>> = roads
                    .par_iter()
                    .enumerate()
                    .map(|(i, road)| {
                        if stoppable && crate::stop::requested() {
                            // A stop was asked for: the scenario is not run
                            // and the caller (which checks the request)
                            // drops these values.
                            return designs.iter().map(|_| ScenarioValue::not_run()).collect();
                        }
                        self.with_margin(road, run(c * round + i, road, designs))
                    })
                    .collect();
                per_scenario.extend(outs);
            }
            for (j, outs) in per_scenario.into_iter().enumerate() {
                for (d, v) in outs.into_iter().enumerate() {
                    values[d][j] = Some(v);
                }
            }
        } else {
            let mut alive: Vec<usize> = (0..n).collect();
            for (j, road) in self.roads.iter().enumerate() {
                if alive.is_empty() {
                    break;
                }
                let xs: Vec<D> = alive.iter().map(|&d| designs[d].clone()).collect();
                let outs = self.with_margin(road, run(j, road, &xs));
                let mut next = Vec::with_capacity(alive.len());
                for (&d, v) in alive.iter().zip(outs) {
                    let stays = v.violation_m <= 0.0;
                    values[d][j] = Some(v);
                    if stays {
                        next.push(d);
                    }
                }
                alive = next;
            }
        }
        designs
            .iter()
            .zip(values)
            .map(|(x, vals)| self.combine(x_of(x), vals))
            .collect()
    }

    /// One scenario's values (no margin), its road inputs kept or built
    /// for the call.
    fn road_values(
        &self,
        road: &RoadScenario,
        kernel: Kernel,
        designs: &[Design],
    ) -> Vec<ScenarioValue> {
        if self.keep_inputs {
            road.evaluate(kernel, designs)
        } else {
            road.evaluate_once(kernel, designs)
        }
    }

    /// One scenario's values with the spec's margin applied.
    fn with_margin(
        &self,
        road: &RoadScenario,
        mut values: Vec<ScenarioValue>,
    ) -> Vec<ScenarioValue> {
        let m = self.spec.stroke_margin_mm * 1e-3;
        let [lo, hi] = road.stroke_band;
        for v in &mut values {
            let s = v.strokes_mm.map(|v| v * 1e-3);
            if m > 0.0 && s.iter().all(|v| v.is_finite()) {
                for axle in 0..2 {
                    v.violation_m += (s[axle] - (hi - m)).clamp(0.0, m);
                    v.violation_m += ((lo + m) - s[axle + 2]).clamp(0.0, m);
                }
            }
        }
        values
    }

    /// Aggregates one design's scenario values.
    fn combine(&self, x: Design, scenarios: Vec<Option<ScenarioValue>>) -> DesignOutcome {
        let run: Vec<&ScenarioValue> = scenarios.iter().flatten().collect();
        let objectives = std::array::from_fn(|i| {
            let v: Vec<f64> = run.iter().map(|s| s.objectives[i]).collect();
            self.spec.aggregate.apply(&v)
        });
        let violation = run.iter().map(|s| s.violation_m).fold(0.0, f64::max);
        let mut strokes_mm = [
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::INFINITY,
        ];
        for s in &run {
            for i in 0..2 {
                strokes_mm[i] = strokes_mm[i].max(s.strokes_mm[i]);
                strokes_mm[i + 2] = strokes_mm[i + 2].min(s.strokes_mm[i + 2]);
            }
        }
        if run
            .iter()
            .any(|s| s.strokes_mm.iter().any(|v| !v.is_finite()))
        {
            strokes_mm = [f64::NAN; 4];
        }
        let several = self.labels.len() > 1;
        let failure = self.labels.iter().zip(&scenarios).find_map(|(label, s)| {
            let f = s.as_ref()?.failure.as_ref()?;
            Some(if several {
                format!("{}: {f}", label.describe(&self.spec.set))
            } else {
                f.clone()
            })
        });
        DesignOutcome {
            x,
            objectives,
            violation,
            strokes_mm,
            scenarios,
            failure,
        }
    }
}
