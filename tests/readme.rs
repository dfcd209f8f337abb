//! The README is the front door: short enough to read at once, pointing at
//! the guide for the rest, and its map of the code names only what exists.
//! (Its examples are run with the guide's, by tests/docs.rs.)

use std::path::Path;

/// The README's budget, in bytes.
const README_BUDGET: usize = 25_000;

fn readme() -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md")).unwrap()
}

#[test]
fn the_readme_stays_within_its_budget() {
    let size = readme().len();
    assert!(
        size <= README_BUDGET,
        "README.md is {size} bytes, over its {README_BUDGET}: move detail to a page of docs/"
    );
}

/// The text of the README's section under `## {title}`, to the next `## `.
fn section<'a>(text: &'a str, title: &str) -> &'a str {
    let heading = format!("\n## {title}\n");
    let start = text
        .find(&heading)
        .unwrap_or_else(|| panic!("README has no section {title:?}"))
        + heading.len();
    let end = text[start..]
        .find("\n## ")
        .map_or(text.len(), |end| start + end);
    &text[start..end]
}

/// The paths in the first column of a markdown table: every `code span` in
/// the cell before the second `|`.
fn first_column_paths(table: &str) -> Vec<String> {
    table
        .lines()
        .filter(|l| l.starts_with("| `"))
        .flat_map(|row| {
            let cell = row.split('|').nth(1).unwrap_or("");
            cell.split('`')
                .skip(1)
                .step_by(2)
                .map(str::to_string)
                .collect::<Vec<_>>()
        })
        .collect()
}

#[test]
fn the_project_layout_names_only_what_exists() {
    let text = readme();
    let paths = first_column_paths(section(&text, "Project layout"));
    assert!(
        paths.len() >= 20,
        "{} paths in the map: {paths:?}",
        paths.len()
    );
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for path in &paths {
        let on_disk = root.join(path);
        assert!(
            on_disk.exists(),
            "README's Project layout names {path}, which does not exist"
        );
        assert_eq!(
            path.ends_with('/'),
            on_disk.is_dir(),
            "README's Project layout: {path} is a folder exactly when it ends with /"
        );
    }
}

#[test]
fn the_readme_points_at_every_page_of_the_guide() {
    let text = readme();
    let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs");
    for entry in std::fs::read_dir(docs).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        if name.ends_with(".md") {
            assert!(
                text.contains(&format!("(docs/{name})")),
                "README links no docs/{name}"
            );
        }
    }
}

#[test]
fn a_table_cell_with_several_paths_names_each() {
    let table = "| path | what |\n|---|---|\n| `src/a.rs`, `src/b/` | x `not/this` |\n";
    assert_eq!(first_column_paths(table), ["src/a.rs", "src/b/"]);
}
