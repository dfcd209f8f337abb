//! The gait cycle: per-sample kinematics and the loads on the shank, read
//! from a CSV file in SI units (docs/model.md §4). Two formats, told apart by
//! the header: the Winter format (the shank's motion and the foot's load on
//! it, `winter`) and the knee-loads format (the resultant on the tibia at the
//! knee, as inverse dynamics gives it, `knee_loads`).
//!
//! Lines starting with `#` are comments. Columns are found by name, in any order;
//! extra columns are ignored.

mod knee_loads;
mod ranges;
mod sample;
mod table;
mod winter;

pub use knee_loads::{KNEE_LOADS_COLUMNS, MARKER_COLUMNS};
pub use ranges::{COLUMN_RANGES, ColumnRange};
pub use sample::{GaitSample, GivenKneeLoad, ShankDynamics, ShankLoad};
pub use table::csv_error;
pub use winter::{CHECK_COLUMNS, REQUIRED_COLUMNS};

use crate::error::{InputError, Location};
use crate::geometry::Vec2;

/// Which of the two formats a gait file is in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GaitFormat {
    Winter,
    KneeLoads,
}

impl GaitFormat {
    /// The format a header is in: the knee-loads format where it has the
    /// column `knee_force_anterior_n`.
    pub fn of_header(names: &csv::StringRecord) -> Self {
        if names.iter().any(|n| n == knee_loads::FORMAT_COLUMN) {
            Self::KneeLoads
        } else {
            Self::Winter
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Self::Winter => "Winter format",
            Self::KneeLoads => "knee-loads format",
        }
    }
}

/// A whole gait cycle, with % of cycle strictly increasing. Two cycles are
/// equal when their data are, wherever they were read from.
#[derive(Debug, Clone)]
pub struct GaitCycle {
    pub samples: Vec<GaitSample>,
    /// % of cycle at toe-off, where an optional `event` column marks it `TOR`.
    pub toe_off_pct: Option<f64>,
    pub format: GaitFormat,
    /// The file the cycle was read from, as errors name it.
    pub file: String,
    /// The 1-based line of the file's header.
    pub header_line: usize,
    /// The SHA-256 of the file's text (for the provenance of results).
    pub sha256: String,
}

/// Optional columns, both or neither: the heel marker, which a model with a
/// gastrocnemius needs (docs/model.md §4.1).
pub const HEEL_COLUMNS: [(&str, &str); 2] = [
    ("heel_x_m", "heel marker X (m)"),
    ("heel_y_m", "heel marker Y (m)"),
];

/// The fewest samples a cycle may have.
pub const MIN_SAMPLES: usize = 3;

impl PartialEq for GaitCycle {
    fn eq(&self, other: &Self) -> bool {
        self.samples == other.samples && self.toe_off_pct == other.toe_off_pct
    }
}

/// Where a header has the columns of its format.
enum Columns {
    Winter(winter::Columns),
    KneeLoads(knee_loads::Columns),
}

/// What every row of either format has: % of cycle, the two angles and the
/// heel marker where given.
struct Common {
    pct: f64,
    knee_angle_deg: f64,
    leg_angle_deg: f64,
    heel_marker: Option<Vec2>,
}

impl GaitCycle {
    /// Parses a gait file's text in either format (picked by its header);
    /// `file` names it in errors.
    pub fn parse(file: &str, text: &str) -> Result<Self, InputError> {
        // The provenance's SHA-256 is the file's own, byte-order mark and all.
        let sha256 = crate::fingerprint::sha256_hex(text.as_bytes());
        let text = crate::checks::without_byte_order_mark(text);
        let (mut reader, header) = table::open(file, text)?;
        let format = GaitFormat::of_header(&header.names);
        let columns = match format {
            GaitFormat::Winter => Columns::Winter(winter::Columns::find(&header)?),
            GaitFormat::KneeLoads => Columns::KneeLoads(knee_loads::Columns::find(&header)?),
        };
        let pct_column = header.require("pct_stride", "% of the gait cycle")?;
        let knee_column = header.require("knee_theta_deg", "knee flexion angle (deg)")?;
        let leg_column = header.require("leg_theta_deg", "shank angle (deg)")?;
        let heel = header.all_or_none(&HEEL_COLUMNS, "the heel marker")?;
        let event_column = header.find("event");
        let mut toe_off_pct = None;
        let mut samples: Vec<GaitSample> = Vec::new();
        for record in reader.records() {
            let record = record.map_err(|e| table::csv_error(file, &e))?;
            let line = table::line_of(&record);
            let common = Common {
                pct: header.cell(&record, line, pct_column)?,
                knee_angle_deg: header.cell(&record, line, knee_column)?,
                leg_angle_deg: header.cell(&record, line, leg_column)?,
                heel_marker: match heel.as_deref() {
                    Some(&[x, y]) => Some(Vec2::new(
                        header.cell(&record, line, x)?,
                        header.cell(&record, line, y)?,
                    )),
                    _ => None,
                },
            };
            let (load, knee_reaction) = match &columns {
                Columns::Winter(c) => c.row(&header, &record, line)?,
                Columns::KneeLoads(c) => (c.row(&header, &record, line)?, None),
            };
            let sample = GaitSample {
                pct: common.pct,
                knee_angle_deg: common.knee_angle_deg,
                leg_angle_deg: common.leg_angle_deg,
                load,
                knee_reaction,
                heel_marker: common.heel_marker,
            };
            if let Some(previous) = samples.last()
                && sample.pct <= previous.pct
            {
                return Err(InputError::new(
                    Location {
                        file: file.to_string(),
                        line: Some(line),
                        column: Some(pct_column + 1),
                    },
                    Some("pct_stride"),
                    format!(
                        "% of cycle must increase from row to row: {} follows {}",
                        sample.pct, previous.pct
                    ),
                ));
            }
            if let (Some(k), Some(a)) = (sample.knee_marker(), sample.ankle_marker())
                && (k - a).norm() == 0.0
            {
                return Err(InputError::new(
                    Location {
                        file: file.to_string(),
                        line: Some(line),
                        column: None,
                    },
                    None,
                    "the knee and ankle markers coincide",
                ));
            }
            if toe_off_pct.is_none() && event_column.and_then(|i| record.get(i)) == Some("TOR") {
                toe_off_pct = Some(sample.pct);
            }
            samples.push(sample);
        }
        if samples.len() < MIN_SAMPLES {
            return Err(InputError::new(
                Location::file(file),
                None,
                format!(
                    "a gait cycle needs at least {MIN_SAMPLES} samples, found {}",
                    samples.len()
                ),
            ));
        }
        Ok(Self {
            samples,
            toe_off_pct,
            format,
            file: file.to_string(),
            header_line: header.line,
            sha256,
        })
    }

    /// Checks that every sample has what a model with a gastrocnemius needs
    /// (docs/model.md §4.1): the heel marker, and in the knee-loads format
    /// also the knee and ankle markers and the ankle moment; the error names
    /// the gait file, its header line and the first missing column.
    pub fn require_heel_marker(&self) -> Result<(), InputError> {
        let missing = if !self.samples.iter().all(|s| s.heel_marker.is_some()) {
            let [(x, what_x), (y, what_y)] = HEEL_COLUMNS;
            Some((
                x,
                format!("the heel marker, columns `{x}` ({what_x}) and `{y}` ({what_y})"),
            ))
        } else if !self.samples.iter().all(|s| s.knee_marker().is_some()) {
            let (x, _) = MARKER_COLUMNS[0];
            Some((
                x,
                format!(
                    "the knee and ankle markers, columns {}",
                    MARKER_COLUMNS
                        .iter()
                        .map(|(n, _)| format!("`{n}`"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            ))
        } else if !self.samples.iter().all(|s| s.ankle_moment().is_some()) {
            Some((
                knee_loads::ANKLE_MOMENT_COLUMN.0,
                format!(
                    "the ankle moment, column `{}` ({})",
                    knee_loads::ANKLE_MOMENT_COLUMN.0,
                    knee_loads::ANKLE_MOMENT_COLUMN.1
                ),
            ))
        } else {
            None
        };
        match missing {
            None => Ok(()),
            Some((column, what)) => Err(InputError::new(
                Location {
                    file: self.file.clone(),
                    line: Some(self.header_line),
                    column: None,
                },
                Some(column),
                format!(
                    "missing column: the gastrocnemius needs {what}, in the gait file \
                     (kneesim import writes them from the knee, ankle and heel tables; \
                     a knee without a gastrocnemius, paper or substitute, needs none)"
                ),
            )),
        }
    }

    pub fn len(&self) -> usize {
        self.samples.len()
    }

    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn header() -> String {
        REQUIRED_COLUMNS
            .iter()
            .map(|(n, _)| *n)
            .collect::<Vec<_>>()
            .join(",")
    }

    fn row(pct: f64) -> String {
        format!("{pct},5,100,0,1,0.3,0,0,1,0.5,1.1,0.1,0,100,0")
    }

    #[test]
    fn parses_rows_and_skips_comments() {
        let text = format!(
            "# a comment\n{}\n{}\n{}\n{}\n",
            header(),
            row(0.0),
            row(1.0),
            row(2.0)
        );
        let cycle = GaitCycle::parse("g.csv", &text).unwrap();
        assert_eq!(cycle.len(), 3);
        assert_eq!(cycle.samples[1].pct, 1.0);
        assert_eq!(cycle.samples[0].knee_reaction, None);
        assert_eq!(cycle.toe_off_pct, None);
    }

    #[test]
    fn missing_column_is_named() {
        let text = format!(
            "{}\n{}\n",
            header().replace(",leg_alpha_rad_s2", ""),
            row(0.0)
        );
        let e = GaitCycle::parse("g.csv", &text).unwrap_err();
        assert_eq!(e.field.as_deref(), Some("leg_alpha_rad_s2"));
        assert!(e.to_string().contains("missing column"), "{e}");
    }

    #[test]
    fn non_numeric_cell_is_located() {
        let bad = row(1.0).replacen("5", "five", 1);
        let text = format!("{}\n{}\n{}\n{}\n", header(), row(0.0), bad, row(2.0));
        let e = GaitCycle::parse("g.csv", &text).unwrap_err();
        assert_eq!(e.location.line, Some(3));
        assert_eq!(e.location.column, Some(2));
        assert_eq!(e.field.as_deref(), Some("knee_theta_deg"));
    }

    #[test]
    fn too_few_samples() {
        let text = format!("{}\n{}\n{}\n", header(), row(0.0), row(1.0));
        let e = GaitCycle::parse("g.csv", &text).unwrap_err();
        assert!(e.to_string().contains("at least 3 samples"), "{e}");
    }

    #[test]
    fn non_increasing_pct() {
        let text = format!("{}\n{}\n{}\n{}\n", header(), row(0.0), row(2.0), row(2.0));
        let e = GaitCycle::parse("g.csv", &text).unwrap_err();
        assert_eq!(e.location.line, Some(4));
        assert!(e.to_string().contains("must increase"), "{e}");
    }

    #[test]
    fn ragged_row() {
        let text = format!("{}\n{}\n1,2\n{}\n", header(), row(0.0), row(2.0));
        let e = GaitCycle::parse("g.csv", &text).unwrap_err();
        assert_eq!(e.location.line, Some(3));
    }

    #[test]
    fn heel_marker_is_optional() {
        let text = format!(
            "# c\n{},heel_y_m,heel_x_m\n{},0.04,1.2\n{},0.05,1.3\n{},0.06,1.4\n",
            header(),
            row(0.0),
            row(1.0),
            row(2.0)
        );
        let cycle = GaitCycle::parse("g.csv", &text).unwrap();
        assert_eq!(cycle.samples[1].heel_marker, Some(Vec2::new(1.3, 0.05)));
        assert_eq!(cycle.require_heel_marker(), Ok(()));
        assert_eq!((cycle.file.as_str(), cycle.header_line), ("g.csv", 2));

        let without = format!("{}\n{}\n{}\n{}\n", header(), row(0.0), row(1.0), row(2.0));
        let cycle = GaitCycle::parse("g.csv", &without).unwrap();
        assert_eq!(cycle.samples[0].heel_marker, None);
        let e = cycle.require_heel_marker().unwrap_err();
        assert_eq!(e.location.file, "g.csv");
        assert_eq!(e.location.line, Some(1));
        assert_eq!(e.field.as_deref(), Some("heel_x_m"));
        assert!(
            e.to_string()
                .starts_with("g.csv:1: `heel_x_m`: missing column"),
            "{e}"
        );
    }

    #[test]
    fn cycles_compare_by_their_data() {
        let text = format!("{}\n{}\n{}\n{}\n", header(), row(0.0), row(1.0), row(2.0));
        let a = GaitCycle::parse("a.csv", &text).unwrap();
        assert_eq!(
            a,
            GaitCycle::parse("b.csv", &format!("# c\n{text}")).unwrap()
        );
        let other = text.replacen("\n1,", "\n1.5,", 1);
        assert_ne!(a, GaitCycle::parse("a.csv", &other).unwrap());
    }

    #[test]
    fn heel_marker_needs_both_columns() {
        for (given, missing) in [("heel_x_m", "heel_y_m"), ("heel_y_m", "heel_x_m")] {
            let text = format!(
                "# c\n# c\n{},{given}\n{},1\n{},1\n{},1\n",
                header(),
                row(0.0),
                row(1.0),
                row(2.0)
            );
            let e = GaitCycle::parse("g.csv", &text).unwrap_err();
            assert_eq!(e.location.file, "g.csv");
            assert_eq!(e.location.line, Some(3));
            assert_eq!(e.field.as_deref(), Some(missing));
            assert!(e.message.contains(&format!("`{given}`")), "{e}");
        }
    }

    #[test]
    fn every_column_has_a_range_and_values_outside_it_are_refused() {
        let columns = REQUIRED_COLUMNS
            .iter()
            .map(|(n, _)| *n)
            .chain(CHECK_COLUMNS)
            .chain(HEEL_COLUMNS.iter().map(|(n, _)| *n));
        for column in columns {
            let r = ColumnRange::of(column).unwrap_or_else(|| panic!("{column} has no range"));
            assert!(
                r.min < 0.0 && r.max > 0.0 || column == "pct_stride",
                "{column}"
            );
        }
        let text = |bad: &str| format!("{}\n{}\n{bad}\n{}\n", header(), row(0.0), row(2.0));
        for (bad, column, says) in [
            (
                row(1.0).replacen(",5,", ",1e300,", 1),
                "knee_theta_deg",
                "no knee flexes so far",
            ),
            (
                row(1.0).replacen(",5,", ",-31,", 1),
                "knee_theta_deg",
                "-30 to 150 deg",
            ),
            (
                row(1.0).replacen(",0.3,", ",300,", 1),
                "leg_com_y_m",
                "is it in mm? the column is in m, so write 0.3",
            ),
            (
                row(1.0).replacen(",5,", ",nan,", 1),
                "knee_theta_deg",
                "expected a finite number, found \"nan\"",
            ),
            (
                row(1.0).replacen(",5,", ",inf,", 1),
                "knee_theta_deg",
                "expected a finite number, found \"inf\"",
            ),
            (
                "1,5,100,0,1,0.3,0,0,1,0.5,1.1,0.1,0,1e9,0".to_string(),
                "leg_ankle_ry_N",
                "1e9 is outside the plausible range of a force on the shank at the ankle, Y (N), -20000 to 20000 N",
            ),
        ] {
            let e = GaitCycle::parse("g.csv", &text(&bad)).unwrap_err();
            assert_eq!(e.location.line, Some(3), "{e}");
            assert_eq!(e.field.as_deref(), Some(column), "{e}");
            assert!(e.message.contains(says), "{e}");
        }
    }

    #[test]
    fn the_built_in_gait_data_lie_within_every_range() {
        let cycle = GaitCycle::parse("w.csv", crate::scenario::builtin::GAIT).unwrap();
        assert_eq!(cycle.len(), 70);
    }

    #[test]
    fn heel_marker_cells_are_checked() {
        let text = format!(
            "{},heel_x_m,heel_y_m\n{},1.2,0.04\n{},1.3,x\n{},1.4,0.06\n",
            header(),
            row(0.0),
            row(1.0),
            row(2.0)
        );
        let e = GaitCycle::parse("g.csv", &text).unwrap_err();
        assert_eq!(e.location.line, Some(3));
        assert_eq!(e.location.column, Some(17));
        assert_eq!(e.field.as_deref(), Some("heel_y_m"));
    }
}
