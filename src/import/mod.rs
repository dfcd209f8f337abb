//! `kneesim import`'s work, with no file system: tables an inverse-dynamics
//! pipeline wrote (`table`), a mapping that says which of their columns make
//! each gait column (`mapping`), one cycle cut and resampled (`cycle`), the
//! self-checks that warn with numbers (`checks`), and the gait file written
//! in the knee-loads or the Winter format (docs/model.md §4,
//! docs/own-data.md).

pub mod checks;
pub mod cycle;
pub mod mapping;
pub mod table;

use std::collections::BTreeMap;
use std::fmt::Write as _;

pub use mapping::Mapping;
pub use table::Table;

use crate::error::{InputError, Location};
use crate::gait::{ColumnRange, GaitCycle, GaitFormat, KNEE_LOADS_COLUMNS, REQUIRED_COLUMNS};
use cycle::Events;

/// The samples a cycle is resampled to unless asked otherwise: as many as
/// the built-in data have.
pub const DEFAULT_SAMPLES: usize = 70;

/// What the command line adds to the mapping.
#[derive(Debug, Clone, Default)]
pub struct Options {
    /// Samples in the cycle (default [`DEFAULT_SAMPLES`]).
    pub samples: Option<usize>,
    /// The heel strikes, toe-off or first cycle given instead of the
    /// mapping's.
    pub cycle: cycle::Given,
    /// What the stance foot stands on, for the self-checks.
    pub ground: checks::Ground,
    /// The `#` lines the gait file starts with (provenance).
    pub comments: Vec<String>,
}

/// An imported gait cycle: the file's text, the cycle it reads as, how it
/// was cut, and what the self-checks and the comparisons found.
#[derive(Debug, Clone)]
pub struct Imported {
    pub text: String,
    pub cycle: GaitCycle,
    pub events: Events,
    /// Where the heel strikes came from, as the provenance says it.
    pub cut_by: String,
    pub warnings: Vec<String>,
    /// The mapping's comparisons, with their numbers.
    pub notes: Vec<String>,
}

/// Imports one gait cycle. `tables` are by the names the mapping gives them;
/// `output` names the gait file in the errors of its final check.
pub fn import(
    mapping: &Mapping,
    tables: &BTreeMap<String, Table>,
    options: &Options,
    output: &str,
) -> Result<Imported, InputError> {
    let samples = options.samples.unwrap_or(DEFAULT_SAMPLES);
    if samples < crate::gait::MIN_SAMPLES {
        return Err(InputError::new(
            Location::file(&mapping.file),
            Some("samples"),
            format!(
                "a cycle needs at least {} samples, asked {samples}",
                crate::gait::MIN_SAMPLES
            ),
        ));
    }
    let format = output_format(mapping)?;
    let ordered: Vec<&Table> = mapping.tables.iter().map(|s| &tables[&s.name]).collect();
    let times: Vec<Vec<f64>> = mapping
        .tables
        .iter()
        .zip(&ordered)
        .map(|(s, t)| t.times(&s.time_column))
        .collect::<Result<_, _>>()?;
    let events = cycle::events(mapping, &ordered, &times, options.cycle)?;
    for q in &mapping.quantities {
        check_rows(q, ordered[q.table], &times[q.table], &events, mapping)?;
    }
    let at = cycle::sample_times(&events, samples);
    let resampled = |q: &mapping::Quantity| {
        at.iter()
            .map(|&t| cycle::value_at(q, ordered[q.table], &times[q.table], t, &events))
            .collect::<Result<Vec<f64>, _>>()
    };
    let mut columns: Vec<(String, Vec<f64>)> = Vec::new();
    for q in &mapping.quantities {
        columns.push((q.column.clone(), resampled(q)?));
    }
    check_angle_spans(mapping, &columns)?;
    if let Some(q) = mapping.quantity("knee_moment_nm") {
        let about = about_knee_centre(q, &ordered, &times, &at, &events)?;
        shift_knee_moment(&about, &mut columns);
    }
    let pct: Vec<f64> = (0..samples).map(|k| pct_of(k, samples)).collect();
    let mut notes = Vec::new();
    for q in &mapping.compared {
        let (_, written) = columns
            .iter()
            .find(|(c, _)| *c == q.column)
            .expect("a compared column is written");
        notes.push(comparison(
            q,
            &q.source(mapping, tables),
            written,
            &resampled(q)?,
            &pct,
        ));
    }
    let toe_off = events.toe_off.map(|t| nearest(&at, t));
    let text = gait_text(&options.comments, &pct, toe_off, &columns);
    let cycle = GaitCycle::parse(output, &text)?;
    debug_assert_eq!(cycle.format, format);
    let warnings = checks::run(&cycle, &at, &events, options.ground);
    Ok(Imported {
        text,
        cycle,
        events,
        cut_by: cut_by(mapping, &ordered, options),
        warnings,
        notes,
    })
}

/// Where the heel strikes come from, as the provenance says it.
fn cut_by(mapping: &Mapping, tables: &[&Table], options: &Options) -> String {
    match (options.cycle.heel_strikes, &mapping.cut, &mapping.contact) {
        (Some(_), _, _) => "given on the command line (--heel-strikes)".to_string(),
        (None, Some(mapping::Cut::Times(_)), _) => "the mapping's heel-strikes-s".to_string(),
        (None, _, Some(c)) => format!(
            "where {} of {} rises through {} N{}",
            tables[c.table].columns[c.column],
            tables[c.table].file,
            c.threshold,
            options
                .cycle
                .after
                .map(|a| format!(", the first at or after {a} s"))
                .unwrap_or_default()
        ),
        _ => "nowhere".to_string(),
    }
}

/// A comparison of a written column with another way to make it: by how
/// much they differ over the cycle, and the mapping's note on why.
fn comparison(
    q: &mapping::Quantity,
    source: &str,
    written: &[f64],
    other: &[f64],
    pct: &[f64],
) -> String {
    let unit = mapping::units_of(&q.column)[0].0;
    let differences: Vec<f64> = written.iter().zip(other).map(|(a, b)| b - a).collect();
    let rms = (differences.iter().map(|d| d * d).sum::<f64>() / differences.len() as f64).sqrt();
    let (worst_at, worst) = differences
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
        .map_or((0, 0.0), |(k, d)| (k, *d));
    let peak = written.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let shown = |v: f64| crate::format::round_significant(v, 3).to_string();
    // Within a hundredth of the column's peak, the two agree.
    if rms <= 0.01 * peak {
        // Below a thousandth of the unit, the difference is rounding.
        let within = if rms < 1e-3 {
            "0.001".to_string()
        } else {
            shown(rms)
        };
        return format!(
            "{}: {source} agrees with it within {within} {unit} RMS over the cycle",
            q.column
        );
    }
    format!(
        "{}: {source} differs from it by {} {unit} RMS over the cycle, {} {unit} at {}% (its peak \
         is {} {unit}){}",
        q.column,
        shown(rms),
        shown(worst.abs()),
        crate::format::round_significant(pct[worst_at], 6),
        shown(peak),
        q.note
            .as_deref()
            .map(|n| format!(": {n}"))
            .unwrap_or_default()
    )
}

/// The knee-loads format where the mapping makes the knee's force, else the
/// Winter format; every column of the format must be mapped.
fn output_format(mapping: &Mapping) -> Result<GaitFormat, InputError> {
    let (format, needed): (GaitFormat, Vec<(&str, &str)>) =
        if mapping.quantity(KNEE_LOADS_COLUMNS[3].0).is_some() {
            (GaitFormat::KneeLoads, KNEE_LOADS_COLUMNS.to_vec())
        } else {
            (GaitFormat::Winter, REQUIRED_COLUMNS.to_vec())
        };
    if format == GaitFormat::Winter
        && let Some(q) = KNEE_LOADS_COLUMNS[3..]
            .iter()
            .find_map(|(column, _)| mapping.quantity(column).map(|_| column))
    {
        return Err(InputError::new(
            Location::file(&mapping.file),
            Some(&format!("columns.{q}")),
            format!(
                "[columns.{q}] is a column of the knee-loads format, which needs [columns.{}] too; the Winter format has no such column",
                KNEE_LOADS_COLUMNS[3].0
            ),
        ));
    }
    for (column, what) in needed.into_iter().skip(1) {
        if mapping.quantity(column).is_none() {
            return Err(InputError::new(
                Location::file(&mapping.file),
                Some(&format!("columns.{column}")),
                format!(
                    "missing column: the {} needs [columns.{column}] ({what})",
                    format.name()
                ),
            ));
        }
    }
    Ok(format)
}

/// Every row of a quantity's table that the cycle reads (those from the row
/// at or before the first heel strike to the row at or after the second)
/// gives a value within the gait column's plausible range: a unit slip (rad
/// read as deg, N·mm as N·m) is caught at the row and column it is first
/// seen in. Rows outside the cycle are not read, and not checked.
fn check_rows(
    q: &mapping::Quantity,
    table: &Table,
    times: &[f64],
    events: &Events,
    mapping: &Mapping,
) -> Result<(), InputError> {
    let Some(range) = ColumnRange::of(&q.column) else {
        return Ok(());
    };
    let [start, end] = events.heel_strikes;
    let first = times.partition_point(|&t| t <= start).saturating_sub(1);
    let last = times.partition_point(|&t| t < end).min(times.len() - 1);
    for (i, row) in table.rows.iter().enumerate().take(last + 1).skip(first) {
        let v = cycle::value_at_row(q, row);
        let shown = crate::format::format_number(crate::format::round_significant(v, 6));
        if let Err(m) = range.check(v, &shown) {
            return Err(InputError::new(
                table.location(Some(i), Some(q.terms[0].0)),
                Some(&table.columns[q.terms[0].0]),
                format!(
                    "makes {} = {m} (the mapping {} takes the column in {}, at {})",
                    q.column, mapping.file, q.unit, q.at
                ),
            ));
        }
    }
    Ok(())
}

/// The least a walking knee or shank turns over a cycle (deg): less is an
/// angle in rad read as deg, or a constant column. Walking flexes the knee
/// through some 60° and turns the shank through some 70°.
const LEAST_ANGLE_SPAN_DEG: f64 = 5.0;

fn check_angle_spans(mapping: &Mapping, columns: &[(String, Vec<f64>)]) -> Result<(), InputError> {
    for (column, values) in columns {
        if !column.ends_with("_deg") {
            continue;
        }
        let (min, max) = values
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        if max - min < LEAST_ANGLE_SPAN_DEG {
            let q = mapping
                .quantity(column)
                .expect("a written column is mapped");
            return Err(InputError::new(
                q.at.clone(),
                Some(&format!("columns.{column}")),
                format!(
                    "{column} spans only {:.3}° over the cycle ({:.3}° to {:.3}°), where walking \
                     turns it through tens of degrees: is the column in rad while the mapping \
                     says {}?",
                    max - min,
                    min,
                    max,
                    q.unit
                ),
            ));
        }
    }
    Ok(())
}

/// `Q − K` at each sample (m, in T's axes): the point the knee moment is
/// about, from the knee joint centre K.
fn about_knee_centre(
    q: &mapping::Quantity,
    tables: &[&Table],
    times: &[Vec<f64>],
    at: &[f64],
    events: &Events,
) -> Result<Vec<[f64; 2]>, InputError> {
    match q.about {
        None => Ok(vec![[0.0, 0.0]; at.len()]),
        Some(mapping::About::Fixed(d)) => Ok(vec![d; at.len()]),
        Some(mapping::About::Columns {
            x,
            y,
            scale,
            knee_centre_m: [kx, ky],
        }) => {
            let (table, t) = (tables[q.table], &times[q.table]);
            at.iter()
                .map(|&time| {
                    let value = |j: usize| {
                        cycle::interpolated(table, t, time, events, &table.columns[j], |r| {
                            scale * r[j]
                        })
                    };
                    Ok([value(x)? - kx, value(y)? - ky])
                })
                .collect()
        }
    }
}

/// The knee moment taken about the knee joint centre K, from the point Q it
/// is about (`Q − K` per sample, in T): `M_K = M_Q + (Q − K) × F`.
fn shift_knee_moment(about: &[[f64; 2]], columns: &mut [(String, Vec<f64>)]) {
    let get = |columns: &[(String, Vec<f64>)], name: &str| {
        columns
            .iter()
            .find(|(c, _)| c == name)
            .map(|(_, v)| v.clone())
    };
    // Only the knee-loads format has the forces (and the moment); a Winter
    // file's mapping with a knee moment is refused before this.
    let (Some(fx), Some(fy)) = (
        get(columns, "knee_force_anterior_n"),
        get(columns, "knee_force_proximal_n"),
    ) else {
        return;
    };
    if let Some((_, m)) = columns.iter_mut().find(|(c, _)| c == "knee_moment_nm") {
        for (((m, x), y), d) in m.iter_mut().zip(fx).zip(fy).zip(about) {
            *m += d[0] * y - d[1] * x;
        }
    }
}

/// % of cycle at sample `k` of `samples`, to 3 decimals (a thousandth of
/// a stride is far below what a heel strike's timing tells).
fn pct_of(k: usize, samples: usize) -> f64 {
    (100_000.0 * k as f64 / (samples - 1) as f64).round() / 1000.0
}

/// The position of the time nearest `t`.
fn nearest(times: &[f64], t: f64) -> usize {
    (0..times.len())
        .min_by(|&a, &b| (times[a] - t).abs().total_cmp(&(times[b] - t).abs()))
        .unwrap_or(0)
}

/// The gait file: comments, `pct_stride`, `event` and the mapped columns.
fn gait_text(
    comments: &[String],
    pct: &[f64],
    toe_off: Option<usize>,
    columns: &[(String, Vec<f64>)],
) -> String {
    let mut text = String::new();
    for c in comments {
        let _ = writeln!(text, "{c}");
    }
    let _ = write!(text, "pct_stride,event");
    for (c, _) in columns {
        let _ = write!(text, ",{c}");
    }
    text.push('\n');
    for (k, p) in pct.iter().enumerate() {
        let event = if k == 0 {
            "HCR"
        } else if Some(k) == toe_off {
            "TOR"
        } else {
            ""
        };
        let _ = write!(text, "{},{event}", crate::format::format_number(*p));
        for (_, v) in columns {
            // 12 significant digits: exact to far below any measurement, and
            // free of the last digits' rounding noise.
            let _ = write!(
                text,
                ",{}",
                crate::format::format_number(crate::format::round_significant(v[k], 12))
            );
        }
        text.push('\n');
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A CSV table over 0–1 s, 11 rows: knee 10–60° (a sine), shank 80–120°,
    /// forces in kN, a moment in N·mm about a point 10 mm anterior of the knee.
    fn tables() -> BTreeMap<String, Table> {
        let mut text = String::from("time,knee,leg,fx_kn,fy_kn,m_nmm\n");
        for i in 0..=10 {
            let t = i as f64 / 10.0;
            let s = (std::f64::consts::PI * t).sin();
            text += &format!(
                "{t},{},{},{},{},{}\n",
                10.0 + 50.0 * s,
                80.0 + 40.0 * t,
                0.1,
                -0.5 - s,
                20_000.0 * s
            );
        }
        BTreeMap::from([("t".to_string(), Table::parse("t.csv", &text).unwrap())])
    }

    const MAPPING: &str = r#"
[tables]
t = { what = "a test table" }
[columns.knee_theta_deg]
table = "t"
sum = { knee = 1 }
unit = "deg"
[columns.leg_theta_deg]
table = "t"
sum = { leg = 1 }
unit = "deg"
[columns.knee_force_anterior_n]
table = "t"
sum = { fx_kn = 1 }
unit = "kN"
[columns.knee_force_proximal_n]
table = "t"
sum = { fy_kn = 1 }
unit = "kN"
[columns.knee_moment_nm]
table = "t"
sum = { m_nmm = 1 }
unit = "N·mm"
about-mm = [10, 0]
[cycle]
heel-strikes-s = [0.0, 1.0]
toe-off-s = 0.6
"#;

    #[test]
    fn units_offsets_and_the_moments_point_are_applied_and_the_cycle_resampled() {
        let tables = tables();
        let mapping = Mapping::parse("m.toml", MAPPING, &tables, Default::default()).unwrap();
        let options = Options {
            samples: Some(5),
            ..Options::default()
        };
        let imported = import(&mapping, &tables, &options, "out.csv").unwrap();
        let c = &imported.cycle;
        assert_eq!(c.format, GaitFormat::KneeLoads);
        assert_eq!(
            c.samples.iter().map(|s| s.pct).collect::<Vec<_>>(),
            [0.0, 25.0, 50.0, 75.0, 100.0]
        );
        assert_eq!(c.toe_off_pct, Some(50.0));
        // At 0.25 s, between the rows at 0.2 and 0.3 s.
        let (a, b) = (
            (std::f64::consts::PI * 0.2).sin(),
            (std::f64::consts::PI * 0.3).sin(),
        );
        let s = 0.5 * (a + b);
        let sample = &c.samples[1];
        approx::assert_relative_eq!(sample.knee_angle_deg, 10.0 + 50.0 * s, max_relative = 1e-9);
        let crate::gait::ShankLoad::Knee(k) = sample.load else {
            panic!("knee loads")
        };
        approx::assert_relative_eq!(k.force.x, 100.0, max_relative = 1e-9);
        approx::assert_relative_eq!(k.force.y, -1000.0 * (0.5 + s), max_relative = 1e-9);
        // M_K = M_Q + (Q − K) × F, Q 10 mm anterior: + 0.010 F_y.
        approx::assert_relative_eq!(
            k.moment_nm,
            20.0 * s + 0.010 * k.force.y,
            max_relative = 1e-9
        );
    }

    #[test]
    fn a_cycle_outside_a_table_and_too_few_samples_are_refused() {
        let tables = tables();
        let mapping = Mapping::parse("m.toml", MAPPING, &tables, Default::default()).unwrap();
        let late = Options {
            cycle: cycle::Given {
                heel_strikes: Some([0.5, 1.5]),
                ..Default::default()
            },
            ..Options::default()
        };
        let e = import(&mapping, &tables, &late, "out.csv").unwrap_err();
        assert!(e.message.contains("runs from 0 s to 1 s only"), "{e}");
        assert!(
            e.message.contains("the cycle from 0.5 s to 1.5 s needs"),
            "{e}"
        );
        assert!(e.message.contains("--after"), "{e}");
        let few = Options {
            samples: Some(2),
            ..Options::default()
        };
        assert!(import(&mapping, &tables, &few, "out.csv").is_err());
    }

    /// [`MAPPING`] cut by a contact column instead of given times.
    fn by_contact(column: &str) -> String {
        MAPPING.replace(
            "heel-strikes-s = [0.0, 1.0]\ntoe-off-s = 0.6",
            &format!("contact = {{ table = \"t\", column = {column}, threshold = 100 }}"),
        )
    }

    #[test]
    fn the_contact_column_is_the_first_label_present_or_the_one_given() {
        let tables = tables();
        let text = by_contact(r#"["ground_force_r_vy", "leg", "knee"]"#);
        let m = Mapping::parse("m.toml", &text, &tables, Default::default()).unwrap();
        assert_eq!(m.contact.map(|c| c.column), Some(2));
        let given = mapping::CycleGiven {
            contact_column: Some("knee"),
            ..Default::default()
        };
        let m = Mapping::parse("m.toml", &text, &tables, given).unwrap();
        assert_eq!(m.contact.map(|c| c.column), Some(1));
        let e = Mapping::parse(
            "m.toml",
            &by_contact(r#"["a_vy", "b_vy"]"#),
            &tables,
            Default::default(),
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("a_vy") && e.contains("b_vy"), "{e}");
        assert!(e.contains("--contact-column"), "{e}");
    }

    #[test]
    fn optional_tables_are_given_all_or_none() {
        let mut tables = tables();
        let text = MAPPING.replace(
            "[tables]\n",
            "[tables]\nk = { what = \"the knee\", optional = true }\na = { what = \"the ankle\", optional = true }\n",
        ) + "[columns.knee_marker_x_m]\ntable = \"k\"\nsum = { x = 1 }\nunit = \"m\"\n\
             [columns.ankle_marker_x_m]\ntable = \"a\"\nsum = { x = 1 }\nunit = \"m\"\n";
        let m = Mapping::parse("m.toml", &text, &tables, Default::default()).unwrap();
        assert!(m.quantity("knee_marker_x_m").is_none());
        let marker = Table::parse("k.csv", "time,x\n0,0.1\n1,0.2\n").unwrap();
        tables.insert("k".to_string(), marker);
        let e = Mapping::parse("m.toml", &text, &tables, Default::default())
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("go together, and k was given: add --table a=FILE"),
            "{e}"
        );
    }

    #[test]
    fn a_number_that_is_not_finite_is_refused_where_it_stands() {
        let tables = tables();
        for (from, to, at) in [
            ("sum = { knee = 1 }", "sum = { knee = nan }", "m.toml:6:"),
            ("about-mm = [10, 0]", "about-mm = [inf, 0]", "m.toml:24:"),
        ] {
            let e = Mapping::parse(
                "m.toml",
                &MAPPING.replace(from, to),
                &tables,
                Default::default(),
            )
            .unwrap_err()
            .to_string();
            assert!(e.starts_with(at) && e.contains("finite"), "{e}");
        }
    }
}
