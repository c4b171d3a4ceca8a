//! The `haulride` command line: a thin layer over the library. Each
//! subcommand lives in its own file and only translates options into
//! library calls and results into text; parsing (clap), progress bars
//! (indicatif), signal handling (ctrlc, libc), flag names and exit codes
//! (0 success, 1 a failed computation, 2 bad input: [`error`]) live here and
//! nowhere in the library.

/// `println!` through [`common::write_out`]: `?`-propagates a failed write
/// of standard output instead of panicking.
macro_rules! outln {
    () => { $crate::common::write_out(format_args!("\n"))? };
    ($($t:tt)*) => { $crate::common::write_out(format_args!("{}\n", format_args!($($t)*)))? };
}

/// `print!` through [`common::write_out`].
macro_rules! out {
    ($($t:tt)*) => { $crate::common::write_out(format_args!($($t)*))? };
}

/// `eprintln!` that never panics ([`common::write_err`]).
macro_rules! errln {
    () => { $crate::common::write_err(format_args!("\n")) };
    ($($t:tt)*) => { $crate::common::write_err(format_args!("{}\n", format_args!($($t)*))) };
}

mod advise;
mod bench;
mod budget;
mod calibrate;
mod common;
mod error;
mod eval_batch;
mod evaluate;
mod modes;
mod optimize;
mod options;
mod params;
mod progress;
mod report;
mod resume;
mod road;
mod scenarios;
mod seat_test;
mod simulate;
mod spine;
mod study;
mod surrogate;
mod sweep;
mod validate;
mod wbv;

use clap::{Parser, Subcommand};

/// Ride and suspension studies for haul trucks with hydropneumatic struts.
#[derive(Parser)]
#[command(name = "haulride", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Simulate one run of a truck over a random or measured road.
    Simulate(simulate::Args),
    /// Reproduce the paper's validation (Table 3): RMS strut gas pressures.
    Validate(validate::Args),
    /// Print the resolved parameters and static equilibrium of a load case.
    Params(params::Args),
    /// Linearised natural frequencies about the static equilibrium.
    Modes(modes::Args),
    /// Generate an ISO 8608 road profile (CSV) or analyse one.
    Road(road::Args),
    /// Multi-objective optimisation of the eight strut parameters (NSGA-II),
    /// or of a standard test problem.
    Optimize(Box<optimize::Args>),
    /// Run one design (--design FILE.json) through the optimisation scenario.
    Evaluate(evaluate::Args),
    /// Evaluate many designs (a CSV with the eight parameters, such as
    /// pareto.csv) over one road or a scenario set; one row per design.
    EvalBatch(eval_batch::Args),
    /// The paper's whole study: validation, optimisation, R against O, and an
    /// HTML report with every figure (--quick for a first look in seconds).
    Study(study::Args),
    /// Rebuild a study's figures and report.html from its saved results.
    Report(report::Args),
    /// Evaluate a measured acceleration log after ISO 2631-1 (whole-body vibration).
    ///
    /// Reads one acceleration column of a CSV log, weights it (Annex A) and
    /// reports a_w, MTVV, VDV, the crest factor, the health guidance caution
    /// zone (Annex B) and A(8). With --weighting wd the health values use the
    /// axis factor k = 1.4 of a horizontal seat axis (ISO 2631-1, 7.2.3);
    /// otherwise k = 1.
    Wbv(wbv::Args),
    /// The driver's exposure over road level x speed x load x design:
    /// a_w, a_v, VDV, MSDV and hours to the ISO 2631-1 caution zone, with a
    /// heat map (classes C-F, 10-40 km/h, empty and loaded, R and O by
    /// default).
    Sweep(sweep::Args),
    /// The truck's suspended seat alone on a laboratory input after ISO
    /// 7096 / ISO 10326-1: SEAT, travel, and the damping test's resonance
    /// frequency and transmissibility. The input is a documented surrogate
    /// (the standard's spectral class is not publicly described).
    SeatTest(seat_test::Args),
    /// What keeps a shift within the limit: the roughest road (G_d(n0), IRI,
    /// ISO 8608 class) per speed and the highest speed per road class on
    /// which an 8 h or 12 h shift stays below the ISO 2631-1 caution zone,
    /// at the floor and the seat pan (a root search on road level and speed).
    Advise(advise::Args),
    /// Fit a truck (any truck-file key, and the road model) to measured
    /// quantities in a target file: global then local search, residual
    /// table, parameter moves and identifiability (resumable).
    Calibrate(calibrate::Args),
    /// Measure the optimisation's speed on this machine (a few seconds).
    Bench(bench::Args),
}

/// Runs the command line; returns the process exit code.
fn run() -> i32 {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Simulate(a) => simulate::run(a),
        Command::Validate(a) => validate::run(a),
        Command::Params(a) => params::run(a),
        Command::Modes(a) => modes::run(a),
        Command::Road(a) => road::run(a),
        Command::Optimize(a) => optimize::run(*a),
        Command::Evaluate(a) => evaluate::run(a),
        Command::EvalBatch(a) => eval_batch::run(a),
        Command::Study(a) => study::run(a),
        Command::Report(a) => report::run(a),
        Command::Wbv(a) => wbv::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::SeatTest(a) => seat_test::run(a),
        Command::Advise(a) => advise::run(a),
        Command::Bench(a) => bench::run(a),
        Command::Calibrate(a) => calibrate::run(a),
    };
    match result {
        Ok(()) => error::EXIT_OK,
        Err(e) => {
            errln!("error: {e}");
            e.exit_code()
        }
    }
}

fn main() {
    // Die quietly on a closed pipe (`haulride ... | head`) like other Unix
    // tools, instead of panicking inside println!.
    #[cfg(unix)]
    // SAFETY: restoring the default disposition of SIGPIPE before any thread
    // starts has no preconditions.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    std::process::exit(run());
}
