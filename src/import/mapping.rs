//! The mapping file (TOML): for each gait column kneesim writes, which table
//! and columns make it — a signed sum of columns plus an offset, in a unit
//! (docs/own-data.md explains a mapping line by line). Every error names the
//! mapping file, line and column and the dotted field.

use std::collections::BTreeMap;

use toml::Spanned;

mod about;
mod columns;
mod raw;

pub use about::About;
pub use columns::units_of;
use columns::{column_checked, column_of};
use raw::{RawMapping, RawQuantity};

use super::table::Table;
use crate::checks::{Checker, Rule, parse_toml};
use crate::error::InputError;
use crate::gait::{
    CHECK_COLUMNS, HEEL_COLUMNS, KNEE_LOADS_COLUMNS, MARKER_COLUMNS, REQUIRED_COLUMNS,
};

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
    /// For the knee moment: the point it is about, moved to K on import.
    pub about: Option<About>,
    /// For a comparison: why it may differ from the written column.
    pub note: Option<String>,
    /// Where the mapping gives the sum, for messages.
    pub at: crate::error::Location,
}

impl Quantity {
    /// How it reads: `table`'s columns, as a message names them.
    pub fn source(&self, mapping: &Mapping, tables: &BTreeMap<String, Table>) -> String {
        let spec = &mapping.tables[self.table];
        let table = &tables[&spec.name];
        let terms: Vec<String> = self
            .terms
            .iter()
            .map(|&(j, w)| match w {
                1.0 => table.columns[j].clone(),
                -1.0 => format!("−{}", table.columns[j]),
                w => format!("{} × {}", crate::format::format_number(w), table.columns[j]),
            })
            .collect();
        format!("{}'s {}", spec.name, terms.join(" + "))
    }
}

/// How the cycle is cut.
#[derive(Debug, Clone, PartialEq)]
pub enum Cut {
    /// Heel strikes at these times (s).
    Times([f64; 2]),
    /// Heel strikes where the contact column rises through its threshold.
    Contact,
}

/// The column whose rise through a threshold is a heel strike (and whose
/// fall is toe-off).
#[derive(Debug, Clone, PartialEq)]
pub struct Contact {
    /// The table's position in [`Mapping::tables`].
    pub table: usize,
    pub column: usize,
    pub threshold: f64,
}

/// What the command line says of a mapping's cycle.
#[derive(Debug, Clone, Copy, Default)]
pub struct CycleGiven<'a> {
    /// The contact column's label, instead of the mapping's.
    pub contact_column: Option<&'a str>,
    /// The heel strikes are given: the contact column is then read only for
    /// toe-off, where its table is given and has it.
    pub heel_strikes: bool,
}

/// A mapping, checked against the tables it reads.
#[derive(Debug, Clone)]
pub struct Mapping {
    pub file: String,
    pub description: String,
    /// The tables it reads, all given.
    pub tables: Vec<TableSpec>,
    pub quantities: Vec<Quantity>,
    /// Other ways to make a written column, to compare with it.
    pub compared: Vec<Quantity>,
    pub cut: Option<Cut>,
    pub contact: Option<Contact>,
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

impl Mapping {
    /// Reads a mapping's text and checks it against the tables, given by
    /// name; `file` names it in errors.
    pub fn parse(
        file: &str,
        text: &str,
        tables: &BTreeMap<String, Table>,
        given: CycleGiven<'_>,
    ) -> Result<Self, InputError> {
        let raw: RawMapping = parse_toml(file, text)?;
        let ck = Checker::new(file, text);
        let listed: Vec<(TableSpec, bool)> = raw
            .tables
            .iter()
            .map(|(name, t)| {
                let spec = TableSpec {
                    name: name.clone(),
                    what: t.what.clone(),
                    time_column: t.time_column.clone().unwrap_or_else(|| "time".into()),
                };
                (spec, t.optional)
            })
            .collect();
        check_optional_tables(file, &listed, tables)?;
        // The tables read: every listed one that is given, in the listed
        // order (a listed, required table that is not given is refused
        // where it is read, or below).
        let specs: Vec<TableSpec> = listed
            .iter()
            .filter(|(s, _)| tables.contains_key(&s.name))
            .map(|(s, _)| s.clone())
            .collect();
        let skipped = |name: &str| {
            listed
                .iter()
                .any(|(s, optional)| *optional && s.name == name && !tables.contains_key(name))
        };
        let table_of =
            |name: &Spanned<String>, field: &str| -> Result<(usize, &Table), InputError> {
                let Some((spec, _)) = listed.iter().find(|(s, _)| &s.name == name.get_ref()) else {
                    return Err(ck.error(
                        name.span(),
                        field,
                        format!(
                            "no table {:?} in [tables] (it has: {})",
                            name.get_ref(),
                            listed
                                .iter()
                                .map(|(s, _)| s.name.as_str())
                                .collect::<Vec<_>>()
                                .join(", ")
                        ),
                    ));
                };
                let table = tables.get(name.get_ref()).ok_or_else(|| {
                    ck.error(
                        name.span(),
                        field,
                        format!(
                            "the table {:?} ({}) was not given: add --table {}=FILE",
                            name.get_ref(),
                            spec.what,
                            name.get_ref()
                        ),
                    )
                })?;
                let index = specs
                    .iter()
                    .position(|s| &s.name == name.get_ref())
                    .expect("a given table is read");
                Ok((index, table))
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
            if skipped(q.get_ref().table.get_ref()) {
                continue;
            }
            quantities.push(quantity(&ck, column, q, &field, &table_of)?);
        }
        // Written in the gait file's order.
        quantities.sort_by_key(|q| mappable.iter().position(|c| *c == q.column));
        let mut compared = Vec::new();
        for (column, q) in &raw.compare {
            let field = format!("compare.{column}");
            if !raw.columns.contains_key(column) {
                return Err(ck.error(
                    q.span(),
                    &field,
                    format!(
                        "compares {column}, which the mapping does not make ([columns.{column}])"
                    ),
                ));
            }
            if skipped(q.get_ref().table.get_ref())
                || !quantities.iter().any(|w| &w.column == column)
            {
                continue;
            }
            compared.push(quantity(&ck, column, q, &field, &table_of)?);
        }
        let contact = match &raw.cycle.contact {
            None => None,
            // With the heel strikes given, the contact column only marks
            // toe-off, where its table is given and has it.
            Some(c) if given.heel_strikes => match tables.get(c.table.get_ref()) {
                Some(table) if !skipped(c.table.get_ref()) => {
                    if let Some(label) = given.contact_column
                        && table.column(label).is_none()
                    {
                        return Err(InputError::new(
                            table.location(None, None),
                            None,
                            format!(
                                "--contact-column {label}: not a column of {} (line {}: {})",
                                table.file,
                                table.header_line,
                                table.shown_labels()
                            ),
                        ));
                    }
                    let labels = given
                        .contact_column
                        .map_or_else(|| c.column.get_ref().all(), |l| vec![l]);
                    labels
                        .iter()
                        .find_map(|l| table.column(l))
                        .filter(|&j| table.same_label_after(j).is_none())
                        .filter(|&j| table.require_numbers(j).is_ok())
                        .map(|j| {
                            let (t, _) = table_of(&c.table, "cycle.contact.table")?;
                            let threshold =
                                ck.num(&c.threshold, "cycle.contact.threshold", Rule::Finite)?;
                            Ok::<_, InputError>(Contact {
                                table: t,
                                column: j,
                                threshold,
                            })
                        })
                        .transpose()?
                }
                _ => None,
            },
            Some(c) => {
                let (t, table) = table_of(&c.table, "cycle.contact.table")?;
                let threshold = ck.num(&c.threshold, "cycle.contact.threshold", Rule::Finite)?;
                let j = match given.contact_column {
                    Some(label) => table.column(label).ok_or_else(|| {
                        InputError::new(
                            table.location(None, None),
                            Some(label),
                            format!(
                                "--contact-column {label}: not a column of {} ({})",
                                table.file,
                                table.shown_labels()
                            ),
                        )
                    })?,
                    None => {
                        let labels = c.column.get_ref().all();
                        let found = labels.iter().find_map(|l| table.column(l));
                        found.ok_or_else(|| {
                            ck.error(
                                c.column.span(),
                                "cycle.contact.column",
                                format!(
                                    "{} has no column {} (line {}: {}); name the right foot's \
                                     vertical ground force with --contact-column LABEL, or give \
                                     the heel strikes' times with --heel-strikes START,END",
                                    table.file,
                                    labels.join(" or "),
                                    table.header_line,
                                    table.shown_labels()
                                ),
                            )
                        })?
                    }
                };
                let label = table.columns[j].clone();
                column_checked(table, j, &label, |m| {
                    ck.error(c.column.span(), "cycle.contact.column", m)
                })?;
                Some(Contact {
                    table: t,
                    column: j,
                    threshold,
                })
            }
        };
        let cut = match (&raw.cycle.heel_strikes_s, &contact) {
            (Some(times), _) => match times.get_ref().as_slice() {
                &[a, b] if a.is_finite() && b.is_finite() && a < b => Some(Cut::Times([a, b])),
                _ => {
                    return Err(ck.error(
                        times.span(),
                        "cycle.heel-strikes-s",
                        "expected two finite times in s, the first before the second: [start, end]",
                    ));
                }
            },
            (None, Some(_)) if !given.heel_strikes => Some(Cut::Contact),
            _ => None,
        };
        let toe_off_s = ck.optional(
            raw.cycle.toe_off_s.as_ref(),
            "cycle.toe-off-s",
            Rule::Finite,
        )?;
        // A listed, required table nothing reads (a table a quantity reads
        // and no --table gives is refused above, at the quantity) is still
        // read, its time column at least, so it too must be given; but not
        // one only the cycle reads when the heel strikes are given.
        let only_for_the_cycle = |name: &str| {
            raw.cycle
                .contact
                .as_ref()
                .is_some_and(|c| c.table.get_ref() == name)
                && !raw
                    .columns
                    .values()
                    .any(|q| q.get_ref().table.get_ref() == name)
        };
        let needed = |name: &str, optional: bool| {
            let cycle_only_and_cut_by_hand = given.heel_strikes && only_for_the_cycle(name);
            !(optional || cycle_only_and_cut_by_hand)
        };
        if let Some((missing, _)) = listed
            .iter()
            .find(|(s, optional)| needed(&s.name, *optional) && !tables.contains_key(&s.name))
        {
            return Err(InputError::new(
                crate::error::Location::file(file),
                Some(&format!("tables.{}", missing.name)),
                format!(
                    "the table {:?} ({}) was not given: add --table {}=FILE{}",
                    missing.name,
                    missing.what,
                    missing.name,
                    if only_for_the_cycle(&missing.name) {
                        ", or give the heel strikes' times with --heel-strikes START,END"
                    } else {
                        ", or remove it from [tables]"
                    }
                ),
            ));
        }
        Ok(Self {
            file: file.to_string(),
            description: raw.description,
            tables: specs,
            quantities,
            compared,
            cut,
            contact,
            toe_off_s,
            sha256: crate::fingerprint::sha256_hex(text.as_bytes()),
        })
    }

    /// The quantity that makes a gait column, where the mapping has one.
    pub fn quantity(&self, column: &str) -> Option<&Quantity> {
        self.quantities.iter().find(|q| q.column == column)
    }
}

/// The optional tables are given all together or none.
fn check_optional_tables(
    file: &str,
    listed: &[(TableSpec, bool)],
    tables: &BTreeMap<String, Table>,
) -> Result<(), InputError> {
    let optional: Vec<&TableSpec> = listed.iter().filter(|(_, o)| *o).map(|(s, _)| s).collect();
    let given: Vec<&str> = optional
        .iter()
        .filter(|s| tables.contains_key(&s.name))
        .map(|s| s.name.as_str())
        .collect();
    match optional.iter().find(|s| !tables.contains_key(&s.name)) {
        Some(missing) if !given.is_empty() => Err(InputError::new(
            crate::error::Location::file(file),
            Some(&format!("tables.{}", missing.name)),
            format!(
                "the tables {} go together, and {} {} given: add --table {}=FILE ({})",
                optional
                    .iter()
                    .map(|s| s.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
                given.join(", "),
                if given.len() == 1 { "was" } else { "were" },
                missing.name,
                missing.what
            ),
        )),
        _ => Ok(()),
    }
}

/// One `[columns.X]` or `[compare.X]` entry, checked against its table.
fn quantity<'t>(
    ck: &Checker<'_>,
    column: &str,
    q: &Spanned<RawQuantity>,
    field: &str,
    table_of: &impl Fn(&Spanned<String>, &str) -> Result<(usize, &'t Table), InputError>,
) -> Result<Quantity, InputError> {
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
        let at = format!("{field}.sum.{name}");
        let w = ck.num(weight, &at, Rule::Finite)?;
        let j = column_of(ck, table, name, q_ref.sum.span(), &at)?;
        terms.push((j, w));
    }
    let offset = ck
        .optional(
            q_ref.offset.as_ref(),
            &format!("{field}.offset"),
            Rule::Finite,
        )?
        .unwrap_or(0.0);
    let units = units_of(column);
    let is_angle = column.ends_with("_deg");
    let listed = || units.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ");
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
                            listed()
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
        // An OpenSim table whose header says nothing of degrees: the table,
        // not the mapping, is what lacks it.
        None if is_angle && let Some(end) = table.header_end_line => {
            return Err(InputError::new(
                crate::error::Location {
                    file: table.file.clone(),
                    line: Some(end),
                    column: None,
                },
                Some("inDegrees"),
                format!(
                    "its header (lines 1–{end}) does not say whether its angles are in degrees \
                     or radians (no inDegrees line), and {} reads {column} from it without a \
                     unit: add a line inDegrees=yes (or no) before endheader",
                    ck.file
                ),
            ));
        }
        None => {
            return Err(ck.error(
                q.span(),
                &format!("{field}.unit"),
                format!(
                    "missing unit: expected unit = one of {}{}",
                    listed(),
                    if is_angle {
                        " (or a table whose header says inDegrees)"
                    } else {
                        ""
                    }
                ),
            ));
        }
    };
    let about = about::about(ck, column, q_ref, field, table)?;
    Ok(Quantity {
        column: column.to_string(),
        table: table_index,
        terms,
        scale,
        offset,
        unit,
        about,
        note: q_ref.note.clone(),
        at: ck.location(q_ref.sum.span()),
    })
}

/// The labels a mapping's `[cycle] contact` column may have, in the order
/// tried; none where it cuts the cycle otherwise.
pub fn contact_labels(file: &str, text: &str) -> Result<Vec<String>, InputError> {
    let raw: RawMapping = parse_toml(file, text)?;
    Ok(raw
        .cycle
        .contact
        .map(|c| {
            c.column
                .get_ref()
                .all()
                .into_iter()
                .map(str::to_string)
                .collect()
        })
        .unwrap_or_default())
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
