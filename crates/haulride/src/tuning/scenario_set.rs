//! Scenario sets: the product of road realisations (seeds), road levels and
//! run groups (load, speed, duration) every design of a robust optimisation
//! is evaluated on, built from a seed list or from a strictly parsed TOML
//! file (`docs/scenarios.md`).
//!
//! One *scenario* is one road (seed and level) with one group of runs whose
//! objectives are combined as the paper combines its two runs (docs/model.md
//! Section 8): the paper's own optimisation is the set of one seed, one level
//! and one group (empty at 30 km/h and loaded at 20 km/h). Every design sees
//! the same scenarios (common random numbers).

use super::scenario::{CabinObjective, RunCase, TuningScenario};
use crate::error::{Error, Result};
use crate::input::load::LoadCase;
use crate::input::manoeuvre::Manoeuvres;
use crate::input::seeds::SeedList;
use crate::road::Iso8608Class;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Number of held-out roads when none are given.
pub const DEFAULT_HOLDOUT_COUNT: usize = 20;
/// First seed of the default held-out roads (seeds already used for
/// training are skipped).
pub const HOLDOUT_FIRST_SEED: u64 = 1001;
/// Most scenarios one set may hold.
pub const MAX_SCENARIOS: usize = 10_000;

/// `n` (at least 1) held-out seeds from [`HOLDOUT_FIRST_SEED`] upwards,
/// skipping the training seeds.
pub fn default_holdout_seeds(training: &[u64], n: usize) -> SeedList {
    let seeds = (HOLDOUT_FIRST_SEED..)
        .filter(|s| !training.contains(s))
        .take(n.clamp(1, crate::input::seeds::MAX_SEEDS))
        .collect();
    SeedList::new(seeds, "held-out roads", "seeds").expect("distinct seeds, as many as asked")
}

/// Checks that no held-out seed is a training seed.
pub fn check_disjoint(training: &SeedList, holdout: &SeedList, key: &str) -> Result<()> {
    match holdout.iter().find(|s| training.contains(s)) {
        Some(s) => Err(Error::invalid(
            "command line",
            key,
            s,
            format!(
                "held-out seeds must differ from the training seeds ({})",
                training.text()
            ),
        )),
        None => Ok(()),
    }
}

/// Where one scenario of a set comes from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ScenarioLabel {
    /// Road seed.
    pub seed: u64,
    /// Road level `G_d(n0)` (m^3).
    pub gd0_m3: f64,
    /// Index of the run group.
    pub group: usize,
}

/// The scenarios of an optimisation: every seed x every road level x
/// every run group, in that nesting order (seeds outermost), which is the
/// fixed order in which a design meets them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ScenarioSet {
    /// Road seeds.
    pub seeds: SeedList,
    /// Road levels `G_d(n0)` (m^3).
    pub road_levels_m3: Vec<f64>,
    /// Run groups; the runs of one group are combined into one value per
    /// objective as the paper combines its two runs.
    pub groups: Vec<Vec<RunCase>>,
    /// Manoeuvres of every run.
    pub manoeuvres: Manoeuvres,
    /// Integration step (s).
    pub dt_s: f64,
    /// What objective 1 measures.
    pub cabin_objective: CabinObjective,
}

impl ScenarioLabel {
    /// Where the scenario is, in words (for messages): `road seed 3`, with
    /// the road level and run group where `set` has several.
    pub fn describe(&self, set: &ScenarioSet) -> String {
        let mut s = format!("road seed {}", self.seed);
        if set.road_levels_m3.len() > 1 {
            s.push_str(&format!(", G_d(n0) {:.0}e-6 m^3", self.gd0_m3 * 1e6));
        }
        if set.groups.len() > 1 {
            s.push_str(&format!(", run group {}", self.group));
        }
        s
    }
}

impl ScenarioSet {
    /// `base`'s road level, runs, manoeuvres, step and cabin objective on
    /// each of `seeds`.
    pub fn from_tuning(base: &TuningScenario, seeds: SeedList) -> ScenarioSet {
        ScenarioSet {
            seeds,
            road_levels_m3: vec![base.gd0_m3],
            groups: vec![base.cases.clone()],
            manoeuvres: base.manoeuvres,
            dt_s: base.dt_s,
            cabin_objective: base.cabin_objective,
        }
    }

    /// The paper's scenario on each of `seeds`.
    pub fn paper(seeds: SeedList) -> ScenarioSet {
        ScenarioSet::from_tuning(&TuningScenario::default(), seeds)
    }

    /// The same scenarios on other roads (for held-out validation).
    pub fn with_seeds(&self, seeds: SeedList) -> ScenarioSet {
        ScenarioSet {
            seeds,
            ..self.clone()
        }
    }

    /// Number of scenarios.
    pub fn len(&self) -> usize {
        self.seeds.len() * self.road_levels_m3.len() * self.groups.len()
    }

    /// True when the set holds no scenario.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The scenarios in their fixed order.
    pub fn scenarios(&self) -> Vec<TuningScenario> {
        self.labels()
            .into_iter()
            .map(|l| TuningScenario {
                cabin_objective: self.cabin_objective,
                cases: self.groups[l.group].clone(),
                gd0_m3: l.gd0_m3,
                road_seed: l.seed,
                manoeuvres: self.manoeuvres,
                dt_s: self.dt_s,
            })
            .collect()
    }

    /// Seed, level and group of each scenario, in the fixed order.
    pub fn labels(&self) -> Vec<ScenarioLabel> {
        let mut out = Vec::with_capacity(self.len());
        for &seed in &self.seeds {
            for &gd0_m3 in &self.road_levels_m3 {
                for group in 0..self.groups.len() {
                    out.push(ScenarioLabel {
                        seed,
                        gd0_m3,
                        group,
                    });
                }
            }
        }
        out
    }

    /// Checks the set (`source` names it in errors): at least one level
    /// and group, every value in range (the seeds are a [`SeedList`],
    /// checked when it was made).
    pub fn validate(&self, source: &str) -> Result<()> {
        if self.road_levels_m3.is_empty() {
            return Err(Error::invalid(
                source,
                "road",
                "[]",
                "must name at least one road level",
            ));
        }
        for (i, &g) in self.road_levels_m3.iter().enumerate() {
            if self.road_levels_m3[..i].contains(&g) {
                return Err(Error::invalid(
                    source,
                    "road",
                    g,
                    "each road level may appear only once (a repeated level repeats the same roads \
                     and weighs them twice)",
                ));
            }
            if !(g.is_finite() && g > 0.0 && g <= 0.1) {
                return Err(Error::invalid(
                    source,
                    "road",
                    g,
                    "G_d(n0) must be greater than 0 and at most 0.1 m^3 (class H is 0.0164)",
                ));
            }
        }
        if self.groups.is_empty() || self.groups.iter().any(|g| g.is_empty()) {
            return Err(Error::invalid(
                source,
                "runs",
                "[]",
                "every scenario needs at least one run",
            ));
        }
        for case in self.groups.iter().flatten() {
            if !(case.speed_kmh.is_finite() && case.speed_kmh > 0.0 && case.speed_kmh <= 100.0) {
                return Err(Error::invalid(
                    source,
                    "speed_kmh",
                    case.speed_kmh,
                    "must be greater than 0 and at most 100 km/h",
                ));
            }
            if !(case.duration_s.is_finite() && case.duration_s >= 1.0 && case.duration_s <= 3600.0)
            {
                return Err(Error::invalid(
                    source,
                    "duration_s",
                    case.duration_s,
                    "must be from 1 to 3600 s",
                ));
            }
            if let LoadCase::Payload(kg) = case.load {
                if !(kg.is_finite() && (0.0..=1.0e6).contains(&kg)) {
                    return Err(Error::invalid(
                        source,
                        "load",
                        kg / 1000.0,
                        "a payload must be from 0 to 1000 t",
                    ));
                }
            }
        }
        let (lo, hi) = (crate::sim::MIN_DT, crate::sim::MAX_DT);
        if !(self.dt_s.is_finite() && (lo..=hi).contains(&self.dt_s)) {
            return Err(Error::invalid(
                source,
                "dt_s",
                self.dt_s,
                format!("must be from {lo} to {hi} s"),
            ));
        }
        for (i, g) in self.groups.iter().enumerate() {
            if self.groups[..i].contains(g) {
                return Err(Error::invalid(
                    source,
                    "runs",
                    format!("{} km/h", g[0].speed_kmh),
                    "each load and speed may appear only once (a repeated pair repeats the same \
                     scenarios and weighs them twice)",
                ));
            }
        }
        if self.len() > MAX_SCENARIOS {
            return Err(Error::invalid(
                source,
                "scenarios",
                self.len(),
                "seeds x road levels x run groups must be at most 10000",
            ));
        }
        Ok(())
    }

    /// One line for reports: `8 roads (seeds 1-8) x 1 level x 1 group
    /// (empty 30 km/h + loaded 20 km/h, 50 s each)`.
    pub fn describe(&self) -> String {
        let levels: Vec<String> = self
            .road_levels_m3
            .iter()
            .map(|g| format!("{:.0}e-6 m^3", g * 1e6))
            .collect();
        let groups: Vec<String> = self
            .groups
            .iter()
            .map(|g| {
                g.iter()
                    .map(|c| format!("{} {:.0} km/h {:.0} s", c.load, c.speed_kmh, c.duration_s))
                    .collect::<Vec<_>>()
                    .join(" + ")
            })
            .collect();
        format!(
            "{} scenarios: {} road{} (seeds {}) x G_d(n0) {} x runs [{}]; manoeuvres {}",
            self.len(),
            self.seeds.len(),
            if self.seeds.len() == 1 { "" } else { "s" },
            self.seeds.text(),
            levels.join(", "),
            groups.join("; "),
            self.manoeuvres.label()
        )
    }

    /// Reads a scenario file (TOML, `docs/scenarios.md`).
    pub fn from_file(path: &Path) -> Result<ScenarioSet> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        ScenarioSet::from_toml_str(&text, &path.display().to_string())
    }

    /// Parses a scenario file's text strictly: unknown keys, wrong types and
    /// out-of-range values are errors naming `file`, the key and the allowed
    /// range.
    pub fn from_toml_str(text: &str, file: &str) -> Result<ScenarioSet> {
        let raw: RawSet = toml::from_str(text).map_err(|e| Error::Parse {
            file: file.to_string(),
            message: e.to_string(),
        })?;
        raw.resolve(file)
    }
}

/// A number or a string in a TOML file.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum NumOrText {
    Int(i64),
    Float(f64),
    Text(String),
}

/// The seeds key: a count, a text (`"1-8"`, `"1,5,9"`) or an array.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum RawSeeds {
    Count(i64),
    Text(String),
    List(Vec<i64>),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRun {
    load: NumOrText,
    speed_kmh: f64,
    duration_s: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSet {
    seeds: RawSeeds,
    road: Option<Vec<NumOrText>>,
    duration_s: Option<f64>,
    manoeuvres: Option<String>,
    dt_s: Option<f64>,
    cabin_objective: Option<String>,
    runs: Option<Vec<RawRun>>,
    loads: Option<Vec<NumOrText>>,
    speeds_kmh: Option<Vec<f64>>,
}

fn load_of(v: &NumOrText, file: &str) -> Result<LoadCase> {
    let allowed = "must be \"empty\", \"loaded\" or a payload in tonnes from 0 to 1000";
    match v {
        NumOrText::Text(t) => t
            .parse::<LoadCase>()
            .map_err(|_| Error::invalid(file, "load", t, allowed)),
        NumOrText::Int(i) => i
            .to_string()
            .parse::<LoadCase>()
            .map_err(|_| Error::invalid(file, "load", i, allowed)),
        NumOrText::Float(f) => f
            .to_string()
            .parse::<LoadCase>()
            .map_err(|_| Error::invalid(file, "load", f, allowed)),
    }
}

fn level_of(v: &NumOrText, file: &str) -> Result<f64> {
    match v {
        NumOrText::Text(t) => t.parse::<Iso8608Class>().map(|c| c.gd0_m3()).map_err(|_| {
            Error::invalid(
                file,
                "road",
                t,
                "must be an ISO 8608 class letter A-H or G_d(n0) in m^3 (such as 2.0e-3)",
            )
        }),
        NumOrText::Int(i) => Ok(*i as f64),
        NumOrText::Float(f) => Ok(*f),
    }
}

impl RawSet {
    fn resolve(self, file: &str) -> Result<ScenarioSet> {
        let paper = TuningScenario::default();
        let seeds = match self.seeds {
            RawSeeds::Count(n) if n > 0 => SeedList::parse(&n.to_string(), file, "seeds")?,
            RawSeeds::Count(n) => {
                return Err(Error::invalid(
                    file,
                    "seeds",
                    n,
                    "a count must be at least 1",
                ))
            }
            RawSeeds::Text(t) => SeedList::parse(&t, file, "seeds")?,
            RawSeeds::List(l) => {
                let seeds = l
                    .iter()
                    .map(|&s| {
                        u64::try_from(s).map_err(|_| {
                            Error::invalid(file, "seeds", s, "seeds are whole numbers from 0")
                        })
                    })
                    .collect::<Result<Vec<u64>>>()?;
                SeedList::new(seeds, file, "seeds")?
            }
        };
        let road_levels_m3 = match &self.road {
            Some(levels) => levels
                .iter()
                .map(|v| level_of(v, file))
                .collect::<Result<Vec<f64>>>()?,
            None => vec![paper.gd0_m3],
        };
        let duration = self.duration_s.unwrap_or(paper.cases[0].duration_s);
        let groups: Vec<Vec<RunCase>> =
            match (&self.runs, &self.loads, &self.speeds_kmh) {
                (Some(_), Some(_), _) | (Some(_), _, Some(_)) => return Err(Error::invalid(
                    file,
                    "runs",
                    "runs with loads/speeds_kmh",
                    "give either [[runs]] (combined into one scenario) or loads and speeds_kmh \
                     (each pair its own scenario), not both",
                )),
                (Some(runs), None, None) => vec![runs
                    .iter()
                    .map(|r| {
                        Ok(RunCase {
                            load: load_of(&r.load, file)?,
                            speed_kmh: r.speed_kmh,
                            duration_s: r.duration_s.unwrap_or(duration),
                        })
                    })
                    .collect::<Result<Vec<_>>>()?],
                (None, Some(loads), Some(speeds)) => {
                    let loads = loads
                        .iter()
                        .map(|l| load_of(l, file))
                        .collect::<Result<Vec<_>>>()?;
                    let mut groups = vec![];
                    for load in loads {
                        for &speed_kmh in speeds {
                            groups.push(vec![RunCase {
                                load,
                                speed_kmh,
                                duration_s: duration,
                            }]);
                        }
                    }
                    groups
                }
                (None, Some(_), None) | (None, None, Some(_)) => {
                    return Err(Error::invalid(
                        file,
                        if self.loads.is_some() {
                            "speeds_kmh"
                        } else {
                            "loads"
                        },
                        "missing",
                        "loads and speeds_kmh go together (their product gives the scenarios)",
                    ))
                }
                (None, None, None) => vec![paper
                    .cases
                    .iter()
                    .map(|c| RunCase {
                        duration_s: duration,
                        ..*c
                    })
                    .collect()],
            };
        let manoeuvres = match &self.manoeuvres {
            Some(m) => m.parse::<Manoeuvres>().map_err(|_| {
                Error::invalid(
                    file,
                    "manoeuvres",
                    m,
                    "must be \"none\", \"standard\" or a comma list of start, brake, lane-change",
                )
            })?,
            None => paper.manoeuvres,
        };
        let cabin_objective = match &self.cabin_objective {
            Some(c) => c.parse::<CabinObjective>().map_err(|_| {
                Error::invalid(
                    file,
                    "cabin_objective",
                    c,
                    "must be \"unweighted\", \"weighted\", \"a_v\" or \"seat-aw\"",
                )
            })?,
            None => paper.cabin_objective,
        };
        let set = ScenarioSet {
            seeds,
            road_levels_m3,
            groups,
            manoeuvres,
            dt_s: self.dt_s.unwrap_or(paper.dt_s),
            cabin_objective,
        };
        set.validate(file)?;
        Ok(set)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn held_out_seeds_skip_the_training_seeds() {
        assert_eq!(
            default_holdout_seeds(&[1001, 1003], 3).to_vec(),
            vec![1002, 1004, 1005]
        );
        let list = |v: Vec<u64>| SeedList::new(v, "t", "seeds").unwrap();
        let e =
            check_disjoint(&list(vec![1, 2, 3]), &list(vec![5, 2]), "--holdout-seeds").unwrap_err();
        assert!(e.to_string().contains("training seeds (1-3)"), "{e}");
    }

    #[test]
    fn product_order_is_seeds_levels_groups() {
        let mut set = ScenarioSet::paper(SeedList::new(vec![3, 4], "t", "seeds").unwrap());
        set.road_levels_m3 = vec![1e-3, 2e-3];
        let l = set.labels();
        assert_eq!(l.len(), 4);
        assert_eq!((l[1].seed, l[1].gd0_m3), (3, 2e-3));
        assert_eq!(l[2].seed, 4);
        assert_eq!(set.scenarios()[3].road_seed, 4);
    }
}
