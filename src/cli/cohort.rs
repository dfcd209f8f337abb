//! `kneesim robustness --knees FILE…`: the knees of a cohort read from
//! scenario files and manifests, each knee's file and gait data recorded.

use std::path::{Path, PathBuf};

use kneesim::fingerprint::sha256_hex;
use kneesim::provenance::{Edit, Provenance, Source};
use kneesim::robustness::NamedKnee;
use kneesim::robustness::cohort::{Manifest, label_of};
use kneesim::scenario::Scenario;

use super::{Failure, SetArgs, command_line, say};

/// A cohort as read: its name, where it comes from (and that text's
/// SHA-256), its knees, and every file read for it.
pub struct Cohort {
    pub name: String,
    pub source: String,
    pub sha256: String,
    pub knees: Vec<NamedKnee>,
    pub files: Vec<PathBuf>,
    pub provenance: Provenance,
}

/// One knee to read: its label, the scenario as named, and where a problem
/// with it is reported.
pub struct Entry {
    pub label: String,
    /// A file, or a built-in scenario's name.
    pub scenario: PathBuf,
    /// Where it was named: the manifest's line and field, or the argument.
    pub at: String,
}

/// A manifest as read: the cohort's name, its file and its bytes (for the
/// record's SHA-256).
pub struct ManifestRead {
    pub name: String,
    pub file: String,
    pub bytes: Vec<u8>,
}

/// The knees `args` name, not yet read: the entries with their labels
/// (each label once), the manifests read, every file read for them, and
/// whether the arguments were one manifest alone (which then names the
/// cohort).
pub struct Listed {
    pub entries: Vec<Entry>,
    pub manifests: Vec<ManifestRead>,
    pub files: Vec<PathBuf>,
    pub one_manifest: bool,
}

/// The arguments with each folder replaced by its `.toml` files, in the
/// order of their names (a folder of fits `kneesim calibrate --keep-fits`
/// wrote, or of subjects' scenarios).
fn expand(args: &[String]) -> Result<Vec<String>, Failure> {
    let mut out = Vec::new();
    for arg in args {
        let path = Path::new(arg);
        if !path.is_dir() {
            out.push(arg.clone());
            continue;
        }
        let unreadable =
            |e: std::io::Error| Failure::input(format!("{arg}: cannot read the folder: {e}"));
        let mut files: Vec<String> = Vec::new();
        for entry in std::fs::read_dir(path).map_err(unreadable)? {
            let file = entry.map_err(unreadable)?.path();
            if !(file.is_file() && file.extension().is_some_and(|e| e == "toml")) {
                continue;
            }
            // A folder's files are knees: a manifest among them lists knees
            // of its own, perhaps these; it is left to be given by itself.
            let text = std::fs::read_to_string(&file).unwrap_or_default();
            if Manifest::is_manifest(&text) {
                say(&format!(
                    "warning: {}: a manifest in the folder {arg}, not read as a knee (give it to --knees by itself to study its knees)",
                    file.display()
                ));
                continue;
            }
            files.push(file.to_string_lossy().into_owned());
        }
        if files.is_empty() {
            return Err(Failure::input(format!(
                "{arg}: a folder with no scenario (.toml) files: no knees in it"
            )));
        }
        // `fit-2` before `fit-10`: numbers in names in their order (then
        // by name, so that `fit-02` and `fit-2` keep one order).
        files.sort_by_key(|f| (natural_key(f), f.clone()));
        out.extend(files);
    }
    Ok(out)
}

/// A name cut into text and numbers, so that names sort with their numbers
/// in numeric order (`fit-2` before `fit-10`).
fn natural_key(name: &str) -> Vec<(String, u128)> {
    let mut key = Vec::new();
    let mut text = String::new();
    let mut digits = String::new();
    for c in name.chars() {
        if c.is_ascii_digit() {
            digits.push(c);
        } else {
            if !digits.is_empty() {
                key.push((
                    std::mem::take(&mut text),
                    digits.parse().unwrap_or(u128::MAX),
                ));
                digits.clear();
            }
            text.push(c);
        }
    }
    key.push((text, digits.parse().unwrap_or(0)));
    key
}

/// The knees `args` name (scenario files, built-in scenarios' names,
/// folders, manifests), each label checked to be used once.
pub fn list(args: &[String]) -> Result<Listed, Failure> {
    let mut entries: Vec<Entry> = Vec::new();
    let mut manifests: Vec<ManifestRead> = Vec::new();
    let mut files = Vec::new();
    let expanded = expand(args)?;
    for arg in &expanded {
        let path = Path::new(arg);
        let text = path
            .is_file()
            .then(|| std::fs::read(path))
            .transpose()
            .map_err(|e| Failure::input(format!("{arg}: cannot read: {e}")))?;
        match text {
            Some(bytes) if Manifest::is_manifest(&String::from_utf8_lossy(&bytes)) => {
                let manifest = Manifest::parse(arg, &String::from_utf8_lossy(&bytes))?;
                files.push(path.to_path_buf());
                for (i, k) in manifest.knees.into_iter().enumerate() {
                    entries.push(Entry {
                        label: k.label,
                        scenario: Manifest::resolve(path, &k.scenario),
                        at: format!("{}: knee[{i}].scenario", k.at),
                    });
                }
                manifests.push(ManifestRead {
                    name: manifest.name,
                    file: arg.clone(),
                    bytes,
                });
            }
            _ => entries.push(Entry {
                label: label_of(arg),
                scenario: path.to_path_buf(),
                at: arg.clone(),
            }),
        }
    }
    for (i, e) in entries.iter().enumerate() {
        if let Some(first) = entries[..i].iter().find(|f| f.label == e.label) {
            return Err(Failure::input(format!(
                "{}: the label {:?} again (first for {}): each knee needs its own; list them in a manifest ([[knee]] label = \"…\", scenario = \"…\") to name them",
                e.at, e.label, first.at
            )));
        }
    }

    let one_manifest = expanded.len() == 1 && manifests.len() == 1;
    Ok(Listed {
        entries,
        manifests,
        files,
        one_manifest,
    })
}

/// Reads the knees `args` name: each a scenario file, a built-in scenario's
/// name, a folder of scenario files, or a manifest listing knees with their
/// labels; `set` changes every knee alike.
pub fn read(args: &[String], set: &SetArgs) -> Result<Cohort, Failure> {
    let Listed {
        entries,
        manifests,
        mut files,
        one_manifest,
    } = list(args)?;

    let mut knees = Vec::new();
    let mut edits: Vec<Edit> = Vec::new();
    let mut inputs: Vec<(String, Source)> = Vec::new();
    for (i, e) in entries.into_iter().enumerate() {
        let name = e.scenario.to_string_lossy().into_owned();
        let loaded = Scenario::open(&name)
            .map_err(|err| Failure::input(format!("{}: knee {:?}: {err}", e.at, e.label)))?;
        for w in &loaded.warnings {
            say(&format!("warning: knee {:?}: {w}", e.label));
        }
        files.extend(super::scenario_files(
            &super::ScenarioArg {
                name: Some(name.clone()),
            },
            &loaded,
        ));
        let sha256 = loaded.sha256();
        inputs.push((
            format!("knee {}", e.label),
            Source {
                source: loaded.source.clone(),
                sha256: sha256.clone(),
            },
        ));
        inputs.push((
            format!("gait of knee {}", e.label),
            Source {
                source: loaded.gait.file.clone(),
                sha256: loaded.gait.sha256.clone(),
            },
        ));
        let (scenario, own) = set
            .apply(loaded)
            .map_err(|err| err.about(format!("{}: knee {:?}", e.at, e.label)))?;
        // One record of the changes: where the knees held different values
        // before them, it says so.
        if i == 0 {
            edits = own;
        } else {
            for (edit, mine) in edits.iter_mut().zip(own) {
                if edit.old != mine.old {
                    edit.old = "each knee's own".to_string();
                }
            }
        }
        knees.push(NamedKnee {
            label: e.label,
            file: scenario.source.clone(),
            sha256,
            scenario,
        });
    }

    // A manifest alone names the cohort; otherwise the list of knees is its
    // record, hashed as written.
    // The same scenario and gait twice is the same knee studied twice.
    for (i, k) in knees.iter().enumerate() {
        let same = |o: &&NamedKnee| {
            o.sha256 == k.sha256 && o.scenario.gait.sha256 == k.scenario.gait.sha256
        };
        if let Some(first) = knees[..i].iter().find(same) {
            say(&format!(
                "warning: knee {:?} is knee {:?} again (the same scenario and gait data): it is counted twice",
                k.label, first.label
            ));
        }
    }
    let (name, source, sha256) = match manifests.as_slice() {
        [m] if one_manifest => (m.name.clone(), m.file.clone(), sha256_hex(&m.bytes)),
        _ => {
            let list: String = knees
                .iter()
                .map(|k| format!("{}\t{}\t{}\n", k.label, k.file, k.sha256))
                .collect();
            (
                "knees".to_string(),
                format!("{} scenario files", knees.len()),
                sha256_hex(list.as_bytes()),
            )
        }
    };
    let mut provenance = Provenance {
        kneesim: kneesim::provenance::version(),
        command: command_line(),
        scenario_name: name.clone(),
        scenario: Source {
            source: source.clone(),
            sha256: sha256.clone(),
        },
        gait: None,
        edits,
        inputs: Vec::new(),
    };
    for m in &manifests {
        provenance = provenance.with_input("manifest", &m.file, &m.bytes);
    }
    provenance.inputs.extend(inputs);
    Ok(Cohort {
        name,
        source,
        sha256,
        knees,
        files,
        provenance,
    })
}
