//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::collections::HashMap;
use std::path::Path;

use kneesim::scenario::Scenario;

pub fn substitute() -> Scenario {
    Scenario::load(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios/substitute.toml")
            .as_path(),
    )
    .expect("scenarios/substitute.toml loads")
}

/// A CSV file as rows of column name → cell text.
pub struct Table {
    pub rows: Vec<HashMap<String, String>>,
}

impl Table {
    pub fn read(path: &Path) -> Self {
        let text =
            std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        Self::parse(&text)
    }

    pub fn parse(text: &str) -> Self {
        let mut reader = csv::Reader::from_reader(text.as_bytes());
        let headers = reader.headers().unwrap().clone();
        let rows = reader
            .records()
            .map(|r| {
                let r = r.unwrap();
                headers
                    .iter()
                    .map(str::to_string)
                    .zip(r.iter().map(str::to_string))
                    .collect()
            })
            .collect();
        Self { rows }
    }

    pub fn reference(name: &str) -> Self {
        Self::read(
            &Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("tests/data/reference")
                .join(name),
        )
    }

    /// The number in a cell; `None` for an empty one.
    pub fn number(&self, row: usize, column: &str) -> Option<f64> {
        let cell = self.rows[row]
            .get(column)
            .unwrap_or_else(|| panic!("no column {column}"));
        if cell.is_empty() {
            None
        } else {
            Some(
                cell.parse()
                    .unwrap_or_else(|_| panic!("{column} row {row}: {cell:?} is not a number")),
            )
        }
    }

    pub fn text(&self, row: usize, column: &str) -> &str {
        &self.rows[row][column]
    }
}
