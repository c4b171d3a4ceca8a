//! Surrogate-assisted NSGA-II: each generation, NSGA-II's variation makes
//! many more candidate offspring than it simulates, a cheap model fitted
//! on the designs simulated so far ([`crate::rbf`]) predicts them, and only
//! the most promising few are evaluated by the problem. Predicted values
//! never enter the population, the archive or a result: survival, mating
//! and every reported number use simulated designs only.
//!
//! One generation ([`SurrogateNsga2::step`]):
//! 1. `candidates_per_offspring x pop_size` candidates by NSGA-II's own
//!    mating (tournament, SBX, polynomial mutation, duplicates of the
//!    population eliminated), all random draws before anything is
//!    evaluated, as in [`crate::Nsga2`];
//! 2. one RBF model per objective and one of the aggregated constraint
//!    violation, fitted on the current population and the most recently
//!    simulated designs (at most `max_samples` in all, so fitting stays a
//!    fraction of a second). Outputs are made robust first: the violation
//!    is modelled as `ln(1 + v / v_typ)`, and each output is clipped above
//!    at its 90th percentile plus the 10-90 % spread, so that the large
//!    penalty of a failed design does not bend the model everywhere;
//! 3. the candidates are ranked with the population by constraint
//!    domination on their predicted values (population members on their
//!    simulated ones), and the candidates of the best fronts are taken,
//!    within a front by largest crowding distance, for
//!    `batch - explore` places; the `explore` remaining places go to the
//!    candidates farthest from every sample (a greedy max-min choice in
//!    the unit box), so the model keeps learning where it knows least;
//! 4. the chosen candidates are simulated, and NSGA-II's survival keeps
//!    the best `pop_size` of parents and simulated offspring.
//!
//! Steps 2 and 3 draw no random numbers and run on one thread in a fixed
//! order, so a run is bitwise the same for any number of threads the
//! problem uses. The state adds the sample archive to NSGA-II's, so a
//! checkpoint continues the run exactly.

use std::collections::HashSet;

use serde::{Deserialize, Serialize};

use super::config::Nsga2Config;
use super::crowding::crowding_distance;
use super::error::OptimError;
use super::individual::Individual;
use super::nsga2::Nsga2;
use super::nsga2_state::Nsga2State;
use super::problem::{evaluate_individuals, validated_bounds, Evaluation, Problem};
use super::rbf::Rbf;
use super::sorting::non_dominated_fronts;
use crate::algorithm::{Algorithm, GenerationRecord, PopulationState};

/// Settings of [`SurrogateNsga2`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SurrogateConfig {
    /// NSGA-II's settings (population, seed, operators).
    pub nsga2: Nsga2Config,
    /// Designs simulated per generation after the initial population, at
    /// least 1 and at most `pop_size`; `None` means a quarter of the
    /// population (see `docs/optimiser.md`).
    pub batch: Option<usize>,
    /// Candidates per member of the population:
    /// `candidates_per_offspring x pop_size` candidates are made and
    /// predicted each generation (from 1 to 64).
    pub candidates_per_offspring: usize,
    /// Samples the models are fitted on, at most (the population first,
    /// then the most recently simulated designs); at least `pop_size`.
    pub max_samples: usize,
    /// Places of a batch given to the candidates farthest from the samples,
    /// as a fraction of the batch in `[0, 1)` (rounded down).
    pub explore_fraction: f64,
    /// Ridge of the RBF system relative to its largest kernel value.
    pub ridge: f64,
}

impl Default for SurrogateConfig {
    fn default() -> Self {
        SurrogateConfig {
            nsga2: Nsga2Config::default(),
            batch: None,
            candidates_per_offspring: 8,
            max_samples: 600,
            explore_fraction: 0.1,
            ridge: 1e-10,
        }
    }
}

impl SurrogateConfig {
    /// Designs simulated per generation after the first.
    pub fn batch_size(&self) -> usize {
        self.batch.unwrap_or((self.nsga2.pop_size / 4).max(1))
    }

    /// Checks every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), OptimError> {
        self.nsga2.validate()?;
        let pop = self.nsga2.pop_size;
        let bad = |field, value: String, allowed| {
            Err(OptimError::InvalidConfig {
                field,
                value,
                allowed,
            })
        };
        if let Some(b) = self.batch {
            if b == 0 || b > pop {
                return bad(
                    "surrogate batch",
                    b.to_string(),
                    "at least 1 and at most the population size",
                );
            }
        }
        if self.candidates_per_offspring == 0 || self.candidates_per_offspring > 64 {
            return bad(
                "candidates_per_offspring",
                self.candidates_per_offspring.to_string(),
                "from 1 to 64",
            );
        }
        if self.max_samples < pop || self.max_samples > 5000 {
            return bad(
                "max_samples",
                self.max_samples.to_string(),
                "at least the population size and at most 5000",
            );
        }
        if !(0.0..1.0).contains(&self.explore_fraction) {
            return bad(
                "explore_fraction",
                self.explore_fraction.to_string(),
                "a fraction in [0, 1)",
            );
        }
        if !(self.ridge.is_finite() && self.ridge >= 0.0) {
            return bad("ridge", self.ridge.to_string(), "a finite number >= 0");
        }
        Ok(())
    }
}

/// NSGA-II with surrogate pre-screening of the offspring.
#[derive(Clone, Debug, PartialEq)]
pub struct SurrogateNsga2 {
    config: SurrogateConfig,
    nsga2: Nsga2,
}

/// The state of a [`SurrogateNsga2`] run: NSGA-II's and the designs the
/// models are fitted on.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SurrogateState {
    /// NSGA-II's state (population, ranks, random stream, simulations).
    pub nsga2: Nsga2State,
    /// The most recently simulated designs, oldest first, at most
    /// `max_samples`.
    pub samples: Vec<Individual>,
    /// Candidates predicted by the models so far.
    pub n_predicted: usize,
}

impl PopulationState for SurrogateState {
    fn population(&self) -> &[Individual] {
        self.nsga2.population()
    }
    fn generation(&self) -> usize {
        self.nsga2.generation()
    }
    /// Simulated designs (predictions are not evaluations).
    fn n_evaluations(&self) -> usize {
        self.nsga2.n_evaluations()
    }
    fn first_front_size(&self) -> usize {
        self.nsga2.first_front_size()
    }
}

impl SurrogateNsga2 {
    /// Checks `config` (see [`SurrogateConfig::validate`]).
    pub fn new(config: SurrogateConfig) -> Result<Self, OptimError> {
        config.validate()?;
        let nsga2 = Nsga2::new(config.nsga2.clone())?;
        Ok(SurrogateNsga2 { config, nsga2 })
    }

    /// The configuration.
    pub fn config(&self) -> &SurrogateConfig {
        &self.config
    }

    /// The samples the models are fitted on: the population, then the
    /// most recent other simulated designs, at most `max_samples`, no
    /// decision vector twice.
    fn training_set<'s>(&self, state: &'s SurrogateState) -> Vec<&'s Individual> {
        let mut seen = HashSet::new();
        let mut set = Vec::with_capacity(self.config.max_samples);
        let recent = state.samples.iter().rev();
        for ind in state.nsga2.population.iter().chain(recent) {
            if set.len() == self.config.max_samples {
                break;
            }
            if seen.insert(bits(&ind.x)) {
                set.push(ind);
            }
        }
        set
    }

    /// Which of `candidates` to simulate (indices, in the order chosen).
    fn choose(
        &self,
        state: &SurrogateState,
        bounds: &[(f64, f64)],
        candidates: &[Vec<f64>],
    ) -> Vec<usize> {
        let batch = self.config.batch_size().min(candidates.len());
        let training = self.training_set(state);
        let Some(model) = Model::fit(&training, bounds, self.config.ridge) else {
            // Samples on a hyperplane: nothing to predict with, the
            // candidates are taken in the order they were made.
            return (0..batch).collect();
        };
        let predicted: Vec<Evaluation> = candidates.iter().map(|x| model.predict(x)).collect();
        let explore = ((batch as f64 * self.config.explore_fraction).floor() as usize).min(batch);
        let exploit = batch - explore;

        // Fronts of population (simulated) and candidates (predicted).
        let pop = &state.nsga2.population;
        let merged: Vec<&Evaluation> = pop
            .iter()
            .map(|i| &i.evaluation)
            .chain(predicted.iter())
            .collect();
        let mut chosen = Vec::with_capacity(batch);
        let mut taken = vec![false; candidates.len()];
        for front in non_dominated_fronts(&merged) {
            if chosen.len() == exploit {
                break;
            }
            let objectives: Vec<&[f64]> = front
                .iter()
                .map(|&i| merged[i].objectives.as_slice())
                .collect();
            let distance = crowding_distance(&objectives);
            let mut members: Vec<(usize, f64)> = front
                .iter()
                .zip(&distance)
                .filter(|(&i, _)| i >= pop.len())
                .map(|(&i, &d)| (i - pop.len(), d))
                .collect();
            members.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
            for (c, _) in members.into_iter().take(exploit - chosen.len()) {
                taken[c] = true;
                chosen.push(c);
            }
        }

        // Greedy max-min distance to the samples and the chosen ones.
        let mut nearest: Vec<f64> = candidates
            .iter()
            .map(|x| model.rbf.distance_to_samples(x))
            .collect();
        let unit = |x: &[f64]| {
            let lower: Vec<f64> = bounds.iter().map(|b| b.0).collect();
            let width: Vec<f64> = bounds.iter().map(|b| b.1 - b.0).collect();
            super::rbf::scale(x, &lower, &width)
        };
        let units: Vec<Vec<f64>> = candidates.iter().map(|x| unit(x)).collect();
        let update = |nearest: &mut [f64], c: usize| {
            for (k, u) in units.iter().enumerate() {
                let d = distance(u, &units[c]);
                if d < nearest[k] {
                    nearest[k] = d;
                }
            }
        };
        for &c in &chosen {
            update(&mut nearest, c);
        }
        while chosen.len() < batch {
            let Some(c) = (0..candidates.len())
                .filter(|&k| !taken[k])
                .max_by(|&a, &b| nearest[a].total_cmp(&nearest[b]).then(b.cmp(&a)))
            else {
                break;
            };
            taken[c] = true;
            chosen.push(c);
            update(&mut nearest, c);
        }
        chosen
    }
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q) * (p - q))
        .sum::<f64>()
        .sqrt()
}

fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|&v| (v + 0.0).to_bits()).collect()
}

/// The models of the objectives and the violation, with the output
/// transforms they were fitted under.
struct Model {
    rbf: Rbf,
    /// Per output: the upper clip applied to the training values.
    clip: Vec<f64>,
    /// Typical violation of the infeasible samples (the violation's scale).
    violation_scale: f64,
    n_obj: usize,
}

impl Model {
    fn fit(training: &[&Individual], bounds: &[(f64, f64)], ridge: f64) -> Option<Model> {
        let n_obj = training.first()?.evaluation.objectives.len();
        let mut positive: Vec<f64> = training
            .iter()
            .map(|i| i.evaluation.violation)
            .filter(|&v| v > 0.0)
            .collect();
        positive.sort_by(f64::total_cmp);
        let violation_scale = positive.get(positive.len() / 2).copied().unwrap_or(1.0);
        let mut ys: Vec<Vec<f64>> = training
            .iter()
            .map(|i| {
                let mut y = i.evaluation.objectives.clone();
                y.push((i.evaluation.violation / violation_scale).ln_1p());
                y
            })
            .collect();
        let clip: Vec<f64> = (0..=n_obj)
            .map(|o| {
                let mut v: Vec<f64> = ys.iter().map(|y| y[o]).collect();
                v.sort_by(f64::total_cmp);
                let q = |p: f64| v[((v.len() - 1) as f64 * p).round() as usize];
                q(0.9) + (q(0.9) - q(0.1))
            })
            .collect();
        for y in &mut ys {
            for (v, c) in y.iter_mut().zip(&clip) {
                *v = v.min(*c);
            }
        }
        let xs: Vec<Vec<f64>> = training.iter().map(|i| i.x.clone()).collect();
        // A ridge ten thousand times larger is tried before giving up.
        let rbf = Rbf::fit(&xs, &ys, bounds, ridge)
            .or_else(|_| Rbf::fit(&xs, &ys, bounds, (ridge * 1e4).max(1e-8)))
            .ok()?;
        Some(Model {
            rbf,
            clip,
            violation_scale,
            n_obj,
        })
    }

    /// The predicted evaluation of `x` (objectives clipped as in training,
    /// the violation transformed back, never negative).
    fn predict(&self, x: &[f64]) -> Evaluation {
        let y = self.rbf.predict(x);
        let objectives: Vec<f64> = y[..self.n_obj]
            .iter()
            .zip(&self.clip)
            .map(|(v, c)| v.min(*c))
            .collect();
        let t = y[self.n_obj].min(self.clip[self.n_obj]);
        let violation = if t > 0.0 {
            self.violation_scale * t.exp_m1()
        } else {
            0.0
        };
        Evaluation {
            objectives,
            violation,
            extras: Vec::new(),
        }
    }
}

impl Algorithm for SurrogateNsga2 {
    type State = SurrogateState;

    fn name(&self) -> &'static str {
        "nsga2-surrogate"
    }

    /// NSGA-II's generation 1; the initial population is the first set of
    /// samples.
    fn init<P: Problem + ?Sized>(&self, problem: &P) -> Result<SurrogateState, OptimError> {
        let nsga2 = self.nsga2.init(problem)?;
        Ok(SurrogateState {
            samples: nsga2.population.clone(),
            nsga2,
            n_predicted: 0,
        })
    }

    /// One generation: candidates made, predicted, the chosen batch
    /// simulated, survival (see the module's description). On error
    /// `state` is unchanged.
    fn step<P: Problem + ?Sized>(
        &self,
        problem: &P,
        state: &mut SurrogateState,
    ) -> Result<GenerationRecord, OptimError> {
        let bounds = validated_bounds(problem)?;
        self.nsga2.check_state(problem, &bounds, &state.nsga2)?;
        let mut rng = state.nsga2.rng.clone();
        let n_candidates = self.config.candidates_per_offspring * self.config.nsga2.pop_size;
        let candidates = self
            .nsga2
            .offspring(&state.nsga2, &bounds, n_candidates, &mut rng);
        let chosen = self.choose(state, &bounds, &candidates);
        let xs: Vec<Vec<f64>> = chosen.iter().map(|&c| candidates[c].clone()).collect();
        let simulated = evaluate_individuals(problem, xs)?;

        self.nsga2.survive(&mut state.nsga2, &simulated, rng);
        state.n_predicted += candidates.len();
        state.samples.extend(simulated.iter().cloned());
        let excess = state.samples.len().saturating_sub(self.config.max_samples);
        state.samples.drain(..excess);
        Ok(GenerationRecord::after(&*state, simulated))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_bad_fields_are_named() {
        let c = SurrogateConfig::default();
        assert!(c.validate().is_ok());
        assert_eq!(c.batch_size(), 25);
        for (config, field) in [
            (
                SurrogateConfig {
                    batch: Some(0),
                    ..Default::default()
                },
                "batch",
            ),
            (
                SurrogateConfig {
                    batch: Some(101),
                    ..Default::default()
                },
                "batch",
            ),
            (
                SurrogateConfig {
                    candidates_per_offspring: 0,
                    ..Default::default()
                },
                "candidates_per_offspring",
            ),
            (
                SurrogateConfig {
                    max_samples: 99,
                    ..Default::default()
                },
                "max_samples",
            ),
            (
                SurrogateConfig {
                    explore_fraction: 1.0,
                    ..Default::default()
                },
                "explore_fraction",
            ),
        ] {
            let err = config.validate().unwrap_err();
            assert!(err.to_string().contains(field), "{err}");
        }
    }
}
