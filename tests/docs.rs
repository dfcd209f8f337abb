//! The guide's examples run: every command example with its output in
//! README.md and docs/*.md is what the command prints, so that no quoted
//! result can drift from the code (docs/README.md, *Examples that run*).
//!
//! - A ```` ```console ```` block is run by trycmd: its `$ kneesim …` lines are
//!   run from the checkout's root and what follows each must be what it prints
//!   (standard output and error together), `...` and `[..]` eliding.
//! - A slow command's block follows a `<!-- output of: kneesim ARGS -->` line
//!   and a ```` ```text ```` fence: its lines must be lines the command prints,
//!   in order. Each such command runs once, however many blocks quote it; a
//!   calibration is given a temporary `--out`.
//!
//! Links between the pages must lead to a page and a heading that exist.

mod common;

use std::collections::{BTreeSet, HashMap};
use std::path::{Path, PathBuf};

use common::{kneesim, stderr, stdout};

const MARK: &str = "<!-- output of: kneesim ";

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// README.md and every page of docs/, as paths relative to the root.
fn pages() -> Vec<PathBuf> {
    let mut pages = vec![PathBuf::from("README.md")];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(root().join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .map(|p| p.strip_prefix(root()).unwrap().to_path_buf())
        .collect();
    docs.sort();
    pages.extend(docs);
    pages
}

fn read(page: &Path) -> String {
    std::fs::read_to_string(root().join(page)).unwrap_or_else(|e| panic!("{}: {e}", page.display()))
}

#[test]
fn every_console_example_prints_what_it_shows() {
    let cases = trycmd::TestCases::new();
    cases.register_bin("kneesim", trycmd::cargo::cargo_bin!("kneesim"));
    for page in pages() {
        cases.case(root().join(page));
    }
}

/// Each marked command with the lines of the block after it.
fn marked_blocks(page: &Path, text: &str) -> Vec<(Vec<String>, Vec<String>)> {
    let mut blocks = Vec::new();
    let mut lines = text.lines();
    while let Some(line) = lines.next() {
        let Some(rest) = line.strip_prefix(MARK) else {
            continue;
        };
        let command = rest.trim_end_matches("-->").trim();
        let args = command
            .split_whitespace()
            .map(|a| a.replace('\'', ""))
            .collect();
        assert_eq!(
            lines.next().map(str::trim),
            Some("```text"),
            "{}: `{command}`: a ```text block follows the mark",
            page.display()
        );
        let block: Vec<String> = lines
            .by_ref()
            .take_while(|l| l.trim() != "```")
            .map(str::to_string)
            .collect();
        assert!(
            !block.is_empty(),
            "{}: `{command}`: an empty block checks nothing",
            page.display()
        );
        blocks.push((args, block));
    }
    blocks
}

#[test]
fn every_marked_result_block_is_what_its_command_prints() {
    let blocks: Vec<(PathBuf, Vec<String>, Vec<String>)> = pages()
        .into_iter()
        .flat_map(|page| {
            let text = read(&page);
            marked_blocks(&page, &text)
                .into_iter()
                .map(move |(args, block)| (page.clone(), args, block))
        })
        .collect();
    // The study's slow results: three calibrations and three robustness
    // runs, quoted on the calibration, beyond and robustness pages.
    let commands: BTreeSet<&Vec<String>> = blocks.iter().map(|(_, args, _)| args).collect();
    assert!(
        commands.len() >= 6,
        "{} marked commands: {commands:?}",
        commands.len()
    );
    let dir = std::env::temp_dir().join(format!("kneesim-docs-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut printed_by: HashMap<Vec<String>, String> = HashMap::new();
    for (i, (page, args, block)) in blocks.into_iter().enumerate() {
        let printed = printed_by.entry(args.clone()).or_insert_with(|| {
            let mut args = args.clone();
            if args[0] == "calibrate" {
                let out = dir.join(format!("fit-{i}.toml"));
                args.extend(["--out".into(), out.display().to_string()]);
            }
            let args: Vec<&str> = args.iter().map(String::as_str).collect();
            let o = kneesim(&args);
            assert!(
                o.status.success(),
                "kneesim {}: {}",
                args.join(" "),
                stderr(&o)
            );
            stdout(&o)
        });
        let mut printed_lines = printed.lines().map(str::trim_end);
        for line in block.iter().filter(|l| !l.starts_with("$ ")) {
            assert!(
                printed_lines.any(|p| p == line.trim_end()),
                "{}: kneesim {}: the line\n{line}\nis not printed (in order); it printed\n{printed}",
                page.display(),
                args.join(" ")
            );
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The anchor GitHub gives a heading: lower case, spaces as hyphens, other
/// punctuation dropped.
fn anchor(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// The anchors of a page's headings, outside code blocks.
fn anchors(text: &str) -> BTreeSet<String> {
    let mut in_code = false;
    let mut set = BTreeSet::new();
    for line in text.lines() {
        if line.starts_with("```") {
            in_code = !in_code;
        } else if !in_code && line.starts_with('#') {
            set.insert(anchor(line.trim_start_matches('#')));
        }
    }
    set
}

/// The targets of a page's markdown links `](target)`, outside code blocks.
fn link_targets(text: &str) -> Vec<String> {
    let mut in_code = false;
    let mut targets = Vec::new();
    for line in text.lines() {
        if line.starts_with("```") {
            in_code = !in_code;
            continue;
        }
        if in_code {
            continue;
        }
        let mut rest = line;
        while let Some(start) = rest.find("](") {
            let after = &rest[start + 2..];
            let Some(end) = after.find(')') else { break };
            targets.push(after[..end].to_string());
            rest = &after[end..];
        }
    }
    targets
}

#[test]
fn every_link_between_the_pages_leads_somewhere() {
    let mut checked = 0;
    for page in pages() {
        let text = read(&page);
        for target in link_targets(&text) {
            if target.starts_with("http://") || target.starts_with("https://") {
                continue;
            }
            let (file, fragment) = match target.split_once('#') {
                Some((file, fragment)) => (file, Some(fragment)),
                None => (target.as_str(), None),
            };
            let linked = if file.is_empty() {
                page.clone()
            } else {
                normalise(&page.parent().unwrap().join(file))
            };
            checked += 1;
            assert!(
                root().join(&linked).exists(),
                "{}: the link ({target}) leads to no file",
                page.display()
            );
            if let Some(fragment) = fragment {
                assert!(
                    anchors(&read(&linked)).contains(fragment),
                    "{}: the link ({target}) names no heading of {}",
                    page.display(),
                    linked.display()
                );
            }
        }
    }
    assert!(checked >= 20, "{checked} links checked");
}

/// A relative path with its `..` and `.` resolved, without the file system.
fn normalise(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for part in path.components() {
        match part {
            std::path::Component::ParentDir => {
                out.pop();
            }
            std::path::Component::CurDir => {}
            other => out.push(other),
        }
    }
    out
}

#[test]
fn github_anchors_drop_punctuation() {
    assert_eq!(
        anchor(" Frames without a terminal: `kneesim render`"),
        "frames-without-a-terminal-kneesim-render"
    );
    assert_eq!(
        anchor("A guided tour: the study's story in five steps"),
        "a-guided-tour-the-studys-story-in-five-steps"
    );
}
