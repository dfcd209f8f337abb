//! Files and errors at the edges, through the program users run: a regular
//! file under `/dev/shm` or reached through `/proc` follows the rules of any
//! file, a link to a file not yet there is written through, `--set` takes a
//! bare word for a string and a key the file leaves out, a copy's name is one
//! line, and an error quotes no more of the input than a person reads.

mod common;

use std::path::{Path, PathBuf};
use std::process::Output;

use common::{kneesim, stderr, stdout};

const BAD_INPUT: i32 = 2;
/// The first columns of `kneesim solve`'s CSV header.
const HEADER: &str = "pct,knee_angle_deg";

fn text(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn study_to(out: &Path, force: bool) -> Output {
    let out = out.display().to_string();
    let mut args = vec!["solve", "--scenario", "substitute", "--out", &out];
    if force {
        args.push("--force");
    }
    kneesim(&args)
}

/// A scratch folder on clusters' usual `/dev/shm` where it exists, else a
/// temporary one.
fn scratch() -> tempfile::TempDir {
    let shm = Path::new("/dev/shm");
    if shm.is_dir() {
        tempfile::tempdir_in(shm).unwrap()
    } else {
        tempfile::tempdir().unwrap()
    }
}

#[test]
#[cfg(unix)]
fn a_file_under_dev_or_proc_is_kept_or_replaced_whole_never_appended_to() {
    let dir = scratch();
    let out = dir.path().join("r.csv");
    let first = study_to(&out, false);
    assert!(first.status.success(), "{}", stderr(&first));
    let written = text(&out);
    assert_eq!(written.matches(HEADER).count(), 1, "{written}");
    // Without --force the file stays as it is.
    let again = study_to(&out, false);
    assert_eq!(again.status.code(), Some(BAD_INPUT), "{}", stderr(&again));
    assert!(
        stderr(&again).contains("exists; give --force"),
        "{}",
        stderr(&again)
    );
    assert_eq!(text(&out), written);
    // With --force it is replaced, not appended to: one header.
    let forced = study_to(&out, true);
    assert!(forced.status.success(), "{}", stderr(&forced));
    assert_eq!(text(&out).matches(HEADER).count(), 1);
    // The same file reached through /proc.
    let through_proc: PathBuf = Path::new("/proc/self/root").join(out.strip_prefix("/").unwrap());
    let again = study_to(&through_proc, false);
    assert_eq!(again.status.code(), Some(BAD_INPUT), "{}", stderr(&again));
    let forced = study_to(&through_proc, true);
    assert!(forced.status.success(), "{}", stderr(&forced));
    assert_eq!(text(&out).matches(HEADER).count(), 1);
}

#[test]
#[cfg(unix)]
fn a_link_to_a_file_not_yet_there_is_written_through_with_force() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("runs")).unwrap();
    let latest = dir.path().join("latest.csv");
    std::os::unix::fs::symlink("runs/r1.csv", &latest).unwrap();
    let kept = study_to(&latest, false);
    assert_eq!(kept.status.code(), Some(BAD_INPUT), "{}", stderr(&kept));
    let run = study_to(&latest, true);
    assert!(run.status.success(), "{}", stderr(&run));
    assert!(std::fs::symlink_metadata(&latest).unwrap().is_symlink());
    assert!(text(&dir.path().join("runs/r1.csv")).contains(HEADER));
}

#[test]
fn set_takes_a_bare_word_for_a_string_and_a_key_the_file_leaves_out() {
    let named = kneesim(&["study", "--set", "scenario.name=mine"]);
    assert!(named.status.success(), "{}", stderr(&named));
    assert!(
        stdout(&named).starts_with("kneesim study: mine"),
        "{}",
        stdout(&named)
    );
    // A number where a number goes still must be one.
    let wrong = kneesim(&["study", "--set", "plateau.slope-deg=steep"]);
    assert_eq!(wrong.status.code(), Some(BAD_INPUT));
    assert!(
        stderr(&wrong).contains("`plateau.slope-deg`: expected a number, found \"steep\""),
        "{}",
        stderr(&wrong)
    );
    // An optional key the built-in leaves out.
    let shifted = kneesim(&[
        "solve",
        "--set",
        "scenario.knee-angle-offset-deg=-5",
        "--condition",
        "healthy",
        "--provenance",
    ]);
    assert!(shifted.status.success(), "{}", stderr(&shifted));
    let plain = kneesim(&["solve", "--condition", "healthy"]);
    let rows = |o: &Output| -> Vec<String> {
        stdout(o)
            .lines()
            .filter(|l| !l.starts_with('#'))
            .map(str::to_string)
            .collect()
    };
    assert_ne!(rows(&shifted), rows(&plain));
    assert!(
        stdout(&shifted).contains("# edit: scenario.knee-angle-offset-deg = -5 (was unset)"),
        "the change is recorded: {}",
        stdout(&shifted)
    );
    // A scenario without a [subject] table takes one for its key.
    let dir = tempfile::tempdir().unwrap();
    let paper =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/paper.toml"))
            .unwrap();
    let at = paper
        .find("[subject]")
        .expect("paper has a [subject] table");
    let end = at + paper[at..].find("\n[").expect("a table after [subject]") + 1;
    let without = format!("{}{}", &paper[..at], &paper[end..]).replace(
        "gait = \"gait/",
        &format!("gait = \"{}/scenarios/gait/", env!("CARGO_MANIFEST_DIR")),
    );
    // Nor a description: a bare word written in for it is a string.
    let without: String = without
        .lines()
        .filter(|l| !l.starts_with("description = "))
        .map(|l| format!("{l}\n"))
        .collect();
    let file = dir.path().join("no-subject.toml");
    std::fs::write(&file, without).unwrap();
    let file = file.display().to_string();
    let massed = kneesim(&[
        "study",
        "--scenario",
        &file,
        "--set",
        "subject.mass-kg=70",
        "--unit",
        "bw",
    ]);
    assert!(massed.status.success(), "{}", stderr(&massed));
    // A bare word for a key the file leaves out is a string.
    let described = kneesim(&[
        "study",
        "--scenario",
        &file,
        "--set",
        "subject.mass-kg=70",
        "--set",
        "scenario.description=hello",
    ]);
    assert!(described.status.success(), "{}", stderr(&described));
    // Of two keys written in, the unknown one is named.
    let blamed = kneesim(&[
        "study",
        "--set",
        "scenario.knee-angle-offset-deg=1",
        "--set",
        "plateau.bogus=2",
    ]);
    assert_eq!(blamed.status.code(), Some(BAD_INPUT));
    assert!(
        stderr(&blamed).contains("--set plateau.bogus: no such field in the scenario"),
        "{}",
        stderr(&blamed)
    );
    // A name of two lines is refused however it comes.
    let two_lines = kneesim(&["study", "--set", "scenario.name=a\nb"]);
    assert_eq!(two_lines.status.code(), Some(BAD_INPUT));
    assert!(
        stderr(&two_lines)
            .contains("`scenario.name`: the name \"a\\nb\" holds a control character"),
        "{}",
        stderr(&two_lines)
    );
    // A key no scenario has is still no field.
    let unknown = kneesim(&["study", "--set", "scenario.colour=3"]);
    assert_eq!(unknown.status.code(), Some(BAD_INPUT));
    assert!(
        stderr(&unknown).contains("--set scenario.colour: no such field in the scenario"),
        "{}",
        stderr(&unknown)
    );
}

#[test]
fn a_copy_s_name_is_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("copy.toml").display().to_string();
    let two_lines = kneesim(&[
        "scenarios",
        "--copy",
        "paper",
        "--name",
        "two\nlines",
        "--out",
        &out,
    ]);
    assert_eq!(
        two_lines.status.code(),
        Some(BAD_INPUT),
        "{}",
        stderr(&two_lines)
    );
    assert!(
        stderr(&two_lines)
            .contains("--name: the copy's name \"two\\nlines\" holds a control character"),
        "{}",
        stderr(&two_lines)
    );
    assert!(!Path::new(&out).exists());
    let odd_file = dir.path().join("two\nlines.toml").display().to_string();
    let from_file = kneesim(&["scenarios", "--copy", "paper", "--out", &odd_file]);
    assert_eq!(
        from_file.status.code(),
        Some(BAD_INPUT),
        "{}",
        stderr(&from_file)
    );
    assert!(
        stderr(&from_file).contains("--out (the copy is named after its file"),
        "{}",
        stderr(&from_file)
    );
    // Named otherwise, that file is written, and loads: the command line in
    // its provenance comment keeps to its lines.
    let named = kneesim(&[
        "scenarios",
        "--copy",
        "paper",
        "--name",
        "ok",
        "--out",
        &odd_file,
    ]);
    assert!(named.status.success(), "{}", stderr(&named));
    let study = kneesim(&["study", "--scenario", &odd_file]);
    assert!(study.status.success(), "{}", stderr(&study));
}

#[test]
fn an_error_quotes_a_long_cell_cut_with_its_length() {
    let dir = tempfile::tempdir().unwrap();
    let winter = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/gait/winter-normal.csv");
    let original = text(&winter);
    let huge = "x".repeat(5_000_000);
    let line = original
        .lines()
        .find(|l| l.starts_with("40,"))
        .expect("frame 40");
    // The third cell (pct_stride) of frame 40, five million characters long.
    let mut cells: Vec<&str> = line.split(',').collect();
    cells[2] = &huge;
    let broken = original.replacen(line, &cells.join(","), 1);
    std::fs::write(dir.path().join("gait.csv"), broken).unwrap();
    let scenario = text(&Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/substitute.toml"))
        .replace("gait = \"gait/winter-normal.csv\"", "gait = \"gait.csv\"");
    std::fs::write(dir.path().join("s.toml"), scenario).unwrap();
    let run = kneesim(&[
        "study",
        "--scenario",
        &dir.path().join("s.toml").display().to_string(),
    ]);
    assert_eq!(run.status.code(), Some(BAD_INPUT));
    let err = stderr(&run);
    assert!(err.len() < 1000, "{} bytes on stderr", err.len());
    assert!(
        err.contains("`pct_stride`: expected a number, found \"xxx"),
        "{err}"
    );
    assert!(err.contains("… (5000000 characters)"), "{err}");
}

/// `--out /dev/stdout` with standard output redirected to a file appends
/// there, as a shell's `>>` asks; a link loop is refused, its links kept.
#[test]
#[cfg(unix)]
fn a_redirection_is_written_in_place_and_a_link_loop_refused() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("f.txt");
    std::fs::write(&file, "before\n").unwrap();
    let out = std::fs::OpenOptions::new()
        .append(true)
        .open(&file)
        .unwrap();
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_kneesim"))
        .args([
            "solve",
            "--scenario",
            "substitute",
            "--out",
            "/dev/stdout",
            "--force",
        ])
        .stdout(out)
        .output()
        .unwrap();
    assert!(run.status.success(), "{}", stderr(&run));
    let written = text(&file);
    assert!(written.starts_with("before\n"), "{written}");
    assert_eq!(written.matches(HEADER).count(), 1);
    let (x, y) = (dir.path().join("x"), dir.path().join("y"));
    std::os::unix::fs::symlink("y", &x).unwrap();
    std::os::unix::fs::symlink("x", &y).unwrap();
    let looped = study_to(&x, true);
    assert_eq!(looped.status.code(), Some(1), "{}", stderr(&looped));
    assert!(
        stderr(&looped).contains("too many levels of links"),
        "{}",
        stderr(&looped)
    );
    assert!(std::fs::symlink_metadata(&x).unwrap().is_symlink());
}

/// A long value on the command line is quoted cut, in the error and in the
/// note of the --set changes that led to it.
#[test]
fn a_long_set_value_is_cut_where_it_is_quoted() {
    let long = "k".repeat(5000);
    let run = kneesim(&[
        "study",
        "--set",
        &format!("scenario.knee-angle-offset-deg={long}"),
    ]);
    assert_eq!(run.status.code(), Some(BAD_INPUT));
    let err = stderr(&run);
    assert!(err.len() < 600, "{} bytes: {err}", err.len());
    assert!(err.contains("(5000 characters)"), "{err}");
    assert!(err.contains("(5031 characters)"), "{err}");
    let unknown = kneesim(&["study", "--set", &format!("plateau.{long}=1")]);
    assert!(
        stderr(&unknown).contains("… (5008 characters): no such field in the scenario"),
        "{}",
        stderr(&unknown)
    );
}
