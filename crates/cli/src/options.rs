//! Parsing of option values into the library's typed inputs: the load case,
//! the manoeuvres, the ISO 8608 road class and the cabin objective. The
//! library takes only these typed values; the words users type live here.
//! Each parser is a clap value parser, so a bad value is a usage error
//! naming the flag (exit code 2).

use haulride::input::load::LoadCase;
use haulride::input::manoeuvre::Manoeuvres;
use haulride::road::Iso8608Class;
use haulride::tuning::CabinObjective;

/// `--load`: `empty`, `loaded` (or `full`) or a payload in tonnes from 0 to
/// 1000 (`32`, `48.5`); case and surrounding whitespace are ignored.
pub fn load_case(text: &str) -> Result<LoadCase, String> {
    text.parse().map_err(|e: &str| e.to_string())
}

/// `--manoeuvres`: `none`, `standard` (or `all`: start, lane change and
/// brake), or a comma list of `start`, `brake`, `lane-change`.
pub fn manoeuvres(text: &str) -> Result<Manoeuvres, String> {
    text.parse().map_err(|e: &str| e.to_string())
}

/// `--road-class`: an ISO 8608 class letter A..H, case-insensitive.
pub fn road_class(text: &str) -> Result<Iso8608Class, String> {
    text.parse::<Iso8608Class>().map_err(|e| e.to_string())
}

/// `--screen-step-ms`: the RK4 step (ms) of the optimisation's search,
/// from 1 (no screening) to 2.5 (`haulride::tuning::MAX_SCREEN_STEP_MS`).
pub fn screen_step_ms(text: &str) -> Result<f64, String> {
    let v: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("`{text}` is not a number of milliseconds"))?;
    haulride::tuning::check_screen_step_ms(v, "command line", "--screen-step-ms")
        .map(|()| v)
        .map_err(|_| {
            format!(
                "`{text}` must be from {} ms (no screening) to {} ms",
                haulride::tuning::MIN_SCREEN_STEP_MS,
                haulride::tuning::MAX_SCREEN_STEP_MS
            )
        })
}

/// `--cabin-objective`: what objective 1 measures.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum CabinChoice {
    /// The paper's unweighted RMS acceleration at the cabin CG.
    Unweighted,
    /// ISO 2631-1 Wk-weighted RMS a_w at the driver seat.
    Weighted,
    /// ISO 2631-1 three-axis vector sum a_v at the driver seat (Wd, Wd,
    /// Wk; k = 1.4, 1.4, 1).
    #[value(name = "a_v")]
    AV,
    /// ISO 2631-1 Wk-weighted RMS a_w at the seat pan of the truck's
    /// suspended seat (its `[seat]` section).
    #[value(name = "seat-aw")]
    SeatAw,
}

impl From<CabinChoice> for CabinObjective {
    fn from(c: CabinChoice) -> Self {
        match c {
            CabinChoice::Unweighted => CabinObjective::Unweighted,
            CabinChoice::Weighted => CabinObjective::Weighted,
            CabinChoice::AV => CabinObjective::AV,
            CabinChoice::SeatAw => CabinObjective::SeatAw,
        }
    }
}

impl From<CabinObjective> for CabinChoice {
    fn from(c: CabinObjective) -> Self {
        match c {
            CabinObjective::Unweighted => CabinChoice::Unweighted,
            CabinObjective::Weighted => CabinChoice::Weighted,
            CabinObjective::AV => CabinChoice::AV,
            CabinObjective::SeatAw => CabinChoice::SeatAw,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn load_cases() {
        assert_eq!(load_case("empty").unwrap(), LoadCase::Empty);
        assert_eq!(load_case("Loaded").unwrap(), LoadCase::Loaded);
        assert_eq!(load_case(" full ").unwrap(), LoadCase::Loaded);
        assert_eq!(load_case("32").unwrap(), LoadCase::Payload(32000.0));
        assert_eq!(load_case("48.5").unwrap(), LoadCase::Payload(48500.0));
        for bad in ["heavy", "-3", "1001", "nan", ""] {
            assert!(load_case(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn manoeuvre_lists() {
        assert_eq!(manoeuvres("none").unwrap(), Manoeuvres::NONE);
        assert_eq!(manoeuvres("Standard").unwrap(), Manoeuvres::STANDARD);
        assert_eq!(manoeuvres("all").unwrap(), Manoeuvres::STANDARD);
        assert_eq!(manoeuvres("start,brake").unwrap().label(), "start+brake");
        assert_eq!(
            manoeuvres("lane-change, start").unwrap().label(),
            "start+lane-change"
        );
        assert!(manoeuvres("jump").is_err());
        assert!(manoeuvres("start,,brake").is_err());
    }

    #[test]
    fn screen_steps() {
        assert_eq!(screen_step_ms("2").unwrap(), 2.0);
        assert_eq!(screen_step_ms(" 2.5").unwrap(), 2.5);
        for bad in ["0.5", "3", "5", "nan", "fast"] {
            let e = screen_step_ms(bad).unwrap_err();
            assert!(e.contains(bad), "{e}");
        }
        assert!(screen_step_ms("3")
            .unwrap_err()
            .contains("from 1 ms (no screening) to 2.5 ms"));
    }

    #[test]
    fn road_classes() {
        assert_eq!(road_class("d").unwrap(), Iso8608Class::D);
        let e = road_class("I").unwrap_err();
        assert!(e.contains("`I`") && e.contains("A, B"), "{e}");
    }
}
