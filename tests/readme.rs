//! The README's result blocks are what the commands print: a block after a
//! `<!-- output of: kneesim ARGS -->` line must be, line for line, lines the
//! command prints (in order), so that no quoted result can drift from the
//! code. A line of the block that starts with `$ ` shows the command and is
//! not compared; a calibration is given a temporary `--out`; a command
//! marked twice is run once.

mod common;

use std::collections::HashMap;
use std::path::Path;

use common::{kneesim, stderr, stdout};

const MARK: &str = "<!-- output of: kneesim ";

/// Each marked command with the lines of the block after it.
fn marked_blocks(text: &str) -> Vec<(Vec<String>, Vec<&str>)> {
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
            Some("```"),
            "{command}: a block follows"
        );
        let block: Vec<&str> = lines.by_ref().take_while(|l| l.trim() != "```").collect();
        blocks.push((args, block));
    }
    blocks
}

#[test]
fn the_readmes_result_blocks_are_what_the_commands_print() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("README.md")).unwrap();
    let blocks = marked_blocks(&text);
    assert!(blocks.len() >= 4, "{} marked blocks", blocks.len());
    let dir = std::env::temp_dir().join(format!("kneesim-readme-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut printed_by: HashMap<Vec<String>, String> = HashMap::new();
    for (i, (args, block)) in blocks.into_iter().enumerate() {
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
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let mut printed_lines = printed.lines().map(str::trim_end);
        for line in block.into_iter().filter(|l| !l.starts_with("$ ")) {
            assert!(
                printed_lines.any(|p| p == line.trim_end()),
                "kneesim {}: the README's line\n{line}\nis not printed (in order); it printed\n{printed}",
                args.join(" ")
            );
        }
    }
}
