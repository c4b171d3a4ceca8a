//! Budget estimates before work on the command line: every long command
//! estimates its runs (and memory) with the library's [`haulride::budget`],
//! prints the estimate and refuses past its limits unless `--yes`.

use crate::error::{CliError, Result};
pub use haulride::budget::Estimate;

/// Prints `estimate` (unless `quiet`) and checks it against the library's
/// limits ([`Estimate::beyond_limits`]); `yes` lets a larger one start.
/// `flag` and `value` name the option that sets the size most.
pub fn check(
    estimate: &Estimate,
    flag: &'static str,
    value: &str,
    yes: bool,
    quiet: bool,
) -> Result<()> {
    match estimate.beyond_limits() {
        Some(beyond) if !yes => Err(CliError::usage(
            flag,
            value,
            format!("{beyond}; give --yes to run it anyway"),
        )),
        _ => {
            if !quiet {
                errln!("estimate of {}", estimate.line());
            }
            Ok(())
        }
    }
}
