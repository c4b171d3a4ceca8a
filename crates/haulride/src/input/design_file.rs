//! A design file: the JSON object `evaluate`, `simulate`, `sweep` and
//! `advise` take with `--design`, and `optimize` writes for its key points.
//! Any of the eight strut values by key ([`DESIGN_KEYS`]), an optional
//! `control` block (the struts' controller, docs/control.md) and an
//! optional `seat` block (the seat's natural frequency and damping ratio,
//! docs/wbv.md "Tuning the seat"):
//!
//! ```json
//! {"P_g0f_kpa": 2100.0, "D_dvf_mm": 3.6,
//!  "seat": {"f_n_hz": 1.1, "zeta": 0.42}}
//! ```

use crate::control::design::ControlDesign;
use crate::error::{Error, Result};
use crate::input::design::{Design, PartialDesign, DESIGN_KEYS};
use crate::input::truck::{check_seat, SeatSetting, TruckSpec};
use std::path::Path;

/// What a design file holds.
#[derive(Clone, Debug, PartialEq)]
pub struct DesignFile {
    /// The strut values given (a missing key keeps the truck's value).
    pub struts: PartialDesign,
    /// The struts' controller, if the file has a `control` block.
    pub control: Option<ControlDesign>,
    /// The seat's setting, if the file has a `seat` block.
    pub seat: Option<SeatSetting>,
}

impl DesignFile {
    /// Reads the design file at `path`; an error names the file and what is
    /// wrong in it.
    pub fn read(path: &Path) -> Result<DesignFile> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let parse = |e: serde_json::Error, what: &str| Error::Parse {
            file: file.clone(),
            message: format!("{e} ({what})"),
        };
        let mut value: serde_json::Value =
            serde_json::from_str(&text).map_err(|e| parse(e, "a design file is a JSON object"))?;
        let mut block = |key: &str| value.as_object_mut().and_then(|o| o.remove(key));
        let control = match block("control") {
            Some(c) => Some(serde_json::from_value::<ControlDesign>(c).map_err(|e| {
                parse(
                    e,
                    "the `control` block is {\"kind\": \"passive\" | \"semi-active\" | \"active\", ...}; see docs/control.md",
                )
            })?),
            None => None,
        };
        let seat = match block("seat") {
            Some(s) => Some(serde_json::from_value::<SeatSetting>(s).map_err(|e| {
                parse(
                    e,
                    "the `seat` block is {\"f_n_hz\": HZ, \"zeta\": RATIO}; see docs/wbv.md",
                )
            })?),
            None => None,
        };
        let struts: PartialDesign = serde_json::from_value(value).map_err(|e| {
            parse(
                e,
                &format!(
                    "a design is a JSON object with any of the keys {} and optional `control` \
                     and `seat` blocks",
                    DESIGN_KEYS.join(", ")
                ),
            )
        })?;
        Ok(DesignFile {
            struts,
            control,
            seat,
        })
    }

    /// The design file of the complete design `x` with its blocks.
    pub fn of(x: &Design, control: Option<ControlDesign>, seat: Option<SeatSetting>) -> DesignFile {
        DesignFile {
            struts: PartialDesign::complete(x),
            control,
            seat,
        }
    }

    /// The file's JSON object, as [`DesignFile::read`] reads it: the strut
    /// values by key and the blocks given.
    pub fn to_json(&self) -> serde_json::Map<String, serde_json::Value> {
        let mut o = match serde_json::to_value(&self.struts) {
            Ok(serde_json::Value::Object(o)) => o,
            _ => serde_json::Map::new(),
        };
        if let Some(c) = &self.control {
            o.insert(
                "control".into(),
                serde_json::to_value(c).unwrap_or_default(),
            );
        }
        if let Some(s) = &self.seat {
            o.insert("seat".into(), serde_json::to_value(s).unwrap_or_default());
        }
        o
    }

    /// Writes the file to `path` (atomically).
    pub fn write(&self, path: &Path) -> Result<()> {
        haulride_io::write_json(path, &serde_json::Value::Object(self.to_json()))?;
        Ok(())
    }

    /// `truck` with this design: its struts, its controller and its seat
    /// setting, each checked against the truck (errors name `source`, the
    /// file). A `seat` block needs the truck's `[seat]` section.
    pub fn apply(&self, truck: &TruckSpec, source: &str) -> Result<TruckSpec> {
        let mut truck = truck.clone();
        if let Some(c) = &self.control {
            let x = self.struts.resolved(&truck);
            let x = x.values();
            c.validate(source, "control", [x[6], x[7]])?;
            truck.control.controller = c.clone();
        }
        if let Some(s) = &self.seat {
            let Some(seat) = &truck.seat else {
                return Err(Error::invalid(
                    source,
                    "seat",
                    format!("f_n_hz {}, zeta {}", s.f_n_hz, s.zeta),
                    "sets the truck's seat, and the truck has no [seat] section",
                ));
            };
            let tuned = s.applied_to(seat);
            check_seat(&tuned, source)?;
            truck.seat = Some(tuned);
        }
        self.struts.apply(&truck, source)
    }

    /// Reads the file at `path` and applies it to `truck`
    /// ([`DesignFile::apply`], the file named in errors).
    pub fn apply_file(truck: &TruckSpec, path: &Path) -> Result<TruckSpec> {
        DesignFile::read(path)?.apply(truck, &path.display().to_string())
    }
}
