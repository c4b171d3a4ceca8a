//! Budget estimates before work: how many truck runs a long computation
//! will simulate, how many seconds of driving they cover and how much
//! memory the prepared roads take, from its options alone, and the
//! documented limits past which a front end asks the user to confirm
//! (`--yes` on the command line, `yes=True` in Python).
//!
//! The driving limit is about twenty times the paper's whole study
//! (population 400 x 30 generations, two 50 s runs each: 1.2e6 s), tens of
//! minutes to hours on a laptop; a request beyond it is more often a typo
//! (a count of 10000 for 10, a duration in ms) than a plan. The memory
//! limit keeps the drive tables of the roads held together (one per road
//! and load case, [`DRIVE_TABLE_BYTES`] each) within an ordinary machine.

/// Most seconds of simulated driving a computation starts without
/// confirmation.
pub const MAX_SIMULATED_S: f64 = 2.5e7;

/// Most bytes of drive tables a computation starts without confirmation.
pub const MAX_MEMORY_BYTES: f64 = 4e9;

/// Memory of one prepared road and load case of the optimiser's 50 s runs
/// (the drive table of `sim::side_by_side`: the road's excitation at every
/// RK4 stage of the run), in bytes.
pub const DRIVE_TABLE_BYTES: f64 = 8e6;

/// Seconds of one of the paper's runs (empty or loaded).
pub const PAPER_RUN_S: f64 = 50.0;

/// Key points of the held-out validation (R, E, O, A, B besides C).
pub const HOLDOUT_KEY_POINTS: f64 = 5.0;

/// What a computation is about to do.
#[derive(Clone, Debug, PartialEq)]
pub struct Estimate {
    /// What is run (`sweep`, `the held-out validation`, ...).
    pub what: &'static str,
    /// Truck runs (each one simulation of one load case on one road).
    pub runs: f64,
    /// Seconds of driving they simulate.
    pub simulated_s: f64,
    /// Bytes of prepared roads held at once (0 where they are made one at
    /// a time).
    pub memory_bytes: f64,
}

impl Estimate {
    /// `runs` runs of `seconds_each` s, no roads held together.
    pub fn runs(what: &'static str, runs: f64, seconds_each: f64) -> Estimate {
        Estimate {
            what,
            runs,
            simulated_s: runs * seconds_each,
            memory_bytes: 0.0,
        }
    }

    /// The same with `roads` drive tables held at once.
    pub fn holding(self, roads: f64) -> Estimate {
        Estimate {
            memory_bytes: roads * DRIVE_TABLE_BYTES,
            ..self
        }
    }

    /// The sum of two stages' estimates (`what` of the first; the memory of
    /// the larger, as the stages run one after the other).
    pub fn and(self, other: &Estimate) -> Estimate {
        Estimate {
            what: self.what,
            runs: self.runs + other.runs,
            simulated_s: self.simulated_s + other.simulated_s,
            memory_bytes: self.memory_bytes.max(other.memory_bytes),
        }
    }

    /// One line: `sweep: about 192 truck runs, 1.152e4 s of simulated
    /// driving[, 320 MB of drive tables]`.
    pub fn line(&self) -> String {
        let memory = if self.memory_bytes > 0.0 {
            format!(", {:.0} MB of drive tables", self.memory_bytes / 1e6)
        } else {
            String::new()
        };
        format!(
            "{}: about {} truck runs, {:.3e} s of simulated driving{memory}",
            self.what,
            self.runs.round(),
            self.simulated_s
        )
    }

    /// `None` within [`MAX_SIMULATED_S`] and [`MAX_MEMORY_BYTES`], else
    /// what passes the limit, for the front end's message.
    pub fn beyond_limits(&self) -> Option<String> {
        let driving_ok = self.simulated_s.is_finite() && self.simulated_s <= MAX_SIMULATED_S;
        let memory_ok = self.memory_bytes.is_finite() && self.memory_bytes <= MAX_MEMORY_BYTES;
        match (driving_ok, memory_ok) {
            (true, true) => None,
            (false, _) => Some(format!(
                "{}, more than the limit of {MAX_SIMULATED_S:.1e} s (twenty times the paper's \
                 study)",
                self.line()
            )),
            (true, false) => Some(format!(
                "{}, more than the limit of {:.0} MB",
                self.line(),
                MAX_MEMORY_BYTES / 1e6
            )),
        }
    }
}

/// An optimisation of `pop` x `gens` designs, each run on `training_runs`
/// scenario runs of [`PAPER_RUN_S`] (the paper's: 2, empty and loaded, on
/// one road); the training roads' drive tables are held together.
pub fn optimisation(pop: usize, gens: usize, training_runs: usize) -> Estimate {
    let runs = pop as f64 * gens as f64 * training_runs as f64;
    Estimate::runs("the optimisation", runs, PAPER_RUN_S).holding(training_runs as f64)
}

/// `study --control`: the passive, semi-active and active optimisations
/// of `pop` x `gens` designs on `training_runs` scenario runs each (the
/// same training set), and the three O's compared on `holdout_roads`
/// held-out roads (the paper's two runs on each).
pub fn control_study(
    pop: usize,
    gens: usize,
    training_runs: usize,
    holdout_roads: usize,
) -> Estimate {
    let one = optimisation(pop, gens, training_runs);
    let runs = 3.0 * one.runs + 3.0 * 2.0 * holdout_roads as f64;
    Estimate {
        what: "the controlled study",
        runs,
        simulated_s: runs * PAPER_RUN_S,
        memory_bytes: one.memory_bytes,
    }
}

/// The held-out validation on `roads` roads of the five key points and
/// `front` re-run front designs: each runs the paper's two load cases on
/// every road; the roads are run a batch of `threads` at a time, so only
/// that batch's drive tables are held together.
pub fn holdout(roads: usize, front: usize, threads: usize) -> Estimate {
    let runs = (HOLDOUT_KEY_POINTS + front as f64) * 2.0 * roads as f64;
    let held = roads.min(threads.max(1));
    Estimate::runs("the held-out validation", runs, PAPER_RUN_S).holding(2.0 * held as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_paper_study_is_within_the_limits_and_twenty_one_times_it_is_not() {
        let paper = optimisation(400, 30, 2).and(&holdout(20, 20, 2));
        assert_eq!(paper.runs, 400.0 * 30.0 * 2.0 + 25.0 * 2.0 * 20.0);
        assert!(paper.beyond_limits().is_none(), "{}", paper.line());
        let big = optimisation(400, 30 * 21, 2);
        assert!(big.beyond_limits().unwrap().contains("2.5e7 s"));
        // 10 000 held-out roads streamed two at a time: within both
        // limits; with a thousand front designs, beyond the driving one.
        let h = holdout(10_000, 20, 2);
        assert_eq!(h.simulated_s, 25.0 * 2.0 * 1e4 * 50.0);
        assert_eq!(h.memory_bytes, 4.0 * DRIVE_TABLE_BYTES);
        assert!(h.beyond_limits().is_none(), "{}", h.line());
        let big = holdout(10_000, 1000, 2);
        assert!(
            big.beyond_limits().unwrap().contains("2.5e7 s"),
            "{}",
            big.line()
        );
    }
}
