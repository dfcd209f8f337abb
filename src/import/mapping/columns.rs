//! A mapping's columns of a table, found by label and checked, and the
//! units a gait column may be given in.

use crate::checks::Checker;
use crate::error::InputError;
use crate::import::table::Table;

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

/// A column a mapping reads has a label of its own and numbers in every row.
pub(super) fn column_checked(
    table: &Table,
    found: usize,
    name: &str,
    error: impl Fn(String) -> InputError,
) -> Result<usize, InputError> {
    // Two columns of one label: which one is meant cannot be told.
    if let Some(again) = table.same_label_after(found) {
        return Err(error(format!(
            "`{name}` labels two columns of {} (line {}: columns {} and {}); rename one",
            table.file,
            table.header_line,
            found + 1,
            again + 1
        )));
    }
    table.require_numbers(found)?;
    Ok(found)
}

/// A column of `table` by label, checked; an error at `span` where the table
/// has none.
pub(super) fn column_of(
    ck: &Checker<'_>,
    table: &Table,
    name: &str,
    span: std::ops::Range<usize>,
    field: &str,
) -> Result<usize, InputError> {
    let found = table.column(name).ok_or_else(|| {
        ck.error(
            span.clone(),
            field,
            format!(
                "`{name}` is not a column of {} (line {}: {})",
                table.file,
                table.header_line,
                table.shown_labels()
            ),
        )
    })?;
    column_checked(table, found, name, |m| ck.error(span.clone(), field, m))
}
