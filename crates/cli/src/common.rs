//! Options shared by several subcommands.

use crate::error::{CliError, Result};
use haulride::comfort::{ExposureSettings, Weighting};
use haulride::input::truck::TruckSpec;
use haulride_optim::runner::CampaignSettings;
use std::path::PathBuf;

/// A truck for an objective 1 taken at the seat pan (`--cabin-objective
/// seat-aw`) must have a `[seat]` section: the error names the truck file
/// (`label`), the missing section and the objective.
pub fn check_seat_objective(
    truck: &TruckSpec,
    label: &str,
    cabin: haulride::tuning::CabinObjective,
) -> Result<()> {
    if cabin.needs_seat() && truck.seat.is_none() {
        return Err(haulride::error::Error::invalid(
            label,
            "[seat]",
            "missing",
            format!(
                "--cabin-objective {} takes objective 1 at the seat pan: the truck file needs a \
                 [seat] section (the suspended seat, docs/wbv.md)",
                cabin.name()
            ),
        )
        .into());
    }
    Ok(())
}

/// `--truck`: the truck alone.
#[derive(clap::Args, Clone, Debug)]
pub struct TruckFileArgs {
    /// Truck description (TOML); default: the built-in CAT 775 preset.
    #[arg(long, value_name = "FILE")]
    pub truck: Option<PathBuf>,
}

impl TruckFileArgs {
    /// The truck of `--truck`, or the preset.
    pub fn read(&self) -> haulride::error::Result<TruckSpec> {
        match &self.truck {
            Some(p) => TruckSpec::from_file(p),
            None => Ok(TruckSpec::cat775()),
        }
    }

    /// The file given, as an input of a run.
    pub fn inputs(&self) -> Vec<haulride_io::Input<'_>> {
        self.truck
            .iter()
            .map(|p| haulride_io::Input::new("--truck", p))
            .collect()
    }

    /// Name for reports: the file or "CAT 775 preset".
    pub fn label(&self) -> String {
        match &self.truck {
            Some(p) => p.display().to_string(),
            None => "built-in CAT 775 preset".into(),
        }
    }
}

/// `truck` with the design file `p` applied: its strut values, with a
/// `control` block its controller (docs/control.md), checked together
/// (the semi-active valve's range holds the design's orifice), and with a
/// `seat` block its seat's setting.
pub fn with_design_file(
    truck: &TruckSpec,
    p: &std::path::Path,
) -> haulride::error::Result<TruckSpec> {
    haulride::input::design_file::DesignFile::apply_file(truck, p)
}

/// The name a design file goes by in a sweep or an advise table: its file
/// stem (`O` for `optimize-semi-active/O.json`), or, when that name is
/// already `taken` (by `R`, a study's `O` or another file), its folder and
/// stem (`optimize-semi-active/O`), else the whole path.
pub fn design_file_name(p: &std::path::Path, taken: &[String]) -> String {
    let stem = p
        .file_stem()
        .map_or("design".to_string(), |n| n.to_string_lossy().into_owned());
    if !taken.contains(&stem) {
        return stem;
    }
    let folder = p
        .parent()
        .and_then(|d| d.file_name())
        .map(|d| format!("{}/{stem}", d.to_string_lossy()));
    match folder {
        Some(f) if !taken.contains(&f) => f,
        _ => p.display().to_string(),
    }
}

/// `--truck` and `--design`: the truck with a design's struts.
#[derive(clap::Args, Clone, Debug)]
pub struct TruckArgs {
    #[command(flatten)]
    pub file: TruckFileArgs,
    /// Strut design (a JSON object with any of the eight strut parameters,
    /// the keys of the columns of pareto.csv, an optional `control` block:
    /// the struts' controller, docs/control.md, and an optional `seat`
    /// block: the seat's `f_n_hz` and `zeta`, docs/wbv.md).
    #[arg(long, value_name = "FILE.json")]
    pub design: Option<PathBuf>,
}

impl TruckArgs {
    /// The truck with the design applied.
    pub fn read(&self) -> haulride::error::Result<TruckSpec> {
        let truck = self.file.read()?;
        match &self.design {
            Some(p) => with_design_file(&truck, p),
            None => Ok(truck),
        }
    }

    /// Name for reports: the file or "CAT 775 preset".
    pub fn label(&self) -> String {
        self.file.label()
    }

    /// The files given, as inputs of a run.
    pub fn inputs(&self) -> Vec<haulride_io::Input<'_>> {
        let mut v = self.file.inputs();
        if let Some(p) = &self.design {
            v.push(haulride_io::Input::new("--design", p));
        }
        v
    }
}

/// `--pop`, `--gens`, `--seed`, `--algorithm`: the optimiser's budget.
#[derive(clap::Args, Clone, Debug)]
pub struct BudgetArgs {
    /// Population size (default 400, the paper's; 24 with `study --quick`,
    /// 100 for test problems).
    #[arg(long)]
    pub pop: Option<usize>,
    /// Generations, the initial population counted as the first (default
    /// 30; 4 with `study --quick`, 250 for test problems).
    #[arg(long)]
    pub gens: Option<usize>,
    /// Seed of the optimiser (default 1).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Optimiser: `nsga2` (the paper's) or `nsga3` (reference directions,
    /// for three objectives; default nsga2).
    #[arg(long)]
    pub algorithm: Option<String>,
}

impl BudgetArgs {
    /// The campaign settings with these options over the defaults
    /// `(pop, gens)`; the budget is checked before anything is allocated.
    pub fn settings(&self, defaults: (usize, usize)) -> Result<CampaignSettings> {
        let (pop, gens) = (
            self.pop.unwrap_or(defaults.0),
            self.gens.unwrap_or(defaults.1),
        );
        check_budget(pop, gens)?;
        Ok(CampaignSettings::with_algorithm(
            self.algorithm.as_deref().unwrap_or("nsga2"),
            pop,
            gens,
            self.seed.unwrap_or(1),
        )?)
    }

    /// Checks what was given of the budget (before anything is computed).
    pub fn check(&self) -> Result<()> {
        check_budget(self.pop.unwrap_or(0), self.gens.unwrap_or(0))
    }
}

/// Checks a positive finite command-line number.
pub fn positive(flag: &'static str, v: f64, max: f64, unit: &str) -> Result<f64> {
    if v.is_finite() && v > 0.0 && v <= max {
        Ok(v)
    } else {
        Err(CliError::usage(
            flag,
            v,
            format!("must be greater than 0 and at most {max} {unit}"),
        ))
    }
}

/// Prints pretty JSON on stdout through the fallible writer [`write_out`]
/// (the error type is the caller's).
pub fn print_json<T: serde::Serialize, E: From<serde_json::Error> + From<CliError>>(
    v: &T,
) -> std::result::Result<(), E> {
    let s = serde_json::to_string_pretty(v)?;
    write_out(format_args!("{s}\n"))?;
    Ok(())
}

/// Writes to standard output and flushes, returning an error instead of
/// panicking as `print!` does when the output cannot be written (a full
/// disk: `haulride params > /dev/full`). A closed pipe (`| head`) ends the
/// process quietly with exit code 0, as the default SIGPIPE disposition
/// does where the platform has one.
pub fn write_out(args: std::fmt::Arguments<'_>) -> Result<()> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_fmt(args).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(0),
        Err(e) => Err(CliError::Output(e)),
    }
}

/// Writes to standard error, ignoring failures: a diagnostic that cannot be
/// shown must not turn a run into a panic (`eprintln!` panics on a full
/// disk).
pub fn write_err(args: std::fmt::Arguments<'_>) {
    use std::io::Write;
    let _ = std::io::stderr().lock().write_fmt(args);
}

/// Road options: `--road-class`, `--gd0`, `--road-file`, `--seed`.
#[derive(clap::Args, Clone, Debug)]
pub struct RoadArgs {
    /// ISO 8608 road class A-H (geometric-mean G_d(n0) of the class).
    #[arg(long, value_name = "A-H", value_parser = crate::options::road_class,
          conflicts_with_all = ["gd0", "road_file"])]
    pub road_class: Option<haulride::road::Iso8608Class>,
    /// Road level G_d(n0) (m^3) at n0 = 0.1 cycles/m; default 2000e-6 (the paper's).
    #[arg(long, value_name = "M3", conflicts_with = "road_file")]
    pub gd0: Option<f64>,
    /// Measured road profile, CSV with header distance_m,left_m,right_m.
    #[arg(long, value_name = "CSV")]
    pub road_file: Option<PathBuf>,
    /// Seed of the road realisation.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

impl RoadArgs {
    /// The road source these options describe.
    pub fn source(&self) -> Result<haulride::road::source::RoadSource> {
        use haulride::road::source::RoadSource;
        if let Some(p) = &self.road_file {
            return Ok(RoadSource::File(p.clone()));
        }
        let gd0 = match (&self.road_class, self.gd0) {
            (Some(c), _) => c.gd0_m3(),
            (None, Some(g)) => positive("--gd0", g, 1.0, "m^3")?,
            (None, None) => haulride::sim::scenario::PAPER_GD0,
        };
        Ok(RoadSource::Generated {
            gd0_m3: gd0,
            seed: self.seed,
        })
    }
}

/// Whole-body vibration options: `--weighting`, `--exposure-h`.
#[derive(clap::Args, Clone, Debug)]
pub struct WbvArgs {
    /// ISO 2631-1 frequency weighting: wk (vertical), wd (horizontal), we
    /// (rotational), wf (motion sickness) or none (unweighted).
    #[arg(long, value_name = "wk|wd|we|wf|none", default_value = "wk")]
    pub weighting: Weighting,
    /// Daily exposure (h) for the health guidance caution zone and A(8).
    #[arg(long, value_name = "H", default_value_t = 8.0)]
    pub exposure_h: f64,
}

impl WbvArgs {
    /// The weighting and the exposure settings, with the axis factor `k`
    /// (ISO 2631-1, 7.2.3); the exposure is checked to lie in (0, 24] h.
    pub fn settings(&self, k_factor: f64) -> Result<(Weighting, ExposureSettings)> {
        let hours = positive("--exposure-h", self.exposure_h, 24.0, "h (one day)")?;
        Ok((
            self.weighting,
            ExposureSettings {
                daily_exposure_h: hours,
                k_factor,
                ..ExposureSettings::default()
            },
        ))
    }
}

/// Largest population `--pop` accepts.
pub const MAX_POPULATION: usize = 100_000;
/// Largest number of generations `--gens` accepts.
pub const MAX_GENERATIONS: usize = 100_000;
/// Largest budget (population x generations) a run accepts: every
/// evaluation is kept in the archive, so the budget bounds the memory.
pub const MAX_EVALUATIONS: usize = 10_000_000;

/// Checks `--pop` and `--gens` against [`MAX_POPULATION`],
/// [`MAX_GENERATIONS`] and [`MAX_EVALUATIONS`] before anything is
/// allocated for them.
pub fn check_budget(pop: usize, gens: usize) -> Result<()> {
    if pop > MAX_POPULATION {
        return Err(CliError::usage(
            "--pop",
            pop,
            format!("must be at most {MAX_POPULATION}"),
        ));
    }
    if gens > MAX_GENERATIONS {
        return Err(CliError::usage(
            "--gens",
            gens,
            format!("must be at most {MAX_GENERATIONS}"),
        ));
    }
    match pop.checked_mul(gens) {
        Some(n) if n <= MAX_EVALUATIONS => Ok(()),
        _ => Err(CliError::usage(
            "--pop",
            format!("{pop} with --gens {gens}"),
            format!("a budget of at most {MAX_EVALUATIONS} evaluations (population x generations)"),
        )),
    }
}

/// How a run treats an output that holds another run: the `--resume` and
/// `--force` flags, and whether the command can resume at all (the hint
/// names only the flags it has).
#[derive(Clone, Copy, Debug)]
pub struct OutputMode {
    /// `--resume` was given.
    pub resume: bool,
    /// `--force` was given.
    pub force: bool,
    /// The command has `--resume`.
    pub resumable: bool,
}

impl OutputMode {
    fn claim(self) -> haulride_io::Claim {
        use haulride_io::Claim;
        match (self.resume, self.force) {
            (true, _) => Claim::Resume,
            (false, true) => Claim::Replace,
            (false, false) => Claim::Fresh,
        }
    }

    fn error(self, e: haulride_io::FolderError) -> CliError {
        use haulride_io::FolderError;
        let hint = match (&e, self.resumable) {
            (FolderError::NotEmpty { .. } | FolderError::FileExists { .. }, true) => {
                "use --force to replace it or --resume to continue it"
            }
            (FolderError::NotEmpty { .. } | FolderError::FileExists { .. }, false) => {
                "use --force to replace it"
            }
            _ => "",
        };
        CliError::Folder { error: e, hint }
    }
}

/// Claims a results folder before any computation
/// ([`haulride_io::claim_folder`]): none of `inputs`, writable, kept
/// (`--resume`), replaced (`--force`) or else new or empty. The lock is
/// held until the returned value is dropped.
pub fn claim_output(
    dir: &std::path::Path,
    mode: OutputMode,
    inputs: &[haulride_io::Input<'_>],
) -> Result<haulride_io::OutputLock> {
    if mode.resume && !dir.is_dir() {
        return Err(CliError::usage(
            "--resume",
            dir.display(),
            "the folder does not exist, so there is no run (checkpoint.json) to continue",
        ));
    }
    haulride_io::claim_folder(dir, mode.claim(), inputs).map_err(|e| mode.error(e))
}

/// Claims a results file before any computation
/// ([`haulride_io::claim_file`]), as [`claim_output`] a folder.
pub fn claim_output_file(
    path: &std::path::Path,
    mode: OutputMode,
    inputs: &[haulride_io::Input<'_>],
) -> Result<haulride_io::FileLock> {
    haulride_io::claim_file(path, mode.claim(), inputs).map_err(|e| mode.error(e))
}

/// Applies `--threads N` to the global rayon pool (default: all cores).
pub fn set_threads(threads: Option<usize>) -> Result<()> {
    if let Some(n) = threads {
        if n == 0 || n > 1024 {
            return Err(CliError::usage("--threads", n, "must be from 1 to 1024"));
        }
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .map_err(CliError::Threads)?;
    }
    Ok(())
}

/// The three-axis figures that `simulate` (at the seat) and `wbv --columns`
/// (of a measured log) both report, under the same JSON keys: the vector
/// sum `a_v` (ISO 2631-1 8.2.3), the combined VDV, `a_w` and VDV per axis
/// (VDV without k) and the axis with the largest `k a_w`.
#[derive(serde::Serialize)]
pub struct AxesJson {
    a_v_mps2: f64,
    vdv_mps1_75: f64,
    a_wx_mps2: f64,
    a_wy_mps2: f64,
    a_wz_mps2: f64,
    vdv_x_mps1_75: f64,
    vdv_y_mps1_75: f64,
    vdv_z_mps1_75: f64,
    dominant_axis: &'static str,
    dominant_k_a_w_mps2: f64,
}

impl AxesJson {
    /// The figures of `e`.
    pub fn of(e: &haulride::comfort::TriaxialEvaluation) -> AxesJson {
        AxesJson {
            a_v_mps2: e.a_v_mps2,
            vdv_mps1_75: e.vdv_mps1_75,
            a_wx_mps2: e.axes[0].a_w_mps2,
            a_wy_mps2: e.axes[1].a_w_mps2,
            a_wz_mps2: e.axes[2].a_w_mps2,
            vdv_x_mps1_75: e.axes[0].vdv_mps175,
            vdv_y_mps1_75: e.axes[1].vdv_mps175,
            vdv_z_mps1_75: e.axes[2].vdv_mps175,
            dominant_axis: e.dominant_axis.name(),
            dominant_k_a_w_mps2: e.dominant_k_a_w_mps2,
        }
    }
}

/// Set by the first Ctrl-C (or SIGTERM) once [`install_interrupt_handler`]
/// ran: long runs stop at the end of their current step.
static INTERRUPTED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Whether the run was asked to stop.
pub fn interrupted() -> bool {
    INTERRUPTED.load(std::sync::atomic::Ordering::SeqCst)
}

/// Asks the run to stop exactly as a first Ctrl-C does: the optimiser at
/// the end of its current generation, with a checkpoint; the stages without
/// per-step checkpoints between scenarios (also used by `study --stop-at`).
pub fn request_interrupt() {
    haulride::stop::request();
    INTERRUPTED.store(true, std::sync::atomic::Ordering::SeqCst);
}

/// Installs the handler of a resumable run: the first Ctrl-C asks the run
/// to finish its current `step` ("generation", "iteration") and write a
/// checkpoint; a second one exits at once (code 130), the last checkpoint
/// being on disk already.
pub fn install_interrupt_handler(step: &'static str) {
    let _ = ctrlc::set_handler(move || {
        // The stages without per-step checkpoints (the held-out validation,
        // the exposure map) stop between scenarios and write nothing.
        haulride::stop::request();
        if INTERRUPTED.swap(true, std::sync::atomic::Ordering::SeqCst) {
            errln!("\ninterrupted again: stopping now; resume from the last checkpoint");
            std::process::exit(130);
        }
        errln!(
            "\ninterrupt: finishing this {step} and writing a checkpoint (Ctrl-C again to stop at once)"
        );
    });
}
