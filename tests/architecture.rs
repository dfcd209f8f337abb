//! The shape of `src/`, checked: no module imports one that imports it back
//! (directly or through others), the science never reaches into the terminal
//! interface or the command line, and no file grows past what one job needs.
//!
//! Every file under `src/` is a module (`src/scenario/schema.rs` is
//! `scenario::schema`, a `mod.rs` is its folder's module). Every path that
//! starts with `crate`, `super` or `self` — in `use` items, types and
//! expressions — is resolved to the deepest module it names, and counts as an
//! edge from the file's module to that one. Declaring a child (`mod child;`)
//! is not an import; using it is.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use syn::visit::Visit;

/// A module's path, as segments after `crate` (empty: the crate root).
type ModulePath = Vec<String>;

struct Module {
    file: PathBuf,
    syntax: syn::File,
}

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The module a file of the library is; `None` for the binary's files
/// (`main.rs` and the `cli/` tree it declares), which form a crate of their own.
fn module_of(file: &Path) -> Option<ModulePath> {
    let relative = file.strip_prefix(src()).unwrap();
    let mut parts: Vec<String> = relative
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    let last = parts.pop().unwrap();
    if parts.is_empty() && last == "main.rs" || parts.first().is_some_and(|p| p == "cli") {
        return None;
    }
    match last.as_str() {
        "lib.rs" | "mod.rs" => {}
        other => parts.push(other.trim_end_matches(".rs").to_string()),
    }
    Some(parts)
}

fn library() -> BTreeMap<ModulePath, Module> {
    let mut files = Vec::new();
    rust_files(&src(), &mut files);
    files
        .into_iter()
        .filter_map(|file| {
            let module = module_of(&file)?;
            let text = std::fs::read_to_string(&file).unwrap();
            let syntax =
                syn::parse_file(&text).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
            Some((module, Module { file, syntax }))
        })
        .collect()
}

/// Collects the paths a file names (those that lead to no module of the
/// library are dropped when resolved).
#[derive(Default)]
struct Paths {
    found: Vec<Vec<String>>,
}

impl Paths {
    fn push(&mut self, segments: Vec<String>) {
        if !segments.is_empty() {
            self.found.push(segments);
        }
    }

    fn use_tree(&mut self, prefix: &[String], tree: &syn::UseTree) {
        let with = |name: String| {
            let mut p = prefix.to_vec();
            p.push(name);
            p
        };
        match tree {
            syn::UseTree::Path(p) => self.use_tree(&with(p.ident.to_string()), &p.tree),
            syn::UseTree::Name(n) => self.push(with(n.ident.to_string())),
            syn::UseTree::Rename(r) => self.push(with(r.ident.to_string())),
            syn::UseTree::Glob(_) => self.push(prefix.to_vec()),
            syn::UseTree::Group(g) => {
                for t in &g.items {
                    self.use_tree(prefix, t);
                }
            }
        }
    }
}

impl<'ast> Visit<'ast> for Paths {
    fn visit_item_use(&mut self, item: &'ast syn::ItemUse) {
        self.use_tree(&[], &item.tree);
    }

    fn visit_path(&mut self, path: &'ast syn::Path) {
        self.push(path.segments.iter().map(|s| s.ident.to_string()).collect());
        syn::visit::visit_path(self, path);
    }

    /// `pub(super)` and the like restrict visibility; they import nothing.
    fn visit_vis_restricted(&mut self, _: &'ast syn::VisRestricted) {}

    /// Tests beside the code may use anything: they are not part of the
    /// module's dependencies.
    fn visit_item_mod(&mut self, item: &'ast syn::ItemMod) {
        let is_test = item.attrs.iter().any(|a| {
            a.path().is_ident("cfg") && a.parse_args::<syn::Ident>().is_ok_and(|i| i == "test")
        });
        if !is_test {
            syn::visit::visit_item_mod(self, item);
        }
    }
}

/// The deepest module of `modules` that a path from `from` names.
fn resolve(
    modules: &BTreeMap<ModulePath, Module>,
    from: &ModulePath,
    path: &[String],
) -> Option<ModulePath> {
    let first = path.first()?.as_str();
    let child = {
        let mut c = from.clone();
        c.push(first.to_string());
        modules.contains_key(&c)
    };
    let mut base: ModulePath = match first {
        "crate" => Vec::new(),
        "self" | "super" => from.clone(),
        // A path that starts at a child module, as a parent may write it.
        _ if child => from.clone(),
        _ => return None,
    };
    let mut rest = match first {
        "crate" | "self" => &path[1..],
        _ => path,
    };
    while rest.first().is_some_and(|s| s == "super") {
        base.pop()?;
        rest = &rest[1..];
    }
    for segment in rest {
        let mut deeper = base.clone();
        deeper.push(segment.clone());
        if modules.contains_key(&deeper) {
            base = deeper;
        } else {
            break;
        }
    }
    Some(base)
}

/// Module → the modules it imports (itself excluded), each with a path that
/// names it, for the message.
type Graph = BTreeMap<ModulePath, BTreeMap<ModulePath, String>>;

fn import_graph(modules: &BTreeMap<ModulePath, Module>) -> Graph {
    modules
        .iter()
        .map(|(name, module)| {
            let mut paths = Paths::default();
            paths.visit_file(&module.syntax);
            let mut targets = BTreeMap::new();
            for p in &paths.found {
                if let Some(t) = resolve(modules, name, p).filter(|t| t != name) {
                    targets.entry(t).or_insert_with(|| p.join("::"));
                }
            }
            (name.clone(), targets)
        })
        .collect()
}

fn show(m: &ModulePath) -> String {
    if m.is_empty() {
        "crate".to_string()
    } else {
        m.join("::")
    }
}

/// The cycles of a graph: its strongly connected components with more than
/// one module (Tarjan's algorithm).
fn cycles(graph: &Graph) -> Vec<Vec<ModulePath>> {
    struct State<'g> {
        graph: &'g Graph,
        index: BTreeMap<&'g ModulePath, usize>,
        low: BTreeMap<&'g ModulePath, usize>,
        stack: Vec<&'g ModulePath>,
        on_stack: BTreeSet<&'g ModulePath>,
        out: Vec<Vec<ModulePath>>,
    }
    fn visit<'g>(s: &mut State<'g>, v: &'g ModulePath) {
        let n = s.index.len();
        s.index.insert(v, n);
        s.low.insert(v, n);
        s.stack.push(v);
        s.on_stack.insert(v);
        let graph = s.graph;
        for w in graph.get(v).into_iter().flat_map(|t| t.keys()) {
            let Some((w, _)) = graph.get_key_value(w) else {
                continue;
            };
            if !s.index.contains_key(w) {
                visit(s, w);
                let low = s.low[v].min(s.low[w]);
                s.low.insert(v, low);
            } else if s.on_stack.contains(w) {
                let low = s.low[v].min(s.index[w]);
                s.low.insert(v, low);
            }
        }
        if s.low[v] == s.index[v] {
            let mut component = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on_stack.remove(w);
                component.push(w.clone());
                if w == v {
                    break;
                }
            }
            if component.len() > 1 {
                s.out.push(component);
            }
        }
    }
    let mut state = State {
        graph,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        out: Vec::new(),
    };
    for v in graph.keys() {
        if !state.index.contains_key(v) {
            visit(&mut state, v);
        }
    }
    state.out
}

#[test]
fn no_module_imports_one_that_imports_it_back() {
    let modules = library();
    assert!(modules.len() > 20, "found only {} modules", modules.len());
    let graph = import_graph(&modules);
    let found = cycles(&graph);
    let text: Vec<String> = found
        .iter()
        .map(|c| {
            let members: BTreeSet<&ModulePath> = c.iter().collect();
            let edges: Vec<String> = c
                .iter()
                .flat_map(|m| {
                    graph[m]
                        .iter()
                        .filter(|(t, _)| members.contains(t))
                        .map(move |(t, path)| format!("{} → {} ({path})", show(m), show(t)))
                })
                .collect();
            edges.join("\n  ")
        })
        .collect();
    assert!(found.is_empty(), "import cycles:\n{}", text.join("\n"));
}

/// A library made of source snippets, by module path, to try a check on.
fn modules_of(sources: &[(&[&str], &str)]) -> BTreeMap<ModulePath, Module> {
    sources
        .iter()
        .map(|(name, text)| {
            (
                name.iter().map(|n| n.to_string()).collect(),
                Module {
                    file: PathBuf::new(),
                    syntax: syn::parse_file(text).unwrap(),
                },
            )
        })
        .collect()
}

/// The checker itself finds a cycle when there is one, through a third module
/// and through `super`.
#[test]
fn the_cycle_check_can_fail() {
    let modules = modules_of(&[
        (&[], "pub mod a; pub mod b; pub mod c;"),
        (&["a"], "use crate::b::Thing;"),
        (&["b"], "pub fn f() { crate::c::g() }"),
        (&["c"], "use super::a::X;"),
    ]);
    let found = cycles(&import_graph(&modules));
    assert_eq!(found.len(), 1);
    assert_eq!(found[0].len(), 3);
}

/// The science (everything outside `tui`) names neither the interface nor a
/// terminal crate: the interface depends on it, never the reverse.
#[test]
fn the_science_knows_nothing_of_the_terminal() {
    let modules = library();
    let graph = import_graph(&modules);
    for (name, targets) in &graph {
        if name.first().is_some_and(|n| n == "tui") {
            continue;
        }
        for t in targets.keys() {
            assert!(
                t.first().is_none_or(|n| n != "tui") || name.is_empty(),
                "{} imports {}",
                show(name),
                show(t)
            );
        }
        let text = std::fs::read_to_string(&modules[name].file).unwrap();
        for terminal in ["ratatui", "crossterm"] {
            assert!(
                !text.contains(terminal),
                "{} names {terminal}",
                modules[name].file.display()
            );
        }
    }
}

/// The interface's model (`tui::app`) knows no terminal: it names no
/// terminal crate, and imports none of the interface around it (the keys,
/// the view, the runtime's threads), which depend on it instead. Actions
/// come in as its own `Action`, and what it wants done goes out as effects.
#[test]
fn the_interface_model_knows_nothing_of_the_terminal() {
    let modules = library();
    let graph = import_graph(&modules);
    let model = ["tui".to_string(), "app".to_string()];
    let in_model = |m: &ModulePath| m.starts_with(&model);
    let found: Vec<&ModulePath> = modules.keys().filter(|m| in_model(m)).collect();
    assert!(found.len() > 5, "found only {} model modules", found.len());
    for name in found {
        let file = &modules[name].file;
        let text = std::fs::read_to_string(file).unwrap();
        for terminal in ["crossterm", "ratatui"] {
            assert!(
                !text.contains(terminal),
                "{} names {terminal}",
                file.display()
            );
        }
        for (t, path) in &graph[name] {
            assert!(
                in_model(t) || t.first().is_none_or(|n| n != "tui"),
                "{} imports {} ({path})",
                show(name),
                show(t)
            );
        }
    }
}

/// One job per file: `main.rs` only parses arguments and dispatches, and no
/// file under `src/` is over 700 lines.
#[test]
fn files_stay_small() {
    let mut files = Vec::new();
    rust_files(&src(), &mut files);
    for file in files {
        let lines = std::fs::read_to_string(&file).unwrap().lines().count();
        let limit = if file.ends_with("main.rs") { 300 } else { 700 };
        assert!(
            lines <= limit,
            "{} has {lines} lines (at most {limit})",
            file.display()
        );
    }
}

/// The lowest floor: the modules every other may use, which use none of
/// the rest. Input checking (`checks`) and the formatting of numbers and
/// tables (`format`) live here, with errors and geometry.
const FOUNDATION: [&str; 4] = ["error", "geometry", "checks", "format"];

/// The edges that leave the foundation for a module above it.
fn upward(graph: &Graph) -> Vec<String> {
    let on_floor = |m: &ModulePath| m.first().is_some_and(|n| FOUNDATION.contains(&n.as_str()));
    graph
        .iter()
        .filter(|(m, _)| on_floor(m))
        .flat_map(|(m, targets)| {
            targets
                .iter()
                .filter(|(t, _)| !on_floor(t) && !t.is_empty())
                .map(move |(t, path)| format!("{} → {} ({path})", show(m), show(t)))
        })
        .collect()
}

/// No arrow runs from the lowest floor back up: input checking and number
/// formatting reach for nothing of the model, the formats or the interface.
#[test]
fn the_foundation_imports_nothing_above_it() {
    let graph = import_graph(&library());
    for floor in FOUNDATION {
        assert!(
            graph.contains_key(&vec![floor.to_string()]),
            "no module {floor}"
        );
    }
    let found = upward(&graph);
    assert!(found.is_empty(), "upward imports:\n{}", found.join("\n"));
    // The check finds one where there is one.
    let modules = modules_of(&[
        (&[], "pub mod format; pub mod report;"),
        (&["format"], "use crate::report::Thing;"),
        (&["report"], "use crate::format::number;"),
    ]);
    assert_eq!(upward(&import_graph(&modules)).len(), 1);
}

/// The command line's failure is typed to the end: no string becomes a
/// failure by `?` (each says what kind it is), and the exit status is chosen
/// in one place, `Failure::status`.
#[test]
fn a_failure_is_typed_and_its_status_chosen_in_one_place() {
    let cli = src().join("cli");
    let mut files = vec![src().join("main.rs")];
    rust_files(&cli, &mut files);
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        for forbidden in [
            "impl From<String> for Failure",
            "impl From<&str> for Failure",
            "process::exit(",
        ] {
            assert!(!text.contains(forbidden), "{}: {forbidden}", file.display());
        }
        // An exit code from a number rather than a status (main's
        // `ExitCode::from(failure.status())` is the one use).
        for (at, _) in text.match_indices("ExitCode::from(") {
            assert!(
                text[at..].starts_with("ExitCode::from(failure.status())"),
                "{}: an exit code not from Failure::status",
                file.display()
            );
        }
        let statuses = ["BAD_INPUT", "WORK_FAILED", "NO_TERMINAL", "SIGNAL_BASE"]
            .map(|s| format!("status::{s}"));
        let inside_status_fn = |at: usize| {
            text[..at]
                .rfind("pub fn status(&self) -> u8")
                .is_some_and(|start| !text[start..at].contains("\n    }\n"))
        };
        for s in &statuses {
            for (at, _) in text.match_indices(s.as_str()) {
                assert!(
                    file.ends_with("cli/mod.rs") && inside_status_fn(at),
                    "{}: {s} outside Failure::status",
                    file.display()
                );
            }
        }
    }
}

/// The most fields the interface's state, `App`, may have: it stays
/// readable in one screen, and new state goes into the part it belongs to
/// (a knee's session, the selection, the layers, the edits).
const APP_FIELDS: usize = 14;

#[test]
fn the_interface_state_stays_readable_in_one_screen() {
    let path = src().join("tui/app/mod.rs");
    let file = syn::parse_file(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let app = file
        .items
        .iter()
        .find_map(|item| match item {
            syn::Item::Struct(s) if s.ident == "App" => Some(s),
            _ => None,
        })
        .expect("src/tui/app/mod.rs defines App");
    let fields = app.fields.len();
    assert!(
        fields <= APP_FIELDS,
        "App has {fields} fields (at most {APP_FIELDS}): put the new state in the part it belongs to"
    );
}
