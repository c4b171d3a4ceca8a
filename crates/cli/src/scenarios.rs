//! The option groups of the scenarios a design runs, shared by `optimize`,
//! `evaluate` and `eval-batch`: the road or roads and the cabin objective
//! ([`ScenarioArgs`]), how the objectives are aggregated and what margin
//! the stroke band keeps ([`SpecArgs`]), and the held-out roads
//! ([`HoldoutArgs`], also `study`'s). The rules behind them (the default
//! margin, its range, the seed lists) are the library's.

use crate::options::CabinChoice;
use haulride::error::{Error, Result};
use haulride::input::seeds::SeedList;
use haulride::tuning::TuningScenario;
use haulride::tuning::{Aggregate, CabinObjective, ScenarioSet, ScenarioSpec, TuningStudy};
use std::path::PathBuf;
use std::str::FromStr;

/// `--aggregate` as typed: `mean`, `cvar:ALPHA` or `worst`.
#[derive(Clone, Copy, Debug)]
pub struct AggregateArg(pub Aggregate);

impl FromStr for AggregateArg {
    type Err = String;

    fn from_str(s: &str) -> std::result::Result<Self, String> {
        let t = s.trim().to_ascii_lowercase();
        let agg = match t.as_str() {
            "mean" => Aggregate::Mean,
            "worst" | "max" => Aggregate::Worst,
            _ => match t.strip_prefix("cvar:") {
                Some(a) => {
                    let alpha: f64 = a.parse().map_err(|_| {
                        format!("`{s}`: the CVaR level must be a number, as cvar:0.9")
                    })?;
                    let agg = Aggregate::Cvar(alpha);
                    agg.validate().map_err(|e| e.to_string())?;
                    agg
                }
                None => {
                    return Err(format!(
                        "`{s}`: must be mean, cvar:ALPHA (0 <= ALPHA < 1; cvar:0.9 is the mean \
                         of the worst 10 %) or worst"
                    ))
                }
            },
        };
        Ok(AggregateArg(agg))
    }
}

/// `--road-seed`, `--road-seeds`, `--scenarios`, `--cabin-objective`: the
/// scenarios every design runs.
#[derive(clap::Args, Clone, Debug)]
pub struct ScenarioArgs {
    /// Seed of the one road realisation shared by every design (default 1).
    #[arg(long, conflicts_with_all = ["road_seeds", "scenarios"])]
    pub road_seed: Option<u64>,
    /// Roads, every design evaluated on each: a count N (seeds 1-N), a
    /// range A-B or a list 1,5,9 (default: the one road of --road-seed).
    #[arg(long, value_name = "SEEDS", conflicts_with = "scenarios")]
    pub road_seeds: Option<String>,
    /// Scenario file (TOML, see docs/scenarios.md): seeds x road levels x
    /// loads x speeds, duration, manoeuvres.
    #[arg(long, value_name = "FILE.toml")]
    pub scenarios: Option<PathBuf>,
    /// Objective 1: `unweighted` RMS cabin acceleration at the cabin CG (the
    /// paper's, the default), `weighted`: ISO 2631-1 Wk a_w at the driver
    /// seat, `a_v`: the ISO 2631-1 three-axis vector sum at the driver
    /// seat (Wd, Wd, Wk; k = 1.4, 1.4, 1), or `seat-aw`: ISO 2631-1 Wk a_w
    /// at the pan of the truck's suspended seat (its `[seat]`).
    #[arg(long, value_enum)]
    pub cabin_objective: Option<CabinChoice>,
}

impl ScenarioArgs {
    /// The cabin objective (default: the paper's).
    pub fn cabin(&self) -> CabinObjective {
        self.cabin_objective
            .unwrap_or(CabinChoice::Unweighted)
            .into()
    }

    /// The paper's scenario on the one road of `--road-seed`, with the
    /// cabin objective.
    pub fn base(&self) -> TuningScenario {
        TuningScenario {
            road_seed: self.road_seed.unwrap_or(1),
            cabin_objective: self.cabin(),
            ..TuningScenario::default()
        }
    }

    /// The set of `--road-seeds` or `--scenarios` on `base`, if one was
    /// given (`None`: the one road of `base`).
    pub fn set(&self, base: &TuningScenario) -> Result<Option<ScenarioSet>> {
        Ok(match (&self.road_seeds, &self.scenarios) {
            (Some(s), _) => Some(ScenarioSet::from_tuning(
                base,
                SeedList::parse(s, "command line", "--road-seeds")?,
            )),
            (None, Some(p)) => {
                let set = ScenarioSet::from_file(p)?;
                // The file owns the objective; one asked for beside it must
                // agree, not be silently dropped.
                if let Some(c) = self.cabin_objective.map(CabinObjective::from) {
                    if c != set.cabin_objective {
                        return Err(Error::invalid(
                            "command line",
                            "--cabin-objective",
                            c.name(),
                            format!(
                                "contradicts the scenario file {}, whose cabin_objective is {} \
                                 (the paper's unweighted when the key is absent): put \
                                 cabin_objective = \"{}\" in the file",
                                p.display(),
                                set.cabin_objective.name(),
                                c.name()
                            ),
                        ));
                    }
                }
                Some(set)
            }
            (None, None) => None,
        })
    }

    /// The set of these options: `--road-seeds`, `--scenarios` or the one
    /// road of `--road-seed`.
    pub fn set_or_single(&self) -> Result<ScenarioSet> {
        let base = self.base();
        match self.set(&base)? {
            Some(set) => Ok(set),
            None => Ok(ScenarioSet::from_tuning(
                &base,
                SeedList::single(base.road_seed),
            )),
        }
    }

    /// The scenario file given, as an input of a run.
    pub fn inputs(&self) -> Vec<haulride_io::Input<'_>> {
        self.scenarios
            .iter()
            .map(|p| haulride_io::Input::new("--scenarios", p))
            .collect()
    }

    /// The first of the set options given (`--road-seeds`, `--scenarios`),
    /// with its value as given.
    pub fn first_given(&self) -> Option<(&'static str, String)> {
        if let Some(s) = &self.road_seeds {
            return Some(("--road-seeds", s.clone()));
        }
        self.scenarios
            .as_ref()
            .map(|p| ("--scenarios", p.display().to_string()))
    }
}

/// `--aggregate`, `--stroke-margin-mm`: how a set's scenarios are
/// combined.
#[derive(clap::Args, Clone, Debug)]
pub struct SpecArgs {
    /// How each objective is aggregated over the scenarios: mean, cvar:0.9
    /// (the mean of the worst 10 %) or worst (default mean).
    #[arg(long, value_name = "mean|cvar:A|worst")]
    pub aggregate: Option<AggregateArg>,
    /// Safety margin inside the stroke band at both ends (mm), held on every
    /// scenario (default 0 for one road, 3 for several; docs/scenarios.md).
    #[arg(long, value_name = "MM")]
    pub stroke_margin_mm: Option<f64>,
}

impl SpecArgs {
    /// The margin, checked, if one was given.
    pub fn margin(&self) -> Result<Option<f64>> {
        if let Some(m) = self.stroke_margin_mm {
            ScenarioSpec::check_margin_mm(m, "command line", "--stroke-margin-mm")?;
        }
        Ok(self.stroke_margin_mm)
    }

    /// `set` treated as these options say (the margin by default the set's,
    /// [`ScenarioSpec::default_margin_mm`]), with or without racing.
    pub fn spec(&self, set: ScenarioSet, racing: bool) -> Result<ScenarioSpec> {
        Ok(ScenarioSpec::new(
            set,
            self.aggregate.map_or(Aggregate::Mean, |a| a.0),
            self.margin()?,
            racing,
        ))
    }

    /// The first of these options given, with its value as given.
    pub fn first_given(&self) -> Option<(&'static str, String)> {
        if let Some(a) = &self.aggregate {
            return Some(("--aggregate", a.0.label()));
        }
        self.stroke_margin_mm
            .map(|m| ("--stroke-margin-mm", m.to_string()))
    }
}

/// `--holdout-seeds`: the roads of the held-out check.
#[derive(clap::Args, Clone, Debug)]
pub struct HoldoutArgs {
    /// Held-out roads for the validation after the optimisation (a count N,
    /// a range A-B or a list 1,5,9; default 20 seeds from 1001, none a
    /// training seed).
    #[arg(long, value_name = "SEEDS")]
    pub holdout_seeds: Option<String>,
    /// Front designs re-run on the held-out roads besides the key points,
    /// spread evenly along the cabin objective, so the report's explorer
    /// shows robustness across the front (default 20; 0 for none).
    #[arg(long, value_name = "N")]
    pub holdout_front: Option<usize>,
}

impl HoldoutArgs {
    /// The held-out seeds, if given.
    pub fn seeds(&self) -> Result<Option<SeedList>> {
        self.holdout_seeds
            .as_deref()
            .map(|s| SeedList::parse(s, "command line", "--holdout-seeds"))
            .transpose()
    }

    /// Checks the held-out validation's size before any work: each of the
    /// five key points and the re-run front designs runs the paper's two
    /// 50 s load cases on every road ([`haulride::budget::holdout`]).
    pub fn check_budget(&self, yes: bool, quiet: bool) -> crate::error::Result<()> {
        let Some(seeds) = self.seeds()? else {
            return Ok(());
        };
        crate::budget::check(
            &haulride::budget::holdout(
                seeds.to_vec().len(),
                self.holdout_front
                    .unwrap_or(haulride::tuning::DEFAULT_HOLDOUT_FRONT),
                rayon::current_num_threads(),
            ),
            "--holdout-seeds",
            self.holdout_seeds.as_deref().unwrap_or(""),
            yes,
            quiet,
        )
    }
}

/// The training set of `optimize`, if one was asked for (`None`: the
/// paper's single-road problem on the one road, unless a margin asks for
/// the multi-scenario treatment of that road).
pub fn training_spec(
    scenarios: &ScenarioArgs,
    spec: &SpecArgs,
    no_racing: bool,
) -> Result<Option<ScenarioSpec>> {
    let base = scenarios.base();
    let set = scenarios.set(&base)?;
    let scenarios_in_set = set.as_ref().map_or(1, |s| s.len());
    let margin = spec
        .margin()?
        .unwrap_or(ScenarioSpec::default_margin_mm(scenarios_in_set));
    let set = match set {
        Some(s) => s,
        None if margin > 0.0 => ScenarioSet::from_tuning(&base, SeedList::single(base.road_seed)),
        None => {
            // One road: nothing to aggregate or race; the options would
            // be silently without effect.
            let why = "applies only to several scenarios: give --road-seeds or --scenarios";
            if let Some(a) = &spec.aggregate {
                return Err(Error::invalid(
                    "command line",
                    "--aggregate",
                    a.0.label(),
                    why,
                ));
            }
            if no_racing {
                return Err(Error::invalid("command line", "--no-racing", "given", why));
            }
            return Ok(None);
        }
    };
    Ok(Some(ScenarioSpec::new(
        set,
        spec.aggregate.map_or(Aggregate::Mean, |a| a.0),
        Some(margin),
        !no_racing,
    )))
}

/// Prints the training set and the held-out roads of a study (stderr).
pub fn print_training(study: &TuningStudy) {
    let spec = study.training_spec();
    if study.given_spec().is_some() {
        errln!(
            "training on {}; objectives aggregated by {}, stroke margin {} mm on every scenario, racing {}",
            spec.set.describe(),
            spec.aggregate.label(),
            spec.stroke_margin_mm,
            if spec.racing { "on" } else { "off" }
        );
    }
    errln!(
        "held-out validation afterwards on {} roads (seeds {})",
        study.holdout_seeds.len(),
        study.holdout_seeds.text()
    );
    if let Some(c) = study.control() {
        let t = &c.tuning;
        errln!(
            "{} struts: {} variables (8 strut values, {} of the controller); tyre lift-off per \
             training road at most that of {}{}{}",
            t.kind.name(),
            8 + t.kind.variables().len(),
            t.kind.variables().len(),
            t.liftoff_reference_source,
            t.max_power_kw
                .map(|p| format!("; mean pump power at most {p} kW"))
                .unwrap_or_default(),
            if t.power_objective {
                "; mean pump power a fourth objective"
            } else {
                ""
            }
        );
    }
}
