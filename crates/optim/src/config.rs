//! Settings of NSGA-II.

use serde::{Deserialize, Serialize};

use super::error::OptimError;
use super::selection::TournamentRule;

/// All parameters of [`super::nsga2::Nsga2`]. The defaults are those of
/// pymoo 0.6's NSGA-II, which keeps Deb et al. 2002, Section V (crossover
/// probability 0.9, mutation probability `1/n_var`, `eta_c = 15`,
/// `eta_m = 20`) and adds: a child is mutated with probability 0.9,
/// duplicate offspring are eliminated, the tournament compares feasible
/// non-dominated parents by crowding alone, and ties are cut at random
/// (`docs/optimiser.md` measures each). Population 100. How long it runs is
/// a [`crate::Termination`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Nsga2Config {
    /// Population size `N >= 4`; also the number of offspring per
    /// generation. An odd size works: the last mating's second child is
    /// discarded.
    pub pop_size: usize,
    /// Seed of the random stream (`crate::rng::Rng::new(seed)`).
    pub seed: u64,
    /// SBX distribution index `eta_c > 0`.
    pub eta_c: f64,
    /// Probability that a pair of parents is crossed, in `[0, 1]`.
    pub p_c: f64,
    /// Polynomial-mutation distribution index `eta_m > 0`.
    pub eta_m: f64,
    /// Per-variable mutation probability in `[0, 1]`; `None` means `1/n_var`.
    pub p_m: Option<f64>,
    /// Probability that a child is mutated at all (its variables then each
    /// with `p_m`), in `[0, 1]`: 1 in Deb's code, 0.9 in pymoo's `PM`.
    pub p_mutate_child: f64,
    /// Drop offspring that repeat a member of the population or another
    /// offspring and mate again for the missing ones (pymoo's default,
    /// see [`crate::operators::make_offspring`]).
    pub eliminate_duplicates: bool,
    /// How a tournament between two feasible, mutually non-dominated
    /// parents is decided (see [`TournamentRule`]).
    pub tournament: TournamentRule,
    /// Break ties in crowding distance at random when the last front is
    /// cut (pymoo), instead of by index.
    pub random_ties: bool,
}

impl Default for Nsga2Config {
    fn default() -> Self {
        Nsga2Config {
            pop_size: 100,
            seed: 1,
            eta_c: 15.0,
            p_c: 0.9,
            eta_m: 20.0,
            p_m: None,
            p_mutate_child: 0.9,
            eliminate_duplicates: true,
            tournament: TournamentRule::DominanceThenCrowding,
            random_ties: true,
        }
    }
}

impl Nsga2Config {
    /// Checks every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), OptimError> {
        check_variation(self.pop_size, self.eta_c, self.p_c, self.eta_m, self.p_m)?;
        if !(0.0..=1.0).contains(&self.p_mutate_child) {
            return Err(OptimError::InvalidConfig {
                field: "p_mutate_child",
                value: self.p_mutate_child.to_string(),
                allowed: "a probability in [0, 1]",
            });
        }
        Ok(())
    }

    /// The mutation probability for a problem with `n_var` variables.
    pub fn mutation_probability(&self, n_var: usize) -> f64 {
        per_variable_mutation(self.p_m, n_var)
    }
}

/// The per-variable mutation probability: `p_m`, or `1/n_var` when unset
/// (Deb et al. 2002, Section V).
pub(crate) fn per_variable_mutation(p_m: Option<f64>, n_var: usize) -> f64 {
    p_m.unwrap_or(1.0 / n_var.max(1) as f64)
}

/// Checks the settings NSGA-II and NSGA-III share (population, SBX and
/// polynomial mutation); the error names the first bad field.
pub(crate) fn check_variation(
    pop_size: usize,
    eta_c: f64,
    p_c: f64,
    eta_m: f64,
    p_m: Option<f64>,
) -> Result<(), OptimError> {
    let bad = |field, value: String, allowed| {
        Err(OptimError::InvalidConfig {
            field,
            value,
            allowed,
        })
    };
    if pop_size < 4 {
        return bad("pop_size", pop_size.to_string(), "at least 4");
    }
    if !(eta_c.is_finite() && eta_c > 0.0) {
        return bad("eta_c", eta_c.to_string(), "a finite number > 0");
    }
    if !(eta_m.is_finite() && eta_m > 0.0) {
        return bad("eta_m", eta_m.to_string(), "a finite number > 0");
    }
    if !(0.0..=1.0).contains(&p_c) {
        return bad("p_c", p_c.to_string(), "a probability in [0, 1]");
    }
    if let Some(p_m) = p_m {
        if !(0.0..=1.0).contains(&p_m) {
            return bad(
                "p_m",
                p_m.to_string(),
                "a probability in [0, 1] (or unset for 1/n_var)",
            );
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_bad_fields_are_named() {
        assert!(Nsga2Config::default().validate().is_ok());
        let cases = [
            (
                Nsga2Config {
                    pop_size: 3,
                    ..Default::default()
                },
                "pop_size",
            ),
            (
                Nsga2Config {
                    eta_c: 0.0,
                    ..Default::default()
                },
                "eta_c",
            ),
            (
                Nsga2Config {
                    eta_m: f64::NAN,
                    ..Default::default()
                },
                "eta_m",
            ),
            (
                Nsga2Config {
                    p_c: 1.5,
                    ..Default::default()
                },
                "p_c",
            ),
            (
                Nsga2Config {
                    p_m: Some(-0.1),
                    ..Default::default()
                },
                "p_m",
            ),
        ];
        for (config, field) in cases {
            let err = config.validate().unwrap_err();
            assert!(err.to_string().contains(field), "{err}");
        }
        assert!(Nsga2Config {
            pop_size: 5,
            ..Default::default()
        }
        .validate()
        .is_ok());
        assert_eq!(Nsga2Config::default().mutation_probability(4), 0.25);
    }

    #[test]
    fn partial_toml_like_json_uses_defaults() {
        let c: Nsga2Config = serde_json::from_str(r#"{"pop_size": 40, "p_m": 0.1}"#).unwrap();
        assert_eq!(c.pop_size, 40);
        assert_eq!(c.p_m, Some(0.1));
        assert_eq!(c.eta_c, 15.0);
        assert!(serde_json::from_str::<Nsga2Config>(r#"{"popsize": 40}"#).is_err());
    }
}
