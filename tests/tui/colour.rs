//! `kneesim render --color`: the frame in ANSI colour, for a terminal or a
//! slide; the same characters as the plain frame, the palette `--theme`'s,
//! and colour written even where NO_COLOR is set (it was asked for).

/// `kneesim render ARGS` with the environment's colour setting `no_color`.
fn render(args: &[&str], no_color: bool) -> String {
    let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_kneesim"));
    command.arg("render").args(args);
    if no_color {
        command.env("NO_COLOR", "1");
    } else {
        command.env_remove("NO_COLOR");
    }
    let out = command.output().expect("kneesim runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// The text without its SGR sequences (`ESC [ … m`).
fn strip(text: &str) -> String {
    let mut out = String::new();
    let mut chars = text.chars();
    while let Some(c) = chars.next() {
        if c == '\u{1b}' {
            assert_eq!(chars.next(), Some('['), "only CSI sequences");
            for c in chars.by_ref() {
                if c == 'm' {
                    break;
                }
                assert!(c.is_ascii_digit() || c == ';', "only SGR sequences: {c:?}");
            }
        } else {
            out.push(c);
        }
    }
    out
}

#[test]
fn render_color_writes_the_same_frame_in_colour() {
    let plain = render(&["--keys", "3"], false);
    assert!(!plain.contains('\u{1b}'), "no colour unless asked for");
    let dark = render(&["--keys", "3", "--color"], false);
    assert!(dark.contains("\u{1b}["), "{dark}");
    assert_eq!(strip(&dark), plain, "the same characters");
    // The palette matters in colour: the light theme's ground is written.
    let light = render(&["--keys", "3", "--color", "--theme", "light"], false);
    assert_ne!(light, dark);
    // The light ground reaches the right edge: its blanks stay, the
    // characters are the same.
    let trimmed =
        |text: &str| -> Vec<String> { text.lines().map(|l| l.trim_end().to_string()).collect() };
    assert_eq!(trimmed(&strip(&light)), trimmed(&plain));
    assert!(light.contains("48;"), "a background colour\n{light}");
    // Asked for, colour holds where NO_COLOR is set; not asked for, none.
    assert_eq!(render(&["--keys", "3", "--color"], true), dark);
    assert!(!render(&["--keys", "3"], true).contains('\u{1b}'));
}
