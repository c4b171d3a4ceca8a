//! The inputs, first link of the chain: the truck file ([`truck`]), the
//! eight strut parameters being tuned ([`design`]), the load case
//! ([`load`]) and the driving profile with its manoeuvres ([`manoeuvre`]);
//! [`table`] reads the delimited text (CSV) of measured data and results.
//! Everything downstream (road, model, simulation) is built from these.

pub mod design;
pub mod load;
pub mod manoeuvre;
pub mod table;
pub mod truck;
