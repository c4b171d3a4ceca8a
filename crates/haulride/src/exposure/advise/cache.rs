//! The runs of `advise`, each made once: a cell (design, load, speed,
//! `G_d(n0)`) is run over every seed exactly as [`crate::exposure::run_cell`]
//! runs it, and kept, so the floor and seat-pan searches and the searches
//! of every shift that meet at a cell share its runs.
//!
//! A cell is computed under its own lock: a second search asking for a
//! cell being computed waits for it instead of running it again, so the
//! number of runs does not depend on the thread count or the order the
//! searches run in.

use super::AdviseSpec;
use crate::error::{Error, Result};
use crate::exposure::{combine, hours_to, run_seed};
use rayon::prelude::*;
use std::collections::HashMap;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// Hours to the caution zone's lower bound of one cell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CellHours {
    /// At the cab floor under the seat (dominant axis `k a_w`).
    pub floor_h: f64,
    /// At the seat pan (`None` without a `[seat]`).
    pub pan_h: Option<f64>,
}

/// (design, load, speed bits, `G_d(n0)` bits).
type Key = (usize, usize, u64, u64);

/// The cells run so far.
#[derive(Default)]
pub struct RunCache {
    cells: Mutex<HashMap<Key, Arc<Mutex<Option<CellHours>>>>>,
    runs: AtomicUsize,
}

impl RunCache {
    /// Truck runs made so far (cells x seeds).
    pub fn runs(&self) -> usize {
        self.runs.load(Ordering::SeqCst)
    }

    /// Cells run so far.
    pub fn cells(&self) -> usize {
        self.cells
            .lock()
            .map(|c| {
                c.values()
                    .filter(|v| v.lock().is_ok_and(|v| v.is_some()))
                    .count()
            })
            .unwrap_or(0)
    }

    /// The hours of a cell, run now unless a search ran it already.
    ///
    /// Errors: [`Error::Interrupted`] when a stop was asked for before the
    /// cell ran; those of the runs.
    pub fn hours(
        &self,
        spec: &AdviseSpec,
        design: usize,
        load: usize,
        speed_kmh: f64,
        gd0_m3: f64,
    ) -> Result<CellHours> {
        let key = (design, load, speed_kmh.to_bits(), gd0_m3.to_bits());
        let slot = {
            let mut cells = self
                .cells
                .lock()
                .map_err(|_| Error::Interrupted("advise (a worker failed)".into()))?;
            cells.entry(key).or_default().clone()
        };
        let mut slot = slot
            .lock()
            .map_err(|_| Error::Interrupted("advise (a worker failed)".into()))?;
        if let Some(h) = *slot {
            return Ok(h);
        }
        if crate::stop::requested() {
            return Err(Error::Interrupted("advise".into()));
        }
        let h = run(spec, design, load, speed_kmh, gd0_m3)?;
        self.runs.fetch_add(spec.seeds.len(), Ordering::SeqCst);
        *slot = Some(h);
        Ok(h)
    }
}

/// Runs one cell over every seed (in parallel) and combines the seeds as
/// [`crate::exposure::run_cell`] does.
fn run(
    spec: &AdviseSpec,
    design: usize,
    load: usize,
    speed_kmh: f64,
    gd0_m3: f64,
) -> Result<CellHours> {
    let d = &spec.designs[design];
    let x = &spec.exposure;
    let runs = spec
        .seeds
        .par_iter()
        .map(|&seed| {
            run_seed(
                &d.truck,
                d.bump_stops_m,
                spec.loads[load],
                gd0_m3,
                speed_kmh,
                seed,
                spec.duration_s,
                spec.dt,
                x,
            )
        })
        .collect::<Result<Vec<_>>>()?;
    let (floor, pans): (Vec<_>, Vec<_>) = runs.into_iter().unzip();
    let hours = |k: f64| hours_to(x.rms_lower_mps2, k, x.reference_exposure_h);
    let floor_h = hours(combine(&floor, x).5);
    let pan_h = pans
        .into_iter()
        .collect::<Option<Vec<_>>>()
        .map(|p| hours(combine(&p, x).5));
    Ok(CellHours { floor_h, pan_h })
}
