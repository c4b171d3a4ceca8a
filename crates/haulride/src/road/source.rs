//! Where a run's road comes from: a seeded ISO 8608 realisation (by class or
//! by `G_d(n0)`) or a measured profile file; and the roughness analysis of
//! any profile (Welch PSD, fitted `G_d(n0)` and class).

use crate::error::Result;
use crate::input::truck::TruckSpec;
use crate::road::{
    fit_roughness, generate, read_csv, welch_psd, CsvImportOptions, Iso8608Class, RoadProfile,
    RoadSpec, WelchOptions, DEFAULT_N_MAX, DEFAULT_N_MIN, DEFAULT_WAVINESS,
};
use serde::Serialize;
use std::path::PathBuf;

/// A road for a run.
#[derive(Clone, Debug, PartialEq)]
pub enum RoadSource {
    /// A random realisation of level `G_d(n0)` (m^3) with a seed.
    Generated {
        /// Roughness level (m^3).
        gd0_m3: f64,
        /// Seed of the phases.
        seed: u64,
    },
    /// A measured profile, CSV `distance_m,left_m,right_m`.
    File(PathBuf),
}

impl RoadSource {
    /// The profile for `truck`, at least `min_length` m long when generated
    /// (track width `B = 2*b_tf`, docs/model.md Section 7).
    pub fn profile(&self, truck: &TruckSpec, min_length: f64) -> Result<RoadProfile> {
        match self {
            RoadSource::Generated { gd0_m3, seed } => {
                let spec = RoadSpec {
                    length_m: min_length,
                    ..RoadSpec::new(*gd0_m3, 2.0 * truck.geometry.b_tf_m, *seed)
                };
                Ok(generate(&spec)?)
            }
            RoadSource::File(path) => Ok(read_csv(path, &CsvImportOptions::default())?),
        }
    }

    /// Short description for reports.
    pub fn describe(&self) -> String {
        match self {
            RoadSource::Generated { gd0_m3, seed } => {
                let class = Iso8608Class::classify(*gd0_m3)
                    .map(|c| c.letter().to_string())
                    .unwrap_or_else(|_| "?".into());
                format!(
                    "ISO 8608 G_d(n0) = {:.0}e-6 m^3 (class {class}), seed {seed}",
                    gd0_m3 * 1e6
                )
            }
            RoadSource::File(p) => format!("measured profile {}", p.display()),
        }
    }
}

/// Roughness of a profile's two tracks.
#[derive(Clone, Debug, Serialize)]
pub struct Roughness {
    /// Fitted `G_d(n0)` of the left track (m^3), waviness 2.
    pub left_gd0_m3: f64,
    /// Fitted `G_d(n0)` of the right track (m^3).
    pub right_gd0_m3: f64,
    /// Geometric mean of both (m^3).
    pub gd0_m3: f64,
    /// ISO 8608 class of the mean.
    pub class: String,
    /// Free-fit waviness of the left and right track.
    pub waviness: [f64; 2],
}

/// Welch PSD and ISO 8608 fit of both tracks over the generation band
/// `[0.011, 2.83]` cycles/m (or what the profile's length allows).
pub fn analyse(profile: &RoadProfile) -> Result<Roughness> {
    let n = profile.left().len();
    let mut seg = 4096usize;
    while seg > 64 && seg * 2 > n {
        seg /= 2;
    }
    let opts = WelchOptions { segment_len: seg };
    let dx = profile.dx();
    let lo = DEFAULT_N_MIN.max(2.0 / (seg as f64 * dx));
    let fit = |track: &[f64]| -> Result<_> {
        let s = welch_psd(track, dx, &opts)?;
        Ok(fit_roughness(&s, lo, DEFAULT_N_MAX, DEFAULT_WAVINESS)?)
    };
    let l = fit(profile.left())?;
    let r = fit(profile.right())?;
    let gd0 = (l.gd0_m3 * r.gd0_m3).sqrt();
    Ok(Roughness {
        left_gd0_m3: l.gd0_m3,
        right_gd0_m3: r.gd0_m3,
        gd0_m3: gd0,
        class: Iso8608Class::classify(gd0)?.letter().to_string(),
        waviness: [l.waviness_free, r.waviness_free],
    })
}
