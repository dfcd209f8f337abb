//! The tables an inverse-dynamics pipeline writes: OpenSim's `.mot` and
//! `.sto` (a header of `key=value` lines ended by `endheader`, then a
//! tab-separated table with a `time` column; an older tool's SIMM motion
//! header, in degrees), and plain CSV (`#` comment lines, then a header
//! row; quoted fields). Every cell must be a finite number; errors
//! name the file, line and column.

use crate::checks::without_byte_order_mark;
use crate::error::{InputError, Location};

/// A table of numbers by column, one row per time. A column may hold text
/// (an event label) as long as nothing reads it: the columns a mapping
/// reads are checked by [`Table::require_numbers`].
#[derive(Debug, Clone)]
pub struct Table {
    /// The file, as errors name it.
    pub file: String,
    pub columns: Vec<String>,
    /// `rows[i][j]`: row i, column j; 0 where the cell is not a finite
    /// number (listed in `not_numbers`).
    pub rows: Vec<Vec<f64>>,
    /// The cells that are not finite numbers: row, column and text, in order.
    pub not_numbers: Vec<(usize, usize, String)>,
    /// The 1-based line of each row.
    pub lines: Vec<usize>,
    /// The 1-based line of the column labels.
    pub header_line: usize,
    /// The 1-based line of an OpenSim table's `endheader`.
    pub header_end_line: Option<usize>,
    /// Whether its angles are in degrees: OpenSim's `inDegrees` header
    /// entry, or a SIMM motion header (always degrees), where it has one.
    pub in_degrees: Option<bool>,
    /// The SHA-256 of the file's text.
    pub sha256: String,
}

impl Table {
    /// Reads a table's text: an OpenSim table where a line `endheader` ends
    /// its header, else CSV (by the `csv` crate: quoted fields, `#` comment
    /// lines).
    pub fn parse(file: &str, text: &str) -> Result<Self, InputError> {
        let body = without_byte_order_mark(text);
        let lines: Vec<&str> = body.lines().collect();
        let end = lines.iter().position(|l| l.trim() == "endheader");
        let (records, in_degrees) = match end {
            Some(end) => (
                opensim_records(&lines, end + 1),
                opensim_in_degrees(file, &lines[..end])?,
            ),
            None => (csv_records(file, body)?, None),
        };
        let mut records = records.into_iter();
        let Some((header_line, columns)) = records.next() else {
            return Err(InputError::new(
                Location::file(file),
                None,
                "no column labels: the table is empty",
            ));
        };
        let mut rows = Vec::new();
        let mut row_lines = Vec::new();
        let mut not_numbers = Vec::new();
        for (line, cells) in records {
            if cells.len() != columns.len() {
                return Err(InputError::new(
                    Location {
                        file: file.to_string(),
                        line: Some(line),
                        column: None,
                    },
                    None,
                    format!(
                        "expected {} fields like the column labels, found {}",
                        columns.len(),
                        cells.len()
                    ),
                ));
            }
            let row = cells
                .iter()
                .enumerate()
                .map(|(j, raw)| match raw.parse::<f64>() {
                    Ok(v) if v.is_finite() => v,
                    _ => {
                        not_numbers.push((rows.len(), j, raw.clone()));
                        0.0
                    }
                })
                .collect::<Vec<f64>>();
            rows.push(row);
            row_lines.push(line);
        }
        if rows.len() < 2 {
            return Err(InputError::new(
                Location::file(file),
                None,
                format!("a table needs at least 2 rows, found {}", rows.len()),
            ));
        }
        Ok(Self {
            file: file.to_string(),
            columns,
            rows,
            lines: row_lines,
            not_numbers,
            header_line,
            header_end_line: end.map(|e| e + 1),
            in_degrees,
            sha256: crate::fingerprint::sha256_hex(text.as_bytes()),
        })
    }

    /// The column labels as a message lists them: the first twelve.
    pub fn shown_labels(&self) -> String {
        let mut shown: Vec<&str> = self.columns.iter().map(String::as_str).take(12).collect();
        if self.columns.len() > 12 {
            shown.push("…");
        }
        shown.join(", ")
    }

    /// Checks that every cell of a column is a finite number; the error
    /// names the first that is not.
    pub fn require_numbers(&self, column: usize) -> Result<(), InputError> {
        match self.not_numbers.iter().find(|(_, j, _)| *j == column) {
            None => Ok(()),
            Some((row, j, raw)) => Err(InputError::new(
                self.location(Some(*row), Some(*j)),
                Some(&self.columns[*j]),
                format!(
                    "expected a finite number, found {}",
                    crate::error::quoted(raw)
                ),
            )),
        }
    }

    /// The position of a column, by label.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }

    /// The position of another column after `first` with `first`'s label:
    /// where there is one, which of the two a label means cannot be told.
    pub fn same_label_after(&self, first: usize) -> Option<usize> {
        let label = &self.columns[first];
        (first + 1..self.columns.len()).find(|&j| &self.columns[j] == label)
    }

    /// A location in the table: a row's line and a column, 1-based.
    pub fn location(&self, row: Option<usize>, column: Option<usize>) -> Location {
        Location {
            file: self.file.clone(),
            line: Some(row.map_or(self.header_line, |r| self.lines[r])),
            column: column.map(|c| c + 1),
        }
    }

    /// The times of the rows, from the column `time`, checked to increase.
    pub fn times(&self, time_column: &str) -> Result<Vec<f64>, InputError> {
        let j = self.column(time_column).ok_or_else(|| {
            InputError::new(
                self.location(None, None),
                Some(time_column),
                format!(
                    "missing column: expected a time column `{time_column}` (s) among the column labels"
                ),
            )
        })?;
        if let Some(again) = self.same_label_after(j) {
            return Err(InputError::new(
                self.location(None, None),
                Some(time_column),
                format!(
                    "two columns are labelled `{time_column}` (columns {} and {}): which is the time cannot be told; rename one",
                    j + 1,
                    again + 1
                ),
            ));
        }
        self.require_numbers(j)?;
        let times: Vec<f64> = self.rows.iter().map(|r| r[j]).collect();
        for i in 1..times.len() {
            if times[i] <= times[i - 1] {
                return Err(InputError::new(
                    self.location(Some(i), Some(j)),
                    Some(time_column),
                    format!(
                        "time must increase from row to row: {} follows {}",
                        times[i],
                        times[i - 1]
                    ),
                ));
            }
        }
        Ok(times)
    }
}

/// The labels and rows of an OpenSim table after its header: tab-separated,
/// or separated by runs of spaces where the labels hold no tab (older
/// tools); blank lines skipped. Each with its 1-based line.
fn opensim_records(lines: &[&str], first: usize) -> Vec<(usize, Vec<String>)> {
    let mut numbered = lines
        .iter()
        .enumerate()
        .skip(first)
        .filter(|(_, l)| !l.trim().is_empty());
    let Some((i, header)) = numbered.next() else {
        return Vec::new();
    };
    let by_tabs = header.contains('\t');
    let split = |line: &str| -> Vec<String> {
        if by_tabs {
            line.split('\t').map(|c| c.trim().to_string()).collect()
        } else {
            line.split_whitespace().map(str::to_string).collect()
        }
    };
    std::iter::once((i + 1, split(header)))
        .chain(numbered.map(|(i, l)| (i + 1, split(l))))
        .collect()
}

/// The labels and rows of a CSV table, `#` lines and blank lines skipped,
/// each with its 1-based line.
fn csv_records(file: &str, text: &str) -> Result<Vec<(usize, Vec<String>)>, InputError> {
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let lines: Vec<&str> = text.lines().collect();
    reader
        .records()
        // A line of spaces is a blank line, not a row of one empty cell (a
        // row of empty cells, `,,,`, is a row, refused where it is read).
        .filter(|r| !r.as_ref().is_ok_and(|r| r.len() == 1 && r[0].is_empty()))
        .map(|r| {
            let r = r.map_err(|e| crate::gait::csv_error(file, &e))?;
            let read_from = r.position().map_or(1, |p| p.line() as usize);
            Ok((
                first_record_line(&lines, read_from),
                r.iter().map(str::to_string).collect(),
            ))
        })
        .collect()
}

/// The `csv` crate reports the line it began reading a record at, before
/// the comment and blank lines it skipped: the record's own line is the
/// first after those.
fn first_record_line(lines: &[&str], read_from: usize) -> usize {
    (read_from..=lines.len())
        .find(|&l| {
            let line = lines[l - 1];
            !line.starts_with('#') && !line.trim().is_empty()
        })
        .unwrap_or(read_from)
}

/// `inDegrees=yes|no` of an OpenSim header, where it has one.
/// A SIMM motion file (the header of OpenSim's older tools) has no
/// `inDegrees`: its angles are in degrees.
fn opensim_in_degrees(file: &str, header: &[&str]) -> Result<Option<bool>, InputError> {
    let simm = header.iter().any(|l| {
        l.trim_start_matches(['#', ' '])
            .starts_with("SIMM Motion File Header")
    });
    for (i, line) in header.iter().enumerate() {
        if let Some((key, value)) = line.split_once('=')
            && key.trim() == "inDegrees"
        {
            return match value.trim() {
                "yes" => Ok(Some(true)),
                "no" => Ok(Some(false)),
                other => Err(InputError::new(
                    Location {
                        file: file.to_string(),
                        line: Some(i + 1),
                        column: None,
                    },
                    Some("inDegrees"),
                    format!("expected yes or no, found {other:?}"),
                )),
            };
        }
    }
    Ok(simm.then_some(true))
}

#[cfg(test)]
mod tests {
    use super::*;

    const MOT: &str = "ik\nversion=1\nnRows=3\nnColumns=3\ninDegrees=yes\nendheader\n\
                       time\tknee_angle_r\tankle_angle_r\n\
                       0.0\t1.5\t-2\n0.01\t2.5\t-3\n0.02\t3.5\t-4\n";

    #[test]
    fn reads_an_opensim_table() {
        let t = Table::parse("a.mot", MOT).unwrap();
        assert_eq!(t.columns, ["time", "knee_angle_r", "ankle_angle_r"]);
        assert_eq!(t.in_degrees, Some(true));
        assert_eq!(t.rows[1], [0.01, 2.5, -3.0]);
        assert_eq!((t.header_line, t.lines[0]), (7, 8));
        assert_eq!(t.times("time").unwrap(), [0.0, 0.01, 0.02]);
    }

    #[test]
    fn reads_an_opensim_table_separated_by_spaces() {
        let t = Table::parse("a.mot", &MOT.replace('\t', "   ")).unwrap();
        assert_eq!(t.columns, ["time", "knee_angle_r", "ankle_angle_r"]);
        assert_eq!(t.rows[1], [0.01, 2.5, -3.0]);
    }

    #[test]
    fn two_time_columns_are_refused() {
        let t = Table::parse("a.csv", "time,fy,time\n0,1,0\n0.5,2,0.5\n").unwrap();
        let e = t.times("time").unwrap_err().to_string();
        assert!(e.contains("(columns 1 and 3)"), "{e}");
    }

    #[test]
    fn a_byte_order_mark_is_not_part_of_the_first_column() {
        let t = Table::parse("a.csv", "\u{feff}time,fy\n0,1\n0.5,2\n").unwrap();
        assert_eq!(t.column("time"), Some(0));
    }

    #[test]
    fn reads_csv_with_comments() {
        let t = Table::parse("a.csv", "# x\ntime,fy\n0,1\n0.5,2\n").unwrap();
        assert_eq!(t.in_degrees, None);
        assert_eq!(t.column("fy"), Some(1));
        assert_eq!(t.lines, [3, 4]);
    }

    #[test]
    fn csv_lines_count_the_comments_between_rows() {
        let t = Table::parse("a.csv", "# x\ntime,fy\n0,1\n# y\n  \n0.5,2\n").unwrap();
        assert_eq!(t.header_line, 2);
        assert_eq!(t.lines, [3, 6]);
    }

    #[test]
    fn a_row_of_empty_cells_is_a_row_and_is_refused_where_read() {
        let t = Table::parse("a.csv", "time,fy\n0,1\n,\n0.5,2\n").unwrap();
        assert_eq!(t.lines, [2, 3, 4]);
        let e = t.require_numbers(1).unwrap_err();
        assert_eq!(e.location.line, Some(3), "{e}");
    }

    #[test]
    fn csv_fields_may_be_quoted() {
        let t = Table::parse("a.csv", "\"time\",\"force, vertical\"\n0,\"1\"\n0.5,2\n").unwrap();
        assert_eq!(t.column("force, vertical"), Some(1));
        assert_eq!(t.rows, [[0.0, 1.0], [0.5, 2.0]]);
    }

    #[test]
    fn a_simm_motion_header_means_degrees() {
        let simm = "Coordinates\nnRows=1\nnColumns=2\n\nSIMM Motion File Header:\nendheader\ntime\tknee_angle_r\n0\t30\n0.01\t31\n";
        let t = Table::parse("old.mot", simm).unwrap();
        assert_eq!(t.in_degrees, Some(true));
        assert_eq!(t.header_end_line, Some(6));
    }

    #[test]
    fn bad_cells_are_located() {
        let t = Table::parse("a.mot", &MOT.replace("2.5", "x")).unwrap();
        t.require_numbers(2).unwrap();
        let e = t.require_numbers(1).unwrap_err();
        assert_eq!(
            e.to_string(),
            "a.mot:9:2: `knee_angle_r`: expected a finite number, found \"x\""
        );
        let e = Table::parse("a.mot", &MOT.replace("0.01\t2.5\t-3", "0.01\t2.5")).unwrap_err();
        assert_eq!(e.location.line, Some(9));
        let e =
            Table::parse("a.mot", &MOT.replace("inDegrees=yes", "inDegrees=maybe")).unwrap_err();
        assert_eq!(e.location.line, Some(5));
        let t = Table::parse("a.mot", &MOT.replace("0.02\t", "0.01\t")).unwrap();
        let e = t.times("time").unwrap_err();
        assert_eq!(e.location.line, Some(10));
        assert!(e.message.contains("must increase"), "{e}");
    }
}
