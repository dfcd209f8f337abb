//! Writing files safely, for the front ends (the command line and the
//! interface): an output is never one of the run's inputs, an existing file
//! is replaced only when asked, and every write is atomic — the text goes to a
//! temporary file in the same folder, which is renamed into place only when
//! complete, so a failed or interrupted write leaves the previous file intact
//! and no partial one.

use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// Why an output cannot be written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OutputError {
    #[error(
        "{output}: this is the input {input} (the same file); write the output to another file"
    )]
    IsInput { output: String, input: String },
    #[error("{0}: exists; give --force to replace it, or write to another file")]
    Exists(String),
    #[error("{path}: cannot write here: {source}")]
    NotWritable { path: String, source: io::Error },
    #[error("{path}: cannot write: {source} (the previous file, if any, is unchanged)")]
    Write { path: String, source: io::Error },
}

impl OutputError {
    /// Whether the fault is in what was asked (an output on an input, an
    /// existing file) rather than in the writing.
    pub fn is_usage(&self) -> bool {
        matches!(self, Self::IsInput { .. } | Self::Exists(_))
    }
}

/// Where a result goes: a file, and whether an existing one may be replaced.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Destination {
    pub path: PathBuf,
    pub replace: bool,
}

impl Destination {
    pub fn new(path: impl Into<PathBuf>, replace: bool) -> Self {
        Self {
            path: path.into(),
            replace,
        }
    }

    fn shown(&self) -> String {
        self.path.display().to_string()
    }

    /// The file that is replaced: the path, or where a link at the path
    /// leads, even a file that does not exist yet (so that the link stays a
    /// link).
    fn file(&self) -> PathBuf {
        link_chain(&self.path)
            .pop()
            .unwrap_or_else(|| self.path.clone())
    }

    /// The folder the file goes in (`.` for a bare name).
    fn folder(&self) -> PathBuf {
        let file = self.file();
        match file.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        }
    }

    /// Whether the path names something other than a regular file (a
    /// terminal, a pipe, `/dev/null`), or one of this process's open files
    /// (`/dev/stdout`, `/proc/self/fd/1`, or a link to one), as a
    /// redirection gives it: written in place, as there is no file of its own
    /// to replace. Every other regular file follows the rules, wherever it is
    /// (`/dev/shm` is an ordinary folder).
    pub fn is_special(&self) -> bool {
        link_chain(&self.path).iter().any(|p| is_descriptor(p))
            || std::fs::metadata(&self.path).is_ok_and(|m| !m.is_file())
    }

    /// A path whose links lead round in a loop: there is no file to write.
    fn loop_error(&self) -> Option<OutputError> {
        let chain = link_chain(&self.path);
        let last = chain.last()?;
        std::fs::symlink_metadata(last)
            .is_ok_and(|m| m.is_symlink())
            .then(|| OutputError::NotWritable {
                path: self.shown(),
                source: io::Error::other(format!(
                    "too many levels of links (more than {MOST_LINKS}: a loop)"
                )),
            })
    }

    /// Checks, before any work: the output is none of `inputs` (compared as
    /// files, not as spellings: a link or another path to an input is that
    /// input), it does not exist unless it may be replaced, and its folder
    /// takes a new file.
    pub fn check(&self, inputs: &[PathBuf]) -> Result<(), OutputError> {
        if let Some(e) = self.loop_error() {
            return Err(e);
        }
        for input in inputs {
            if same_file::is_same_file(&self.path, input).unwrap_or(false) {
                return Err(OutputError::IsInput {
                    output: self.shown(),
                    input: input.display().to_string(),
                });
            }
        }
        if self.path.is_dir() {
            return Err(OutputError::NotWritable {
                path: self.shown(),
                source: io::Error::other("a folder, not a file"),
            });
        }
        if self.is_special() {
            return Ok(());
        }
        // A link counts as there, even one that leads nowhere.
        if std::fs::symlink_metadata(&self.path).is_ok() && !self.replace {
            return Err(OutputError::Exists(self.shown()));
        }
        // A file made and removed in the folder proves it takes one.
        temporary()
            .tempfile_in(self.folder())
            .map(drop)
            .map_err(|source| OutputError::NotWritable {
                path: self.shown(),
                source,
            })
    }

    /// Writes the file atomically: all of `write`'s text, or nothing changed.
    /// Without `replace`, a file that appeared meanwhile is not replaced.
    pub fn write(
        &self,
        write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
    ) -> Result<(), OutputError> {
        let failed = |source| OutputError::Write {
            path: self.shown(),
            source,
        };
        if let Some(e) = self.loop_error() {
            return Err(e);
        }
        if self.is_special() {
            // Appending writes where a redirection (`>`, `>>`) left off.
            let mut file = std::fs::OpenOptions::new()
                .append(true)
                .open(&self.path)
                .map_err(failed)?;
            return write(&mut file).map_err(failed);
        }
        let mut builder = temporary();
        // The permissions a file created in place would have (a replaced
        // file keeps its own), not a temporary file's private ones.
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            builder.permissions(match std::fs::metadata(self.file()) {
                Ok(old) => old.permissions(),
                Err(_) => std::fs::Permissions::from_mode(0o666),
            });
        }
        let mut temp = builder.tempfile_in(self.folder()).map_err(failed)?;
        {
            let mut w = io::BufWriter::new(temp.as_file_mut());
            write(&mut w).and_then(|()| w.flush()).map_err(failed)?;
        }
        temp.as_file().sync_all().map_err(failed)?;
        let persisted = if self.replace {
            temp.persist(self.file())
        } else {
            temp.persist_noclobber(self.file())
        };
        // On failure the temporary file is removed as `persisted`'s error drops.
        persisted.map(drop).map_err(|e| {
            if e.error.kind() == io::ErrorKind::AlreadyExists {
                OutputError::Exists(self.shown())
            } else {
                failed(e.error)
            }
        })
    }
}

/// Most links followed from a path (as the system's own limit, a loop ends).
const MOST_LINKS: usize = 40;

/// The path, then where each link leads in turn: the last is not a link (or
/// does not exist). A relative link leads from its own folder.
fn link_chain(path: &Path) -> Vec<PathBuf> {
    let mut chain = vec![path.to_path_buf()];
    while chain.len() <= MOST_LINKS {
        let last = &chain[chain.len() - 1];
        let Ok(target) = std::fs::read_link(last) else {
            break;
        };
        let next = match last.parent() {
            Some(folder) if target.is_relative() => folder.join(target),
            _ => target,
        };
        chain.push(next);
    }
    chain
}

/// Whether a path names an open file of a process: `/dev/stdin`,
/// `/dev/stdout`, `/dev/stderr`, `/dev/fd/N`, `/proc/PID/fd/N`,
/// `/proc/PID/task/TID/fd/N`, spelled so or through a linked folder (its
/// folder is compared as the system resolves it).
fn is_descriptor(path: &Path) -> bool {
    let spelled = |p: &Path| {
        let parts: Vec<String> = p
            .components()
            .map(|c| c.as_os_str().to_string_lossy().into_owned())
            .collect();
        let parts: Vec<&str> = parts.iter().map(String::as_str).collect();
        matches!(
            parts.as_slice(),
            ["/", "dev", "stdin" | "stdout" | "stderr"]
                | ["/", "dev", "fd", _]
                | ["/", "proc", _, "fd", _]
                | ["/", "proc", _, "task", _, "fd", _]
        )
    };
    let resolved = || {
        let folder = std::fs::canonicalize(path.parent()?).ok()?;
        Some(folder.join(path.file_name()?))
    };
    spelled(path) || resolved().is_some_and(|p| spelled(&p))
}

/// How kneesim's temporary files are named: `.kneesim-….tmp`, hidden and
/// recognisable.
fn temporary() -> tempfile::Builder<'static, 'static> {
    let mut builder = tempfile::Builder::new();
    builder.prefix(".kneesim-").suffix(".tmp");
    builder
}

/// A path in `dir` named `stem.ext`, or `stem-2.ext`, … if that exists, for
/// files written under a name of their own (the interface's export and save).
pub fn fresh_path(dir: &Path, stem: &str, ext: &str) -> PathBuf {
    dir.join(format!("{}.{ext}", fresh_stem(dir, stem, &[ext])))
}

/// `stem`, or `stem-2`, … : the first that no file in `dir` has with any of
/// `exts` (a figure written as `.svg` and `.png` needs both free).
pub fn fresh_stem(dir: &Path, stem: &str, exts: &[&str]) -> String {
    // A name is taken by any entry, a dangling link too.
    let free = |s: &str| {
        exts.iter()
            .all(|e| dir.join(format!("{s}.{e}")).symlink_metadata().is_err())
    };
    (1..)
        .map(|n| match n {
            1 => stem.to_string(),
            n => format!("{stem}-{n}"),
        })
        .find(|s| free(s))
        .expect("some numbered name is free")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(path: &Path) -> String {
        std::fs::read_to_string(path).unwrap()
    }

    /// Files in `dir` other than `keep`.
    fn others(dir: &Path, keep: &[&str]) -> Vec<String> {
        std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| !keep.contains(&n.as_str()))
            .collect()
    }

    #[test]
    fn an_output_is_never_an_input_however_it_is_spelled() {
        let dir = tempfile::tempdir().unwrap();
        let input = dir.path().join("in.toml");
        std::fs::write(&input, "x").unwrap();
        let spelled_otherwise = dir.path().join(".").join("in.toml");
        for replace in [false, true] {
            let e = Destination::new(&spelled_otherwise, replace)
                .check(std::slice::from_ref(&input))
                .unwrap_err();
            assert!(matches!(e, OutputError::IsInput { .. }), "{e}");
            assert!(e.is_usage());
        }
        #[cfg(unix)]
        {
            let link = dir.path().join("link.toml");
            std::os::unix::fs::symlink(&input, &link).unwrap();
            assert!(matches!(
                Destination::new(&link, true).check(std::slice::from_ref(&input)),
                Err(OutputError::IsInput { .. })
            ));
        }
        assert_eq!(text(&input), "x");
    }

    #[test]
    fn an_existing_output_is_replaced_only_when_asked() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("out.csv");
        std::fs::write(&out, "old").unwrap();
        let keep = Destination::new(&out, false);
        assert!(matches!(keep.check(&[]), Err(OutputError::Exists(_))));
        assert!(matches!(
            keep.write(|w| w.write_all(b"new")),
            Err(OutputError::Exists(_))
        ));
        assert_eq!(text(&out), "old");
        let replace = Destination::new(&out, true);
        replace.check(&[]).unwrap();
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            std::fs::set_permissions(&out, std::fs::Permissions::from_mode(0o640)).unwrap();
        }
        replace.write(|w| w.write_all(b"new")).unwrap();
        assert_eq!(text(&out), "new");
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = std::fs::metadata(&out).unwrap().permissions().mode();
            assert_eq!(mode & 0o777, 0o640, "a replaced file keeps its permissions");
            let fresh = dir.path().join("fresh.csv");
            Destination::new(&fresh, false)
                .write(|w| w.write_all(b"x"))
                .unwrap();
            let mode = std::fs::metadata(&fresh).unwrap().permissions().mode();
            assert_ne!(
                mode & 0o044,
                0,
                "a new file is readable as any other: {mode:o}"
            );
        }
        assert_eq!(
            others(dir.path(), &["out.csv", "fresh.csv"]),
            Vec::<String>::new()
        );
    }

    #[test]
    fn a_failed_write_leaves_the_previous_file_and_no_partial_one() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("out.csv");
        std::fs::write(&out, "previous").unwrap();
        let e = Destination::new(&out, true)
            .write(|w| {
                w.write_all(b"half of it")?;
                Err(io::Error::other("disk full"))
            })
            .unwrap_err();
        assert!(e.to_string().contains("disk full"), "{e}");
        assert!(!e.is_usage());
        assert_eq!(text(&out), "previous");
        assert_eq!(others(dir.path(), &["out.csv"]), Vec::<String>::new());
    }

    #[test]
    fn a_folder_that_takes_no_file_is_found_before_any_work() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("no-such-folder").join("out.csv");
        let e = Destination::new(&out, false).check(&[]).unwrap_err();
        assert!(matches!(e, OutputError::NotWritable { .. }), "{e}");
        let e = Destination::new(dir.path(), true).check(&[]).unwrap_err();
        assert!(e.to_string().contains("a folder, not a file"), "{e}");
    }

    #[test]
    #[cfg(unix)]
    fn a_link_stays_a_link_and_a_dangling_one_is_there() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("target.csv");
        std::fs::write(&target, "old").unwrap();
        let link = dir.path().join("link.csv");
        std::os::unix::fs::symlink(&target, &link).unwrap();
        Destination::new(&link, true)
            .write(|w| w.write_all(b"new"))
            .unwrap();
        assert!(std::fs::symlink_metadata(&link).unwrap().is_symlink());
        assert_eq!(text(&target), "new");
        let dangling = dir.path().join("dangling.csv");
        std::os::unix::fs::symlink(dir.path().join("nowhere"), &dangling).unwrap();
        assert!(matches!(
            Destination::new(&dangling, false).check(&[]),
            Err(OutputError::Exists(_))
        ));
        // With --force, a link to a file not yet there is written through:
        // the target is made, the link stays (relative links from their folder).
        std::fs::create_dir(dir.path().join("runs")).unwrap();
        let latest = dir.path().join("latest.csv");
        std::os::unix::fs::symlink("runs/r1.csv", &latest).unwrap();
        let through = Destination::new(&latest, true);
        through.check(&[]).unwrap();
        through.write(|w| w.write_all(b"first")).unwrap();
        assert!(std::fs::symlink_metadata(&latest).unwrap().is_symlink());
        assert_eq!(text(&dir.path().join("runs/r1.csv")), "first");
        assert_eq!(
            others(&dir.path().join("runs"), &["r1.csv"]),
            Vec::<String>::new()
        );
    }

    #[test]
    #[cfg(unix)]
    fn a_regular_file_follows_the_rules_wherever_it_is() {
        // A scratch folder under /dev (clusters' /dev/shm) or a path through
        // /proc (its root link) is no special file: an existing file there is kept without
        // --force and replaced whole with it; a new one is made.
        let scratch = Path::new("/dev/shm");
        let dir = if scratch.is_dir() {
            tempfile::tempdir_in(scratch).unwrap()
        } else {
            tempfile::tempdir().unwrap()
        };
        let out = dir.path().join("r.csv");
        std::fs::write(&out, "old\n").unwrap();
        let through_proc = Path::new("/proc/self/root").join(out.strip_prefix("/").unwrap());
        for path in [out.clone(), through_proc] {
            let keep = Destination::new(&path, false);
            assert!(!keep.is_special(), "{}", path.display());
            assert!(matches!(keep.check(&[]), Err(OutputError::Exists(_))));
            let replace = Destination::new(&path, true);
            replace.write(|w| w.write_all(b"new\n")).unwrap();
            assert_eq!(text(&out), "new\n");
        }
        let fresh = dir.path().join("fresh.csv");
        let make = Destination::new(&fresh, false);
        make.check(&[]).unwrap();
        make.write(|w| w.write_all(b"x")).unwrap();
        assert_eq!(text(&fresh), "x");
    }

    #[test]
    #[cfg(unix)]
    fn a_path_through_dev_is_written_in_place() {
        assert!(Destination::new("/dev/stdout", true).is_special());
        assert!(Destination::new("/proc/self/fd/1", true).is_special());
        assert!(Destination::new("/dev/fd/2", true).is_special());
        assert!(!Destination::new("out.csv", true).is_special());
        assert!(!Destination::new("/dev/shm/out.csv", true).is_special());
        assert!(!Destination::new("/proc/self/cwd/out.csv", true).is_special());
        assert!(Destination::new("/proc/self/task/1/fd/1", true).is_special());
        // Through a linked folder.
        let dir = tempfile::tempdir().unwrap();
        let fds = dir.path().join("fds");
        std::os::unix::fs::symlink("/proc/self/fd", &fds).unwrap();
        assert!(Destination::new(fds.join("1"), true).is_special());
    }

    #[test]
    #[cfg(unix)]
    fn links_in_a_loop_are_refused_and_left_as_they_are() {
        let dir = tempfile::tempdir().unwrap();
        let (x, y, z) = (
            dir.path().join("x"),
            dir.path().join("y"),
            dir.path().join("z"),
        );
        std::os::unix::fs::symlink("y", &x).unwrap();
        std::os::unix::fs::symlink("z", &y).unwrap();
        std::os::unix::fs::symlink("x", &z).unwrap();
        for replace in [false, true] {
            let d = Destination::new(&x, replace);
            let e = d.check(&[]).unwrap_err();
            assert!(e.to_string().contains("too many levels of links"), "{e}");
            assert!(!e.is_usage());
            assert!(d.write(|w| w.write_all(b"x")).is_err());
        }
        for link in [&x, &y, &z] {
            assert!(std::fs::symlink_metadata(link).unwrap().is_symlink());
        }
    }

    #[test]
    #[cfg(unix)]
    fn special_files_are_written_in_place() {
        let null = Destination::new("/dev/null", false);
        null.check(&[]).unwrap();
        null.write(|w| w.write_all(b"gone")).unwrap();
    }

    #[test]
    fn fresh_paths_skip_existing_names() {
        let dir = tempfile::tempdir().unwrap();
        let first = fresh_path(dir.path(), "r", "csv");
        assert_eq!(first, dir.path().join("r.csv"));
        std::fs::write(&first, "").unwrap();
        assert_eq!(
            fresh_path(dir.path(), "r", "csv"),
            dir.path().join("r-2.csv")
        );
    }
}
