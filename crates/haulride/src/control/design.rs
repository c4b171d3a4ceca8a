//! A design's controller parameters (docs/control.md Sections 5-7): which
//! strut, which law, its gains and, for the semi-active strut, the valve
//! range. They travel beside the eight passive strut values.

use super::law::DemandGains;
use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

/// Which struts a design has, with the parameters of their controller.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum ControlDesign {
    /// Passive struts (docs/model.md Section 3.2): no controller.
    #[default]
    Passive,
    /// Semi-active struts (docs/control.md Section 3).
    SemiActive(SemiActiveParams),
    /// Active struts (docs/control.md Section 4).
    Active(ActiveParams),
}

/// The law (C.7) shared by both controlled struts, front and rear
/// values as `[front, rear]`. Every key has a default; the defaults are a
/// law with zero gains, which keeps the struts at their passive setting.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LawParams {
    /// Skyhook `beta_sky` (1/s), `c_sky = beta_sky m_j`; default 0.
    #[serde(default)]
    pub beta_sky: [f64; 2],
    /// Groundhook `c_gnd` (kN s/m); default 0.
    #[serde(default)]
    pub c_gnd_kns_per_m: [f64; 2],
    /// Stroke-edge `beta_edge` (1/s), `c_edge = beta_edge m_j`; default 0.
    #[serde(default)]
    pub beta_edge: f64,
    /// Width of the edge zones (mm); default 30.
    #[serde(default = "default_edge_mm")]
    pub edge_mm: f64,
    /// The stroke band the controller keeps, `[s_lo, s_hi]` (mm): the
    /// stroke band with the margin it is held to; default `[3, 247]`, the
    /// optimiser's band `[0, 250]` mm with its 3 mm margin.
    #[serde(default = "default_band_mm")]
    pub band_mm: [f64; 2],
}

fn default_edge_mm() -> f64 {
    30.0
}
fn default_band_mm() -> [f64; 2] {
    [3.0, 247.0]
}
fn default_rest_weight() -> f64 {
    1.0
}
fn default_valve_min_mm() -> [f64; 2] {
    [1.5, 1.5]
}
fn default_valve_max_mm() -> [f64; 2] {
    [12.0, 12.0]
}

impl Default for LawParams {
    fn default() -> LawParams {
        LawParams {
            beta_sky: [0.0; 2],
            c_gnd_kns_per_m: [0.0; 2],
            beta_edge: 0.0,
            edge_mm: default_edge_mm(),
            band_mm: default_band_mm(),
        }
    }
}

/// A semi-active design's controller.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SemiActiveParams {
    /// The law (C.7).
    #[serde(default)]
    pub law: LawParams,
    /// Weight `w_p` of the rest area's force in (C.8), in `[0, 1]`;
    /// default 1.
    #[serde(default = "default_rest_weight")]
    pub rest_weight: f64,
    /// Smallest opening of each damping valve, `[front, rear]` (mm);
    /// default 1.5.
    #[serde(default = "default_valve_min_mm")]
    pub valve_min_mm: [f64; 2],
    /// Largest opening of each damping valve, `[front, rear]` (mm);
    /// default 12.
    #[serde(default = "default_valve_max_mm")]
    pub valve_max_mm: [f64; 2],
}

impl Default for SemiActiveParams {
    fn default() -> SemiActiveParams {
        SemiActiveParams {
            law: LawParams::default(),
            rest_weight: default_rest_weight(),
            valve_min_mm: default_valve_min_mm(),
            valve_max_mm: default_valve_max_mm(),
        }
    }
}

/// An active design's controller.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActiveParams {
    /// The law (C.7), made by the pump through (C.9).
    #[serde(default)]
    pub law: LawParams,
}

impl LawParams {
    /// The gains of (C.7) for a strut of axle `axle` (0 front, 1 rear)
    /// carrying the sprung mass `m_j` (kg), in SI.
    pub fn gains(&self, axle: usize, m_j: f64) -> DemandGains<f64> {
        DemandGains::new(
            m_j,
            self.beta_sky[axle],
            self.c_gnd_kns_per_m[axle] * 1e3,
            self.beta_edge,
            [self.band_mm[0] * 1e-3, self.band_mm[1] * 1e-3],
            self.edge_mm * 1e-3,
        )
    }
}

impl ControlDesign {
    /// The word of the command line and the file formats: `passive`,
    /// `semi-active` or `active`.
    pub fn kind(&self) -> &'static str {
        match self {
            ControlDesign::Passive => "passive",
            ControlDesign::SemiActive(_) => "semi-active",
            ControlDesign::Active(_) => "active",
        }
    }
}

/// Range checks of a controller: `source` names the file and `prefix` the
/// key path of the block (`control.controller` in a truck file, `control`
/// in a design file); `d_dv_mm` is the design's damping-valve diameter
/// `[front, rear]` (mm), the semi-active valve's rest area, which must lie
/// in the valve's range.
pub(crate) struct Checks<'a> {
    source: &'a str,
    prefix: &'a str,
}

impl Checks<'_> {
    fn within(&self, key: &str, v: f64, lo: f64, hi: f64, unit: &str) -> Result<()> {
        if v.is_finite() && (lo..=hi).contains(&v) {
            Ok(())
        } else {
            Err(Error::invalid(
                self.source,
                format!("{}.{key}", self.prefix),
                v,
                format!("must lie in [{lo}, {hi}] {unit}"),
            ))
        }
    }

    fn law(&self, l: &LawParams) -> Result<()> {
        for i in 0..2 {
            self.within(
                &format!("law.beta_sky[{i}]"),
                l.beta_sky[i],
                0.0,
                200.0,
                "1/s",
            )?;
            self.within(
                &format!("law.c_gnd_kns_per_m[{i}]"),
                l.c_gnd_kns_per_m[i],
                0.0,
                2000.0,
                "kN s/m",
            )?;
        }
        self.within("law.beta_edge", l.beta_edge, 0.0, 1000.0, "1/s")?;
        self.within("law.band_mm[0]", l.band_mm[0], -50.0, 500.0, "mm")?;
        self.within(
            "law.band_mm[1]",
            l.band_mm[1],
            l.band_mm[0] + 10.0,
            1000.0,
            "mm (at least 10 mm above band_mm[0])",
        )?;
        let half = 0.5 * (l.band_mm[1] - l.band_mm[0]);
        self.within(
            "law.edge_mm",
            l.edge_mm,
            1.0,
            half,
            "mm (at most half the band)",
        )
    }
}

impl ControlDesign {
    /// Checks every parameter's range (see [`Checks`]); the first value
    /// out of range is the error, naming `source`, the key, the value and
    /// the allowed range.
    pub fn validate(&self, source: &str, prefix: &str, d_dv_mm: [f64; 2]) -> Result<()> {
        let c = Checks { source, prefix };
        match self {
            ControlDesign::Passive => Ok(()),
            ControlDesign::Active(a) => c.law(&a.law),
            ControlDesign::SemiActive(s) => {
                c.law(&s.law)?;
                c.within("rest_weight", s.rest_weight, 0.0, 1.0, "")?;
                for i in 0..2 {
                    c.within(
                        &format!("valve_min_mm[{i}]"),
                        s.valve_min_mm[i],
                        0.1,
                        d_dv_mm[i],
                        "mm (from 0.1 mm to the strut's damping orifice D_dv, the valve's rest area)",
                    )?;
                    c.within(
                        &format!("valve_max_mm[{i}]"),
                        s.valve_max_mm[i],
                        d_dv_mm[i],
                        50.0,
                        "mm (from the strut's damping orifice D_dv, the valve's rest area, to 50 mm)",
                    )?;
                }
                Ok(())
            }
        }
    }
}
