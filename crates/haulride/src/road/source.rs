//! Where a run's road comes from: a seeded ISO 8608 realisation (by class or
//! by `G_d(n0)`) or a measured profile file; and the roughness analysis of
//! any profile (Welch PSD, fitted `G_d(n0)` and class).

use crate::error::Result;
use crate::input::truck::TruckSpec;
use crate::road::{
    fit_roughness, generate, iri, read_measured, welch_psd, CsvImportOptions, Iri, Iso8608Class,
    ProfileImport, RoadProfile, RoadSpec, WelchOptions, DEFAULT_N_MAX, DEFAULT_N_MIN,
    DEFAULT_WAVINESS, N0_CYCLES_PER_M,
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

/// A road ready for a run: the profile the truck reads and, for a
/// measured one, the samples its IRI and roughness come from, what the
/// import did and what looks wrong with its numbers.
#[derive(Clone, Debug)]
pub struct LoadedRoad {
    /// The road the truck reads.
    pub profile: RoadProfile,
    /// A measured profile's samples on their own spacing, offset and grade
    /// removed (see [`crate::road::MeasuredProfile::samples`]); `None` for a
    /// generated road.
    pub samples: Option<RoadProfile>,
    /// What the import of a measured profile did; `None` for a generated road.
    pub import: Option<ProfileImport>,
    /// Warnings about a measured profile's numbers
    /// ([`crate::road::measured_warnings`]); a generated road has none.
    pub warnings: Vec<String>,
}

impl LoadedRoad {
    /// The profile the IRI and the roughness fit are computed on: a
    /// measured profile's own samples, or the generated road itself.
    pub fn analysed(&self) -> &RoadProfile {
        self.samples.as_ref().unwrap_or(&self.profile)
    }

    /// IRI of both tracks (ASTM E1926) of [`LoadedRoad::analysed`].
    pub fn iri(&self) -> Result<Iri> {
        Ok(iri(self.analysed())?)
    }

    /// Roughness fit of [`LoadedRoad::analysed`], see [`analyse`].
    pub fn roughness(&self) -> Result<Roughness> {
        analyse(self.analysed())
    }
}

impl RoadSource {
    /// The road for `truck`, at least `min_length` m long when generated
    /// (track width `B = 2*b_tf`, docs/model.md Section 7); a file is
    /// imported as [`crate::road::MeasuredProfile::import`] describes.
    pub fn load(&self, truck: &TruckSpec, min_length: f64) -> Result<LoadedRoad> {
        match self {
            RoadSource::Generated { gd0_m3, seed } => {
                let spec = RoadSpec {
                    length_m: min_length,
                    ..RoadSpec::new(*gd0_m3, 2.0 * truck.geometry.b_tf_m, *seed)
                };
                Ok(LoadedRoad {
                    profile: generate(&spec)?,
                    samples: None,
                    import: None,
                    warnings: vec![],
                })
            }
            RoadSource::File(path) => {
                let m = read_measured(path, &CsvImportOptions::default())?;
                Ok(LoadedRoad {
                    profile: m.road,
                    samples: Some(m.samples),
                    import: Some(m.import),
                    warnings: m.warnings,
                })
            }
        }
    }

    /// The profile the truck reads, see [`RoadSource::load`].
    pub fn profile(&self, truck: &TruckSpec, min_length: f64) -> Result<RoadProfile> {
        Ok(self.load(truck, min_length)?.profile)
    }

    /// The profile as [`RoadSource::profile`] gives it, with warnings about
    /// a file's numbers ([`crate::road::measured_warnings`]); a generated
    /// road has none.
    pub fn profile_with_warnings(
        &self,
        truck: &TruckSpec,
        min_length: f64,
    ) -> Result<(RoadProfile, Vec<String>)> {
        let road = self.load(truck, min_length)?;
        Ok((road.profile, road.warnings))
    }

    /// Short description for reports.
    pub fn describe(&self) -> String {
        match self {
            RoadSource::Generated { gd0_m3, seed } => {
                format!(
                    "ISO 8608 G_d(n0) = {} m^3 ({}), seed {seed}",
                    Iso8608Class::level_text(*gd0_m3),
                    Iso8608Class::level_label(*gd0_m3)
                )
            }
            RoadSource::File(p) => format!("measured profile {}", p.display()),
        }
    }
}

/// Largest free-fit waviness distance `|w - 2|` of an ISO 8608-like track
/// (ISO 8608 uses `w = 2`; measured roads lie mostly within 1.5 .. 2.5).
pub const MAX_WAVINESS_DEVIATION: f64 = 0.75;
/// Largest scatter of a track's PSD about its free log-log line (the RMS
/// of `ln G_d` residuals) of an ISO 8608-like track: a factor e^1.2 = 3.3;
/// Welch estimates of generated roads scatter by about 0.2-0.6.
pub const MAX_FIT_SCATTER: f64 = 1.2;
/// Largest crest factor `max|h| / RMS` of an ISO 8608-like track: a
/// Gaussian track of 10^6 samples reaches about 5.3; a few isolated bumps
/// or steps reach far more.
pub const MAX_CREST_FACTOR: f64 = 8.0;

/// Largest crest factor of a track's height differences between grid
/// points, `max|dh| / RMS(dh)`: a Gaussian track of 10^7 samples reaches
/// about 5.8; a step or an isolated bump concentrates the differences in a
/// few samples and reaches far more.
pub const MAX_SLOPE_CREST_FACTOR: f64 = 12.0;
/// Largest fitted level of an ISO 8608-like road (m^3): class H starts at
/// 0.131 m^3 and its geometric mean is 0.262 m^3; a level above 1 m^3 is
/// no road in metres (heights in millimetres give 10^6 times the level).
pub const MAX_ROAD_GD0_M3: f64 = 1.0;

/// Roughness of a profile's two tracks.
#[derive(Clone, Debug, Serialize)]
pub struct Roughness {
    /// Fitted `G_d(n0)` of the left track (m^3), waviness 2.
    pub left_gd0_m3: f64,
    /// Fitted `G_d(n0)` of the right track (m^3).
    pub right_gd0_m3: f64,
    /// Geometric mean of both (m^3).
    pub gd0_m3: f64,
    /// ISO 8608 class of the mean (`below A` under
    /// [`Iso8608Class::CLASS_A_FLOOR_M3`], `?` beyond the classes);
    /// meaningful only when `iso8608_like`.
    pub class: String,
    /// Free-fit waviness of the left and right track.
    pub waviness: [f64; 2],
    /// RMS of the `ln G_d` residuals about the free log-log line, left and
    /// right.
    pub fit_scatter: [f64; 2],
    /// `max|h| / RMS` of the left and right track (mean removed).
    pub crest_factor: [f64; 2],
    /// `max|dh| / RMS(dh)` of the height differences between grid points,
    /// left and right.
    pub slope_crest_factor: [f64; 2],
    /// Whether both tracks look like ISO 8608 roads: waviness within
    /// [`MAX_WAVINESS_DEVIATION`] of 2, scatter at most [`MAX_FIT_SCATTER`],
    /// crest factors at most [`MAX_CREST_FACTOR`] and
    /// [`MAX_SLOPE_CREST_FACTOR`], a level of at most [`MAX_ROAD_GD0_M3`].
    /// When not, the class says nothing about the profile.
    pub iso8608_like: bool,
    /// Why the profile is not ISO 8608-like (empty when it is).
    pub warnings: Vec<String>,
}

/// Crest factor of a track with its mean removed.
fn crest_factor(track: &[f64]) -> f64 {
    let n = track.len().max(1) as f64;
    let mean = track.iter().sum::<f64>() / n;
    let rms = (track.iter().map(|h| (h - mean).powi(2)).sum::<f64>() / n).sqrt();
    let peak = track.iter().map(|h| (h - mean).abs()).fold(0.0, f64::max);
    if rms > 0.0 {
        peak / rms
    } else {
        0.0
    }
}

/// Crest factor of a track's differences between neighbouring points.
fn slope_crest_factor(track: &[f64]) -> f64 {
    let d: Vec<f64> = track.windows(2).map(|w| w[1] - w[0]).collect();
    crest_factor(&d)
}

/// Welch PSD and ISO 8608 fit of both tracks over the generation band
/// `[0.011, 2.83]` cycles/m (or what the profile's length allows, and at
/// most half the Nyquist frequency, `1 / (4 dx)`: samples coarser than
/// 0.088 m carry aliased and interpolated content near their Nyquist
/// frequency), and whether the profile looks like an ISO 8608 road at all
/// (see [`Roughness::iso8608_like`]).
pub fn analyse(profile: &RoadProfile) -> Result<Roughness> {
    let n = profile.left().len();
    let mut seg = 4096usize;
    while seg > 64 && seg * 2 > n {
        seg /= 2;
    }
    let opts = WelchOptions { segment_len: seg };
    let dx = profile.dx();
    let lo = DEFAULT_N_MIN.max(2.0 / (seg as f64 * dx));
    let hi = DEFAULT_N_MAX.min(0.25 / dx);
    let fit = |track: &[f64]| -> Result<_> {
        let s = welch_psd(track, dx, &opts)?;
        let f = fit_roughness(&s, lo, hi, DEFAULT_WAVINESS)?;
        // Scatter about the free line ln G = ln G0_free - w ln(n / n0).
        let (mut sum, mut count) = (0.0, 0usize);
        for (&nk, &g) in s.n.iter().zip(&s.gd) {
            if nk > 0.0 && nk >= lo && nk <= hi && g > 0.0 {
                let line = f.gd0_free_m3.ln() - f.waviness_free * (nk / N0_CYCLES_PER_M).ln();
                sum += (g.ln() - line).powi(2);
                count += 1;
            }
        }
        Ok((f, (sum / count.max(1) as f64).sqrt()))
    };
    let (l, l_scatter) = fit(profile.left())?;
    let (r, r_scatter) = fit(profile.right())?;
    let gd0 = (l.gd0_m3 * r.gd0_m3).sqrt();
    let waviness = [l.waviness_free, r.waviness_free];
    let fit_scatter = [l_scatter, r_scatter];
    let crest = [crest_factor(profile.left()), crest_factor(profile.right())];
    let slope_crest = [
        slope_crest_factor(profile.left()),
        slope_crest_factor(profile.right()),
    ];
    let class = Iso8608Class::classify(gd0).map(|c| c.letter().to_string());
    let mut warnings = Vec::new();
    for (i, side) in ["left", "right"].iter().enumerate() {
        if (waviness[i] - DEFAULT_WAVINESS).abs() > MAX_WAVINESS_DEVIATION {
            warnings.push(format!(
                "the {side} track's PSD falls with waviness {:.2}, not about 2 (ISO 8608 allows \
                 {:.2} .. {:.2} here)",
                waviness[i],
                DEFAULT_WAVINESS - MAX_WAVINESS_DEVIATION,
                DEFAULT_WAVINESS + MAX_WAVINESS_DEVIATION
            ));
        }
        if fit_scatter[i] > MAX_FIT_SCATTER {
            warnings.push(format!(
                "the {side} track's PSD scatters by {:.2} (ln units) about a straight log-log line \
                 (at most {MAX_FIT_SCATTER} for an ISO 8608-like road)",
                fit_scatter[i]
            ));
        }
        if crest[i] > MAX_CREST_FACTOR {
            warnings.push(format!(
                "the {side} track's largest height is {:.1} times its RMS: a few bumps, steps or \
                 spikes, not random roughness (at most {MAX_CREST_FACTOR} for an ISO 8608-like road)",
                crest[i]
            ));
        }
    }
    for (i, side) in ["left", "right"].iter().enumerate() {
        if slope_crest[i] > MAX_SLOPE_CREST_FACTOR {
            warnings.push(format!(
                "the {side} track's largest height change between neighbouring points is {:.1} \
                 times their RMS: a step or isolated bumps, not random roughness (at most \
                 {MAX_SLOPE_CREST_FACTOR} for an ISO 8608-like road)",
                slope_crest[i]
            ));
        }
    }
    if class.is_err() || gd0 > MAX_ROAD_GD0_M3 {
        warnings.push(format!(
            "the fitted level G_d(n0) = {gd0:.3e} m^3 is beyond any ISO 8608 road (class H \
             starts at 0.131 m^3; at most {MAX_ROAD_GD0_M3} m^3 is accepted as a road): are the \
             heights in metres?"
        ));
    }
    Ok(Roughness {
        left_gd0_m3: l.gd0_m3,
        right_gd0_m3: r.gd0_m3,
        gd0_m3: gd0,
        class: match class {
            Ok(_) if gd0 < Iso8608Class::CLASS_A_FLOOR_M3 => "below A".into(),
            Ok(c) => c,
            Err(_) => "?".into(),
        },
        waviness,
        fit_scatter,
        crest_factor: crest,
        slope_crest_factor: slope_crest,
        iso8608_like: warnings.is_empty(),
        warnings,
    })
}
