//! The inputs, which feed the chain before its first link: the truck file
//! ([`truck`]), the decision variables being tuned and a design's values
//! ([`design`]) and a design file's ([`design_file`]), the load case ([`load`], docs/model.md Section 5), the
//! driving profile with its manoeuvres ([`manoeuvre`], Section 4) and lists
//! of road seeds ([`seeds`]); [`table`] reads the delimited text (CSV) of
//! measured data and results. Everything downstream (road, model,
//! simulation) is built from these.

pub mod design;
pub mod design_file;
pub mod load;
pub mod manoeuvre;
pub mod seeds;
pub mod table;
pub mod truck;
