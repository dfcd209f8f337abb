//! A mapping file as TOML gives it, before any check: what `serde` reads.

use std::collections::BTreeMap;

use serde::Deserialize;
use toml::Spanned;

use crate::checks::{Num, Point};

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub(super) struct RawMapping {
    #[serde(default)]
    pub(super) description: String,
    /// Table name → what it is.
    pub(super) tables: BTreeMap<String, RawTable>,
    /// Gait column → how to make it.
    pub(super) columns: BTreeMap<String, Spanned<RawQuantity>>,
    /// Gait column → another way to make it, which the import compares with
    /// the column it writes.
    #[serde(default)]
    pub(super) compare: BTreeMap<String, Spanned<RawQuantity>>,
    pub(super) cycle: RawCycle,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub(super) struct RawTable {
    pub(super) what: String,
    #[serde(default)]
    pub(super) time_column: Option<String>,
    /// Given or not: the columns it makes are written only where it is. The
    /// optional tables of a mapping are given all together or none.
    #[serde(default)]
    pub(super) optional: bool,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub(super) struct RawQuantity {
    pub(super) table: Spanned<String>,
    pub(super) sum: Spanned<BTreeMap<String, Num>>,
    #[serde(default)]
    pub(super) offset: Option<Num>,
    #[serde(default)]
    pub(super) unit: Option<Spanned<String>>,
    #[serde(default)]
    pub(super) about_mm: Option<Point>,
    #[serde(default)]
    pub(super) about_columns: Option<Spanned<RawAboutColumns>>,
    #[serde(default)]
    pub(super) knee_centre_mm: Option<Point>,
    /// For a comparison: why the two may differ, said with the difference.
    #[serde(default)]
    pub(super) note: Option<String>,
}

/// The point a moment is about, read per row from two columns of its table.
#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub(super) struct RawAboutColumns {
    pub(super) x: Spanned<String>,
    pub(super) y: Spanned<String>,
    pub(super) unit: Spanned<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub(super) struct RawCycle {
    #[serde(default)]
    pub(super) heel_strikes_s: Option<Spanned<Vec<f64>>>,
    #[serde(default)]
    pub(super) contact: Option<RawContact>,
    #[serde(default)]
    pub(super) toe_off_s: Option<Num>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub(super) struct RawContact {
    pub(super) table: Spanned<String>,
    /// A label, or labels to try in order: the first the table has is used.
    pub(super) column: Spanned<Labels>,
    pub(super) threshold: Num,
}

#[derive(Deserialize)]
#[serde(untagged)]
pub(super) enum Labels {
    One(String),
    Many(Vec<String>),
}

impl Labels {
    pub(super) fn all(&self) -> Vec<&str> {
        match self {
            Self::One(l) => vec![l.as_str()],
            Self::Many(ls) => ls.iter().map(String::as_str).collect(),
        }
    }
}
