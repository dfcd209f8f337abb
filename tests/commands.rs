//! Bad command lines (tests/fixtures/commands/bad-command-lines.txt): each is
//! refused with status 2 (usage or bad input), a message that names what is
//! wrong, nothing on standard output, and no panic.

mod common;

use common::{assert_refused_as_bad_input, kneesim};

#[test]
fn every_bad_command_line_is_refused_by_name() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/commands/bad-command-lines.txt"
    ))
    .unwrap();
    let cases: Vec<(&str, &str)> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            l.split_once(" => ")
                .unwrap_or_else(|| panic!("no ` => ` in {l:?}"))
        })
        .collect();
    assert!(cases.len() >= 40, "{} cases", cases.len());
    for (args, says) in cases {
        let words: Vec<&str> = args.split(' ').collect();
        assert_refused_as_bad_input(&kneesim(&words), args, &[says]);
    }
}
