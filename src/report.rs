//! Per-sample results as rows of named columns (docs/model.md §7), written as
//! CSV or JSON. Undefined values (an infeasible sample's forces) are empty cells
//! in CSV and `null` in JSON, never NaN.

use std::io::Write;

use serde_json::{Map, Value};

use crate::ligament::Ligament;
use crate::solver::{Equilibrium, SampleSolution};

/// Reads one column's value off a sample.
type ValueFn = Box<dyn Fn(&SampleSolution) -> Option<f64> + Send + Sync>;

/// One output column: its name and how to read it off a sample.
pub struct Column {
    pub name: String,
    value: ValueFn,
}

impl Column {
    fn always(name: &str, f: impl Fn(&SampleSolution) -> f64 + Send + Sync + 'static) -> Self {
        Self {
            name: name.to_string(),
            value: Box::new(move |s| Some(f(s))),
        }
    }

    fn optional(
        name: &str,
        f: impl Fn(&SampleSolution) -> Option<f64> + Send + Sync + 'static,
    ) -> Self {
        Self {
            name: name.to_string(),
            value: Box::new(f),
        }
    }

    /// A column defined only where the sample solved.
    fn solved(name: &str, f: impl Fn(&Equilibrium) -> f64 + Send + Sync + 'static) -> Self {
        Self {
            name: name.to_string(),
            value: Box::new(move |s| s.equilibrium.as_ref().map(&f)),
        }
    }

    /// The value, `None` where undefined (or not finite).
    pub fn value(&self, sample: &SampleSolution) -> Option<f64> {
        (self.value)(sample).filter(|v| v.is_finite())
    }
}

/// The numeric output columns, in output order; `status` follows them.
pub fn columns() -> Vec<Column> {
    let mut cols = vec![
        Column::always("pct", |s| s.pct),
        Column::always("knee_angle_deg", |s| s.flexion_deg),
        Column::solved("x0_mm", |e| e.x0),
        Column::solved("y0_mm", |e| e.y0),
        Column::solved("att_mm", |e| e.att),
        Column::optional("att_target_mm", |s| s.att_target),
        Column::always("hamstring_activation", |s| s.activation),
        Column::optional("min_hamstring_activation", |s| s.min_activation),
        Column::solved("hamstring_force_n", |e| e.hamstring_force),
        Column::solved("quadriceps_activation", |e| e.quadriceps_activation),
        Column::solved("quadriceps_force_n", |e| e.quadriceps_force),
        Column::solved("patellar_tendon_n", |e| e.tendon_tension),
        Column::solved("tf_contact_n", |e| e.tf_contact_force),
        Column::solved("pf_contact_n", |e| e.pf_contact_force),
    ];
    for l in Ligament::ALL {
        let i = l.index();
        cols.push(Column::solved(&format!("{}_n", l.key()), move |e| {
            e.ligament_tensions[i]
        }));
        cols.push(Column::solved(&format!("{}_ap_n", l.key()), move |e| {
            e.ligament_forces[i].x
        }));
    }
    cols.extend([
        Column::solved("tf_contact_x_mm", |e| e.tf_contact_point.x),
        Column::solved("tf_contact_y_mm", |e| e.tf_contact_point.y),
        Column::solved("pf_contact_x_mm", |e| e.patella.contact.x),
        Column::solved("pf_contact_y_mm", |e| e.patella.contact.y),
        Column::solved("hamstring_angle_deg", |e| e.hamstring_angle_deg()),
        Column::solved("tendon_angle_deg", |e| e.tendon_angle_deg()),
        Column::solved("residual", |e| e.residual()),
    ]);
    cols
}

/// Writes the samples as CSV: a header row, then one row per sample.
pub fn write_csv(out: impl Write, samples: &[SampleSolution]) -> std::io::Result<()> {
    write_rows(out, None, &[("", samples)])
}

/// Writes several conditions' samples as one CSV, with a leading `condition`
/// column naming each row's condition.
pub fn write_conditions_csv(
    out: impl Write,
    conditions: &[(&str, &[SampleSolution])],
) -> std::io::Result<()> {
    write_rows(out, Some("condition"), conditions)
}

/// The header, then a row per sample, each led by its group's label when
/// `label` names a leading column.
fn write_rows(
    out: impl Write,
    label: Option<&str>,
    groups: &[(&str, &[SampleSolution])],
) -> std::io::Result<()> {
    let cols = columns();
    let mut w = csv::Writer::from_writer(out);
    let mut header: Vec<&str> = label.into_iter().collect();
    header.extend(cols.iter().map(|c| c.name.as_str()));
    header.push("status");
    w.write_record(&header)?;
    for (group, samples) in groups {
        for s in *samples {
            let mut row: Vec<String> = label.map(|_| group.to_string()).into_iter().collect();
            row.extend(
                cols.iter()
                    .map(|c| c.value(s).map(format_number).unwrap_or_default()),
            );
            row.push(s.status.name().to_string());
            w.write_record(&row)?;
        }
    }
    w.flush()?;
    Ok(())
}

/// The shortest text that reads back as the same number, in exponent form
/// when very small or large (so residuals stay readable).
pub fn format_number(v: f64) -> String {
    format!("{v:?}")
}

/// The samples as JSON: `{"samples": [{COLUMN: number|null, …, "status": …}]}`.
pub fn to_json(samples: &[SampleSolution]) -> Value {
    let cols = columns();
    let rows: Vec<Value> = samples
        .iter()
        .map(|s| {
            let mut m = Map::new();
            for c in &cols {
                m.insert(c.name.clone(), c.value(s).map_or(Value::Null, Value::from));
            }
            m.insert("status".into(), Value::from(s.status.name()));
            Value::Object(m)
        })
        .collect();
    serde_json::json!({ "samples": rows })
}
