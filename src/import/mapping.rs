//! The mapping file (TOML): for each gait column kneesim writes, which table
//! and columns make it — a signed sum of columns plus an offset, in a unit
//! (docs/own-data.md explains a mapping line by line). Every error names the
//! mapping file, line and column and the dotted field.

use std::collections::BTreeMap;

use serde::Deserialize;
use toml::Spanned;

use super::table::Table;
use crate::error::InputError;
use crate::gait::{
    CHECK_COLUMNS, HEEL_COLUMNS, KNEE_LOADS_COLUMNS, MARKER_COLUMNS, REQUIRED_COLUMNS,
};
use crate::scenario::checks::{Checker, Point, parse_toml};

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawMapping {
    #[serde(default)]
    description: String,
    /// Table name → what it is.
    tables: BTreeMap<String, RawTable>,
    /// Gait column → how to make it.
    columns: BTreeMap<String, Spanned<RawQuantity>>,
    cycle: RawCycle,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawTable {
    what: String,
    #[serde(default)]
    time_column: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawQuantity {
    table: Spanned<String>,
    sum: Spanned<BTreeMap<String, f64>>,
    #[serde(default)]
    offset: f64,
    #[serde(default)]
    unit: Option<Spanned<String>>,
    #[serde(default)]
    about_mm: Option<Point>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawCycle {
    #[serde(default)]
    heel_strikes_s: Option<Spanned<Vec<f64>>>,
    #[serde(default)]
    contact: Option<RawContact>,
    #[serde(default)]
    toe_off_s: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawContact {
    table: Spanned<String>,
    column: Spanned<String>,
    threshold: Spanned<f64>,
}

/// A table the mapping reads, by the name the command line gives it.
#[derive(Debug, Clone, PartialEq)]
pub struct TableSpec {
    pub name: String,
    pub what: String,
    pub time_column: String,
}

/// One gait column, made from one table's columns: `scale · (Σ wᵢ cᵢ + offset)`
/// in the gait column's SI unit.
#[derive(Debug, Clone, PartialEq)]
pub struct Quantity {
    /// The gait column it makes.
    pub column: String,
    /// The table's position in [`Mapping::tables`].
    pub table: usize,
    /// Each source column's position in the table and its weight.
    pub terms: Vec<(usize, f64)>,
    /// From the mapping's unit to the gait column's.
    pub scale: f64,
    /// Added to the sum, in the mapping's unit.
    pub offset: f64,
    /// The unit as the mapping gives it, for messages.
    pub unit: String,
    /// For the knee moment: the point it is about, in T's axes from the
    /// knee joint centre (m).
    pub about_m: Option<[f64; 2]>,
    /// Where the mapping gives the sum, for messages.
    pub at: crate::error::Location,
}

/// How the cycle is cut.
#[derive(Debug, Clone, PartialEq)]
pub enum Cut {
    /// Heel strikes at these times (s).
    Times([f64; 2]),
    /// Heel strikes where the column rises through the threshold.
    Contact {
        table: usize,
        column: usize,
        threshold: f64,
    },
}

/// A mapping, checked against the tables it reads.
#[derive(Debug, Clone)]
pub struct Mapping {
    pub file: String,
    pub description: String,
    pub tables: Vec<TableSpec>,
    pub quantities: Vec<Quantity>,
    pub cut: Option<Cut>,
    /// Where the contact column is given: to find toe-off too.
    pub contact: Option<(usize, usize, f64)>,
    pub toe_off_s: Option<f64>,
    pub sha256: String,
}

/// Every gait column a mapping may make, in the order kneesim writes them.
pub fn mappable_columns() -> Vec<&'static str> {
    let mut columns: Vec<&str> = Vec::new();
    let all = REQUIRED_COLUMNS
        .iter()
        .map(|(n, _)| *n)
        .chain(CHECK_COLUMNS)
        .chain(KNEE_LOADS_COLUMNS.iter().map(|(n, _)| *n))
        .chain(["ankle_moment_nm"])
        .chain(MARKER_COLUMNS.iter().map(|(n, _)| *n))
        .chain(HEEL_COLUMNS.iter().map(|(n, _)| *n));
    for c in all {
        if c != "pct_stride" && !columns.contains(&c) {
            columns.push(c);
        }
    }
    columns
}

/// The units a gait column's values may be given in, each with its factor
/// to the column's own unit (the first); by the unit its name ends with.
pub fn units_of(column: &str) -> &'static [(&'static str, f64)] {
    const DEG: f64 = 180.0 / std::f64::consts::PI;
    let c = column.to_ascii_lowercase();
    if c.ends_with("_deg") {
        &[("deg", 1.0), ("rad", DEG)]
    } else if c.ends_with("_rad_s2") {
        &[
            ("rad/s²", 1.0),
            ("rad/s^2", 1.0),
            ("deg/s²", 1.0 / DEG),
            ("deg/s^2", 1.0 / DEG),
        ]
    } else if c.ends_with("_m_s2") {
        &[
            ("m/s²", 1.0),
            ("m/s^2", 1.0),
            ("mm/s²", 1e-3),
            ("mm/s^2", 1e-3),
        ]
    } else if c.ends_with("_nm") {
        &[
            ("N·m", 1.0),
            ("N*m", 1.0),
            ("Nm", 1.0),
            ("N·mm", 1e-3),
            ("N*mm", 1e-3),
            ("Nmm", 1e-3),
        ]
    } else if c.ends_with("_n") {
        &[("N", 1.0), ("kN", 1e3)]
    } else {
        &[("m", 1.0), ("mm", 1e-3)]
    }
}

impl Mapping {
    /// Reads a mapping's text and checks it against the tables, given by
    /// name; `file` names it in errors.
    pub fn parse(
        file: &str,
        text: &str,
        tables: &BTreeMap<String, Table>,
    ) -> Result<Self, InputError> {
        let raw: RawMapping = parse_toml(file, text)?;
        let ck = Checker::new(file, text);
        let specs: Vec<TableSpec> = raw
            .tables
            .iter()
            .map(|(name, t)| TableSpec {
                name: name.clone(),
                what: t.what.clone(),
                time_column: t.time_column.clone().unwrap_or_else(|| "time".into()),
            })
            .collect();
        let table_of =
            |name: &Spanned<String>, field: &str| -> Result<(usize, &Table), InputError> {
                let index = specs
                    .iter()
                    .position(|s| &s.name == name.get_ref())
                    .ok_or_else(|| {
                        ck.error(
                            name.span(),
                            field,
                            format!(
                                "no table {:?} in [tables] (it has: {})",
                                name.get_ref(),
                                specs
                                    .iter()
                                    .map(|s| s.name.as_str())
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            ),
                        )
                    })?;
                let table = tables.get(name.get_ref()).ok_or_else(|| {
                    ck.error(
                        name.span(),
                        field,
                        format!(
                            "the table {:?} ({}) was not given: add --table {}=FILE",
                            name.get_ref(),
                            specs[index].what,
                            name.get_ref()
                        ),
                    )
                })?;
                Ok((index, table))
            };
        let column_of = |table: &Table, name: &str, span: std::ops::Range<usize>, field: &str| {
            let found = table.column(name).ok_or_else(|| {
                let mut shown: Vec<&str> =
                    table.columns.iter().map(String::as_str).take(12).collect();
                if table.columns.len() > 12 {
                    shown.push("…");
                }
                ck.error(
                    span.clone(),
                    field,
                    format!(
                        "`{name}` is not a column of {} (line {}: {})",
                        table.file,
                        table.header_line,
                        shown.join(", ")
                    ),
                )
            })?;
            // Two columns of one label: which one is meant cannot be told.
            if let Some(again) = table.same_label_after(found) {
                return Err(ck.error(
                    span,
                    field,
                    format!(
                        "`{name}` labels two columns of {} (line {}: columns {} and {}); rename one",
                        table.file,
                        table.header_line,
                        found + 1,
                        again + 1
                    ),
                ));
            }
            table.require_numbers(found)?;
            Ok::<usize, InputError>(found)
        };
        let mappable = mappable_columns();
        let mut quantities = Vec::new();
        for (column, q) in &raw.columns {
            let field = format!("columns.{column}");
            if !mappable.contains(&column.as_str()) {
                return Err(ck.error(
                    q.span(),
                    &field,
                    format!(
                        "not a gait column kneesim reads; a mapping may make: {}",
                        mappable.join(", ")
                    ),
                ));
            }
            let q_ref = q.get_ref();
            let (table_index, table) = table_of(&q_ref.table, &format!("{field}.table"))?;
            if q_ref.sum.get_ref().is_empty() {
                return Err(ck.error(
                    q_ref.sum.span(),
                    &format!("{field}.sum"),
                    "expected at least one column, as { column = weight }",
                ));
            }
            let mut terms = Vec::new();
            for (name, weight) in q_ref.sum.get_ref() {
                let j = column_of(
                    table,
                    name,
                    q_ref.sum.span(),
                    &format!("{field}.sum.{name}"),
                )?;
                terms.push((j, *weight));
            }
            let units = units_of(column);
            let is_angle = column.ends_with("_deg");
            let (unit, scale) = match &q_ref.unit {
                Some(u) => {
                    let found = units
                        .iter()
                        .find(|(n, _)| n == u.get_ref())
                        .ok_or_else(|| {
                            ck.error(
                                u.span(),
                                &format!("{field}.unit"),
                                format!(
                                    "unknown unit {:?} for {column}: expected one of {}",
                                    u.get_ref(),
                                    units.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
                                ),
                            )
                        })?;
                    if is_angle
                        && let Some(in_degrees) = table.in_degrees
                        && in_degrees != (found.0 == "deg")
                    {
                        return Err(ck.error(
                            u.span(),
                            &format!("{field}.unit"),
                            format!(
                                "the mapping says {}, but {} says inDegrees={} in its header",
                                found.0,
                                table.file,
                                if in_degrees { "yes" } else { "no" }
                            ),
                        ));
                    }
                    (found.0.to_string(), found.1)
                }
                None if is_angle && table.in_degrees.is_some() => {
                    let deg = table.in_degrees == Some(true);
                    let (n, f) = units[usize::from(!deg)];
                    (n.to_string(), f)
                }
                None => {
                    return Err(ck.error(
                        q.span(),
                        &format!("{field}.unit"),
                        format!(
                            "missing unit: expected unit = one of {}{}",
                            units.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", "),
                            if is_angle {
                                " (or a table whose header says inDegrees)"
                            } else {
                                ""
                            }
                        ),
                    ));
                }
            };
            let about_m = match &q_ref.about_mm {
                Some(p) if column != "knee_moment_nm" => {
                    return Err(ck.error(
                        p.span(),
                        &format!("{field}.about-mm"),
                        "only the knee moment (knee_moment_nm) is taken about a point",
                    ));
                }
                Some(p) => {
                    let [x, y] = p.get_ref().get();
                    Some([x / 1000.0, y / 1000.0])
                }
                None => None,
            };
            quantities.push(Quantity {
                column: column.clone(),
                table: table_index,
                terms,
                scale,
                offset: q_ref.offset,
                unit,
                about_m,
                at: ck.location(q_ref.sum.span()),
            });
        }
        // Written in the gait file's order.
        quantities.sort_by_key(|q| mappable.iter().position(|c| *c == q.column));
        let contact = match &raw.cycle.contact {
            Some(c) => {
                let (t, table) = table_of(&c.table, "cycle.contact.table")?;
                let j = column_of(
                    table,
                    c.column.get_ref(),
                    c.column.span(),
                    "cycle.contact.column",
                )?;
                Some((t, j, *c.threshold.get_ref()))
            }
            None => None,
        };
        let cut = match (&raw.cycle.heel_strikes_s, contact) {
            (Some(times), _) => match times.get_ref().as_slice() {
                &[a, b] if a < b => Some(Cut::Times([a, b])),
                _ => {
                    return Err(ck.error(
                        times.span(),
                        "cycle.heel-strikes-s",
                        "expected two times in s, the first before the second: [start, end]",
                    ));
                }
            },
            (None, Some((table, column, threshold))) => Some(Cut::Contact {
                table,
                column,
                threshold,
            }),
            (None, None) => None,
        };
        // A listed table no quantity reads (a table a quantity reads and no
        // --table gives is refused above, at the quantity) is still read, its
        // time column at least, so it too must be given.
        if let Some(missing) = specs.iter().find(|s| !tables.contains_key(&s.name)) {
            return Err(InputError::new(
                crate::error::Location::file(file),
                Some(&format!("tables.{}", missing.name)),
                format!(
                    "the table {:?} ({}) was not given: add --table {}=FILE, or remove it from [tables]",
                    missing.name, missing.what, missing.name
                ),
            ));
        }
        Ok(Self {
            file: file.to_string(),
            description: raw.description,
            tables: specs,
            quantities,
            cut,
            contact,
            toe_off_s: raw.cycle.toe_off_s.map(|t| *t.get_ref()),
            sha256: crate::fingerprint::sha256_hex(text.as_bytes()),
        })
    }

    /// The quantity that makes a gait column, where the mapping has one.
    pub fn quantity(&self, column: &str) -> Option<&Quantity> {
        self.quantities.iter().find(|q| q.column == column)
    }
}

/// The mappings shipped with kneesim, by name: `--mapping NAME` reads one
/// (their files are under scenarios/mappings/).
pub const BUILTIN_MAPPINGS: [(&str, &str, &str); 2] = [
    (
        "rajagopal2015",
        "scenarios/mappings/rajagopal2015.toml",
        include_str!("../../scenarios/mappings/rajagopal2015.toml"),
    ),
    (
        "gait2392",
        "scenarios/mappings/gait2392.toml",
        include_str!("../../scenarios/mappings/gait2392.toml"),
    ),
];

/// A shipped mapping's file (as errors name it) and text, by name.
pub fn builtin_mapping(name: &str) -> Option<(String, &'static str)> {
    BUILTIN_MAPPINGS
        .iter()
        .find(|(n, _, _)| *n == name)
        .map(|(n, file, text)| (format!("{file} ({n}, built in)"), *text))
}
