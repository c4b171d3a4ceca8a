//! The key points of a seated study ([`super::seated`]): R (the truck's
//! own struts and seat), O, A, B, C with their seats, on the training
//! scenarios and the held-out roads by the seated path, the seat values of
//! `keypoints.json`, the design files `O.json`, `A.json`, `B.json`,
//! `C.json` with their `seat` blocks, and the seats' section of
//! `keypoints.md`.

use super::campaign::{holdout_row, row_of, spread_rows, TuningStudy};
use super::evaluator::Evaluator;
use super::holdout::{PointRoads, RoadSummary};
use super::keypoints::KeyPoints;
use super::seated::{evaluate_seated_set, SeatedProblem, SEAT_EXTRA_NAMES, SEAT_VARIABLES};
use super::spec::ScenarioSpec;
use crate::error::{Error, Result};
use crate::input::design::Design;
use crate::input::design_file::DesignFile;
use crate::input::truck::{SeatSetting, SeatSpec};
use haulride_optim::ParetoFront;
use serde_json::{json, Map, Value};
use std::fmt::Write;
use std::path::Path;

/// One seated key point.
#[derive(Clone, Debug)]
pub struct SeatedPoint {
    /// `O`, `A`, `B` or `C`.
    pub name: &'static str,
    /// The eight strut values.
    pub design: Design,
    /// The seat's setting.
    pub seat: SeatSetting,
    /// The front row's extras: strokes, seat travel, stop penetration.
    pub extras: Vec<f64>,
}

/// The seated key points with their roads.
#[derive(Clone, Debug)]
pub struct SeatedKeyPoints {
    /// O, A, B, C.
    pub points: Vec<SeatedPoint>,
    /// The truck's own seat (R's).
    pub reference_seat: SeatSetting,
    /// R, O, A, B, C on the training scenarios and the held-out roads.
    pub roads: Vec<PointRoads>,
    /// The seat-travel constraint's allowance (mm).
    pub stop_allowance_mm: f64,
}

/// Seated designs over `spec`'s scenarios (no racing, margin 0), each
/// summarised; a stop request ends the stage. The road inputs are
/// streamed ([`Evaluator::streamed`]): the memory does not grow with the
/// number of roads.
fn seated_summaries(
    p: &SeatedProblem,
    spec: &ScenarioSpec,
    designs: &[(Design, SeatSpec)],
) -> Result<Vec<RoadSummary>> {
    let ev = Evaluator::new(p.evaluator.truck(), spec)?.streamed();
    let outcomes = evaluate_seated_set(&ev, designs, p.stop_allowance_mm(), false, true);
    if crate::stop::requested() {
        return Err(Error::Interrupted("the held-out validation".into()));
    }
    Ok(outcomes
        .iter()
        .map(|o| RoadSummary::of(&ev, &o.outcome))
        .collect())
}

impl SeatedKeyPoints {
    /// The seated key points of `points` (picked on `front`) with R, O, A,
    /// B, C on the training scenarios and the held-out roads.
    pub fn of(
        study: &TuningStudy,
        p: &SeatedProblem,
        points: &KeyPoints,
        front: &ParetoFront,
    ) -> Result<SeatedKeyPoints> {
        let named = [
            ("O", &points.o),
            ("A", &points.a),
            ("B", &points.b),
            ("C", &points.c),
        ];
        let mut out = vec![];
        for (name, m) in named {
            let row = row_of(front, m).ok_or_else(|| {
                Error::Scenario(format!("key point {name} is not a member of the front"))
            })?;
            out.push(SeatedPoint {
                name,
                design: m.x,
                seat: SeatedProblem::setting(&row.x),
                extras: row.evaluation.extras.clone(),
            });
        }
        let mut designs = vec![(points.r.x, p.base.clone())];
        designs.extend(out.iter().map(|q| (q.design, q.seat.applied_to(&p.base))));
        let spec = study.training_spec();
        let train = seated_summaries(p, &spec.holdout(spec.set.seeds.clone()), &designs)?;
        let held = seated_summaries(p, &spec.holdout(study.holdout_seeds.clone()), &designs)?;
        let roads = ["R", "O", "A", "B", "C"]
            .iter()
            .zip(train.into_iter().zip(held))
            .map(|(name, (training, holdout))| PointRoads {
                point: name.to_string(),
                training,
                holdout,
            })
            .collect();
        Ok(SeatedKeyPoints {
            points: out,
            reference_seat: SeatSetting::of(&p.base),
            roads,
            stop_allowance_mm: p.stop_allowance_mm(),
        })
    }

    /// Adds each point's seat (its values by key, its travel and its
    /// `seat` block) to its object of `keypoints.json`; R gets the truck's
    /// own seat.
    pub fn attach(&self, json: &mut Value) {
        if let Some(o) = json.get_mut("R").and_then(|v| v.as_object_mut()) {
            insert_seat(o, &self.reference_seat);
        }
        for p in &self.points {
            if let Some(o) = json.get_mut(p.name).and_then(|v| v.as_object_mut()) {
                for (v, x) in SEAT_VARIABLES.iter().zip([p.seat.f_n_hz, p.seat.zeta]) {
                    o.insert(v.key.to_string(), json!(x));
                }
                for (k, v) in SEAT_EXTRA_NAMES.iter().zip(&p.extras[4..]) {
                    o.insert(k.to_string(), json!(v));
                }
                insert_seat(o, &p.seat);
            }
        }
    }

    /// The `front_holdout` rows: `n` front designs spread along the cabin
    /// objective, each with its eight values, its `seat` block and its
    /// held-out summary.
    pub fn front_holdout(
        study: &TuningStudy,
        p: &SeatedProblem,
        front: &ParetoFront,
        n: usize,
    ) -> Result<Vec<Value>> {
        let rows = spread_rows(front, n);
        if rows.is_empty() {
            return Ok(vec![]);
        }
        let designs: Vec<(Design, SeatSpec)> = rows.iter().map(|r| p.design(&r.x)).collect();
        let spec = study.training_spec().holdout(study.holdout_seeds.clone());
        let held = seated_summaries(p, &spec, &designs)?;
        Ok(designs
            .iter()
            .zip(held)
            .map(|((x, seat), h)| holdout_row(design_file(x, SeatSetting::of(seat)), &h))
            .collect())
    }

    /// Writes `O.json`, `A.json`, `B.json`, `C.json` to `dir`: each point's
    /// eight strut values and `seat` block, a design file `evaluate
    /// --design` and `simulate --design` take.
    pub fn write_design_files(&self, dir: &Path) -> Result<()> {
        for p in &self.points {
            DesignFile::of(&p.design, None, Some(p.seat))
                .write(&dir.join(format!("{}.json", p.name)))?;
        }
        Ok(())
    }

    /// The seats' section of `keypoints.md`.
    pub fn markdown(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "\n## Seats of the key points\n");
        let rule = if self.stop_allowance_mm > 0.0 {
            format!(
                "goes no deeper than {} mm into its end-stop bumpers (`--seat-stop-mm`)",
                self.stop_allowance_mm
            )
        } else {
            "stays off its end stops".to_string()
        };
        let _ = writeln!(
            s,
            "Design files with the seat: O.json, A.json, B.json, C.json \
             (`haulride simulate --design O.json`). R is the truck's own seat. A design is \
             feasible only if its seat {rule} on every training run.\n"
        );
        // R, the truck's own seat, held to the same constraint.
        let r_depth = self
            .roads
            .iter()
            .find(|r| r.point == "R")
            .and_then(|r| r.training.seat)
            .map(|v| v.stop_penetration_mm.max);
        if let Some(depth) = r_depth.filter(|d| *d > self.stop_allowance_mm) {
            let _ = writeln!(
                s,
                "Note: R's own seat goes {depth:.1} mm into its bumpers on the training roads \
                 (allowed: {} mm), so R fails the seat-travel constraint.\n",
                self.stop_allowance_mm
            );
        }
        let names: Vec<&str> = std::iter::once("R")
            .chain(self.points.iter().map(|p| p.name))
            .collect();
        let _ = write!(s, "| Quantity |");
        for n in &names {
            let _ = write!(s, " Point {n} |");
        }
        let _ = writeln!(s);
        let _ = writeln!(s, "|---|{}", "---:|".repeat(names.len()));
        let settings: Vec<SeatSetting> = std::iter::once(self.reference_seat)
            .chain(self.points.iter().map(|p| p.seat))
            .collect();
        let _ = write!(s, "| seat f_n (Hz) |");
        for v in &settings {
            let _ = write!(s, " {:.3} |", v.f_n_hz);
        }
        let _ = writeln!(s);
        let _ = write!(s, "| seat damping ratio (-) |");
        for v in &settings {
            let _ = write!(s, " {:.3} |", v.zeta);
        }
        let _ = writeln!(s);
        type Row = fn(&PointRoads) -> String;
        let rows: [(&str, Row); 4] = [
            ("held-out seat-pan a_w (m/s^2, mean)", |r| {
                format!("{:.3}", r.holdout.cabin_accel_rms_mps2.mean)
            }),
            ("held-out seat travel used (mm, max)", |r| {
                r.holdout
                    .seat
                    .map_or("-".into(), |v| format!("{:.1}", v.travel_used_mm.max))
            }),
            ("held-out end-stop penetration (mm, max)", |r| {
                r.holdout
                    .seat
                    .map_or("-".into(), |v| format!("{:.1}", v.stop_penetration_mm.max))
            }),
            ("held-out roads off the stops", |r| {
                r.holdout.seat.map_or("-".into(), |v| {
                    format!("{}/{}", v.off_stops, r.holdout.scenarios)
                })
            }),
        ];
        for (label, f) in rows {
            let _ = write!(s, "| {label} |");
            for n in &names {
                let v = self.roads.iter().find(|r| r.point == *n).map(f);
                let _ = write!(s, " {} |", v.unwrap_or_else(|| "-".into()));
            }
            let _ = writeln!(s);
        }
        s
    }
}

/// Adds a seat's values and its `seat` block to a point's object.
fn insert_seat(o: &mut Map<String, Value>, seat: &SeatSetting) {
    o.insert(
        "seat".into(),
        serde_json::to_value(seat).unwrap_or_default(),
    );
}

/// A design file's object: the eight strut values by key and the `seat`
/// block.
fn design_file(x: &Design, seat: SeatSetting) -> Map<String, Value> {
    DesignFile::of(x, None, Some(seat)).to_json()
}
