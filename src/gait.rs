//! The gait cycle: per-sample kinematics and the loads the foot puts on the
//! shank, read from a CSV file in SI units (docs/model.md §4).
//!
//! Lines starting with `#` are comments. Columns are found by name, in any order;
//! extra columns are ignored.

mod ranges;

pub use ranges::{COLUMN_RANGES, ColumnRange};

use crate::error::{InputError, Location};
use crate::geometry::Vec2;

/// One sample of the gait cycle, in the gait data's global frame G (X forward,
/// Y up, seen from the right side) and SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitSample {
    /// % of the gait cycle.
    pub pct: f64,
    /// Knee flexion (deg), positive in flexion.
    pub knee_angle_deg: f64,
    /// Shank angle (deg), CCW from +X along the ankle→knee line.
    pub leg_angle_deg: f64,
    /// Shank angular acceleration (rad/s²).
    pub leg_alpha_rad_s2: f64,
    /// Shank centre of mass (m) and its acceleration (m/s²).
    pub com: Vec2,
    pub com_acceleration: Vec2,
    /// Knee and ankle joint centres (m).
    pub knee_marker: Vec2,
    pub ankle_marker: Vec2,
    /// Force (N) and moment (N·m) the foot exerts on the shank at the ankle.
    pub ankle_force: Vec2,
    pub ankle_moment: f64,
    /// The data set's own knee reaction on the shank (N, N·m about the knee
    /// marker), where the file carries it: a check of the loads, not an input.
    pub knee_reaction: Option<(Vec2, f64)>,
    /// The heel marker (m), where the file carries it: the gastrocnemius'
    /// calcaneal insertion is placed from it (docs/model.md §4.1).
    pub heel_marker: Option<Vec2>,
}

/// A whole gait cycle, with % of cycle strictly increasing. Two cycles are
/// equal when their data are, wherever they were read from.
#[derive(Debug, Clone)]
pub struct GaitCycle {
    pub samples: Vec<GaitSample>,
    /// % of cycle at toe-off, where an optional `event` column marks it `TOR`.
    pub toe_off_pct: Option<f64>,
    /// The file the cycle was read from, as errors name it.
    pub file: String,
    /// The 1-based line of the file's header.
    pub header_line: usize,
    /// The SHA-256 of the file's text (for the provenance of results).
    pub sha256: String,
}

/// The columns a gait file must have, with what each is.
pub const REQUIRED_COLUMNS: [(&str, &str); 15] = [
    ("pct_stride", "% of the gait cycle"),
    ("knee_theta_deg", "knee flexion angle (deg)"),
    ("leg_theta_deg", "shank angle (deg)"),
    ("leg_alpha_rad_s2", "shank angular acceleration (rad/s²)"),
    ("leg_com_x_m", "shank centre of mass X (m)"),
    ("leg_com_y_m", "shank centre of mass Y (m)"),
    (
        "leg_com_ax_m_s2",
        "shank centre of mass acceleration X (m/s²)",
    ),
    (
        "leg_com_ay_m_s2",
        "shank centre of mass acceleration Y (m/s²)",
    ),
    ("knee_marker_x_m", "knee joint centre X (m)"),
    ("knee_marker_y_m", "knee joint centre Y (m)"),
    ("ankle_marker_x_m", "ankle joint centre X (m)"),
    ("ankle_marker_y_m", "ankle joint centre Y (m)"),
    ("leg_ankle_rx_N", "force on the shank at the ankle, X (N)"),
    ("leg_ankle_ry_N", "force on the shank at the ankle, Y (N)"),
    (
        "leg_ankle_moment_Nm",
        "moment on the shank at the ankle (N·m)",
    ),
];

/// Optional columns: the data set's own knee reaction on the shank.
pub const CHECK_COLUMNS: [&str; 3] = ["leg_knee_rx_N", "leg_knee_ry_N", "leg_knee_moment_Nm"];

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

impl GaitCycle {
    /// Parses a gait file's text; `file` names it in errors.
    pub fn parse(file: &str, text: &str) -> Result<Self, InputError> {
        let mut reader = csv::ReaderBuilder::new()
            .comment(Some(b'#'))
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes());
        let headers = reader.headers().map_err(|e| csv_error(file, &e))?.clone();
        // The header is the first line that is not a comment.
        let header_line = text
            .lines()
            .position(|l| !l.trim_start().starts_with('#'))
            .map_or(1, |i| i + 1);
        let find = |name: &str| headers.iter().position(|h| h == name);
        let header_location = Location {
            file: file.to_string(),
            line: Some(header_line),
            column: None,
        };
        let mut required = [0usize; 15];
        for (slot, (name, what)) in required.iter_mut().zip(REQUIRED_COLUMNS) {
            *slot = find(name).ok_or_else(|| {
                InputError::new(
                    header_location.clone(),
                    Some(name),
                    format!("missing column: expected a column `{name}` ({what}) in the header"),
                )
            })?;
        }
        let check: Vec<Option<usize>> = CHECK_COLUMNS.iter().map(|n| find(n)).collect();
        let heel = match HEEL_COLUMNS.map(|(name, _)| find(name)) {
            [Some(x), Some(y)] => Some((x, y)),
            [None, None] => None,
            [x, _] => {
                let (given, (missing, what)) = if x.is_some() {
                    (HEEL_COLUMNS[0].0, HEEL_COLUMNS[1])
                } else {
                    (HEEL_COLUMNS[1].0, HEEL_COLUMNS[0])
                };
                return Err(InputError::new(
                    header_location,
                    Some(missing),
                    format!(
                        "missing column: the header has `{given}` but no `{missing}` ({what}); \
                         the heel marker needs both columns, or neither"
                    ),
                ));
            }
        };
        let event_column = find("event");
        let mut toe_off_pct = None;
        let has_check = check.iter().all(Option::is_some);

        let mut samples: Vec<GaitSample> = Vec::new();
        for record in reader.records() {
            let record = record.map_err(|e| csv_error(file, &e))?;
            let line = record.position().map_or(0, |p| p.line() as usize);
            let cell = |index: usize| -> Result<f64, InputError> {
                let raw = record.get(index).unwrap_or("");
                let name = &headers[index];
                let location = Location {
                    file: file.to_string(),
                    line: Some(line),
                    column: Some(index + 1),
                };
                let value: f64 = raw.parse().map_err(|_| {
                    InputError::new(
                        location.clone(),
                        Some(name),
                        format!("expected a number, found {raw:?}"),
                    )
                })?;
                if !value.is_finite() {
                    return Err(InputError::new(
                        location,
                        Some(name),
                        format!("expected a finite number, found {raw:?}"),
                    ));
                }
                if let Some(range) = ColumnRange::of(name) {
                    range
                        .check(value, raw)
                        .map_err(|m| InputError::new(location, Some(name), m))?;
                }
                Ok(value)
            };
            let v: Vec<f64> = required
                .iter()
                .map(|&i| cell(i))
                .collect::<Result<_, _>>()?;
            let knee_reaction = if has_check {
                let c: Vec<f64> = check
                    .iter()
                    .flatten()
                    .map(|&i| cell(i))
                    .collect::<Result<_, _>>()?;
                Some((Vec2::new(c[0], c[1]), c[2]))
            } else {
                None
            };
            let heel_marker = match heel {
                Some((x, y)) => Some(Vec2::new(cell(x)?, cell(y)?)),
                None => None,
            };
            let sample = GaitSample {
                pct: v[0],
                knee_angle_deg: v[1],
                leg_angle_deg: v[2],
                leg_alpha_rad_s2: v[3],
                com: Vec2::new(v[4], v[5]),
                com_acceleration: Vec2::new(v[6], v[7]),
                knee_marker: Vec2::new(v[8], v[9]),
                ankle_marker: Vec2::new(v[10], v[11]),
                ankle_force: Vec2::new(v[12], v[13]),
                ankle_moment: v[14],
                knee_reaction,
                heel_marker,
            };
            if let Some(previous) = samples.last()
                && sample.pct <= previous.pct
            {
                return Err(InputError::new(
                    Location {
                        file: file.to_string(),
                        line: Some(line),
                        column: Some(required[0] + 1),
                    },
                    Some("pct_stride"),
                    format!(
                        "% of cycle must increase from row to row: {} follows {}",
                        sample.pct, previous.pct
                    ),
                ));
            }
            if (sample.knee_marker - sample.ankle_marker).norm() == 0.0 {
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
            file: file.to_string(),
            header_line,
            sha256: crate::fingerprint::sha256_hex(text.as_bytes()),
        })
    }

    /// Checks that every sample has the heel marker, which a model with a
    /// gastrocnemius needs (docs/model.md §4.1); the error names the gait file,
    /// its header line and the missing column.
    pub fn require_heel_marker(&self) -> Result<(), InputError> {
        if self.samples.iter().all(|s| s.heel_marker.is_some()) {
            return Ok(());
        }
        let [(x, what_x), (y, what_y)] = HEEL_COLUMNS;
        Err(InputError::new(
            Location {
                file: self.file.clone(),
                line: Some(self.header_line),
                column: None,
            },
            Some(x),
            format!(
                "missing column: the gastrocnemius needs the heel marker, columns `{x}` \
                 ({what_x}) and `{y}` ({what_y}), in the gait file"
            ),
        ))
    }

    pub fn len(&self) -> usize {
        self.samples.len()
    }

    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }
}

fn csv_error(file: &str, e: &csv::Error) -> InputError {
    let line = e.position().map(|p| p.line() as usize);
    let message = match e.kind() {
        csv::ErrorKind::UnequalLengths {
            expected_len, len, ..
        } => {
            format!("expected {expected_len} fields like the header, found {len}")
        }
        csv::ErrorKind::Utf8 { .. } => "the file is not valid UTF-8".to_string(),
        _ => e.to_string(),
    };
    InputError::new(
        Location {
            file: file.to_string(),
            line,
            column: None,
        },
        None,
        message,
    )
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
