//! Typing a line: a value into a control (Enter on a number control), or
//! the name a save or an export is written under (`s`, `e`, with a free
//! default). The line takes every printable key (q too); the first one
//! typed replaces what is offered, Backspace edits it instead; Enter takes
//! the line, Esc cancels. A value out of the control's
//! bounds, or a name that would write over a file, is refused and said,
//! and the line stays open to be corrected.

use std::path::Path;

use super::controls::Control;
use super::layers::{Layer, Prompt, Purpose};
use super::{Action, App, Effect, FileKind};

/// The longest line a prompt takes.
const MAX_LENGTH: usize = 120;

impl App {
    /// Enter outside the picker: on a focused number control, asks for its
    /// value; on a ligament, cuts or restores it as → does.
    pub(super) fn enter(&mut self) {
        let control = Control::all()[self.view.control];
        if self.view.focus != Focus::Controls || self.presentation() {
            self.message =
                Some("Enter types a value into the focused control (Tab focuses them)".into());
            return;
        }
        match control {
            Control::Ligament(_) => self.adjust(control, true, false),
            Control::Condition => {
                self.message = Some("← → or 1–9 select a condition".into());
            }
            _ if self.edits_wait() => {}
            _ => {
                let Some(edit) = self.number_edit(control) else {
                    return;
                };
                let Ok(current) = self.edited.doc.number(&edit.path) else {
                    return;
                };
                self.layers.open(Layer::Prompt(Prompt {
                    purpose: Purpose::Value(control),
                    text: edit.spec.show_bare(current),
                    offered: true,
                }));
            }
        }
    }

    /// `s`, `e`, `w`: asks for the name to write under, with a free name
    /// as the default (a figure's named after what it shows, free as its
    /// SVG and as its PNG).
    pub(super) fn ask_file_name(&mut self, kind: FileKind) {
        let (stem, ext) = kind.default_name();
        let stem = match kind {
            FileKind::Figure if self.tradeoff_open() => {
                format!("kneesim-tradeoff-{}", self.plot().key())
            }
            FileKind::Figure => format!("kneesim-{}", self.plot().key()),
            _ => stem.to_string(),
        };
        // A figure's name is free as its SVG and as its PNG.
        let exts: &[&str] = if kind == FileKind::Figure {
            &[ext, "png"]
        } else {
            &[ext]
        };
        let stem = match &self.out_dir {
            Some(dir) => crate::output::fresh_stem(dir, &stem, exts),
            None => stem,
        };
        let name = format!("{stem}.{ext}");
        self.layers.open(Layer::Prompt(Prompt {
            purpose: Purpose::FileName(kind),
            text: name,
            offered: true,
        }));
    }

    /// An action while a line is typed (every character is text there:
    /// `keymap::action_in`); `false` where it acts as anywhere (Ctrl-C).
    pub(super) fn in_prompt(&mut self, action: Action) -> bool {
        let Some(Layer::Prompt(prompt)) = self.layers.top_mut() else {
            return false;
        };
        match action {
            Action::Type(c) if std::mem::take(&mut prompt.offered) => prompt.text = c.to_string(),
            Action::Type(c) if prompt.text.chars().count() < MAX_LENGTH => prompt.text.push(c),
            Action::Type(_) => self.message = Some(format!("at most {MAX_LENGTH} characters")),
            Action::Erase => {
                prompt.offered = false;
                prompt.text.pop();
            }
            Action::Escape | Action::Quit => {
                let what = match prompt.purpose {
                    Purpose::Value(c) => format!("{} kept", c.label()),
                    Purpose::FileName(k) => format!("nothing written (no {} file)", k.what()),
                };
                self.layers.pop();
                self.message = Some(what);
            }
            Action::Choose => {
                let prompt = prompt.clone();
                if self.submit(&prompt) {
                    self.layers.close(&Layer::Prompt(prompt));
                }
            }
            Action::ForceQuit => return false,
            _ => {}
        }
        true
    }

    /// Takes a typed line; `false` where it is refused (said).
    fn submit(&mut self, prompt: &Prompt) -> bool {
        match prompt.purpose {
            Purpose::Value(control) => self.submit_value(control, prompt.text.trim()),
            Purpose::FileName(kind) => self.submit_name(kind, prompt.text.trim()),
        }
    }

    fn submit_value(&mut self, control: Control, text: &str) -> bool {
        let Some(edit) = self.number_edit(control) else {
            return true;
        };
        let spec = edit.spec;
        let shown: f64 = match text.parse() {
            Ok(v) if f64::is_finite(v) => v,
            _ => {
                self.message = Some(format!(
                    "{text:?} is not a number: type {}",
                    control.range().unwrap_or_default()
                ));
                return false;
            }
        };
        let value = shown / spec.scale;
        let (lo, hi) = (spec.min.max(edit.limits.0), spec.max.min(edit.limits.1));
        // A tolerance of a millionth of a step, for values typed in the
        // unit shown (50 % is 0.5 to the last bit).
        let slack = spec.small * 1e-6;
        if value < lo - slack || value > hi + slack {
            self.message = Some(format!(
                "{} must be {} to {}",
                control.label(),
                spec.show(lo),
                spec.show(hi)
            ));
            return false;
        }
        // What the control can show: 50.4 % is 50 %, as a step would leave it.
        let value = spec
            .show_bare(value.clamp(lo, hi))
            .parse::<f64>()
            .map_or(value, |v| v / spec.scale)
            .clamp(lo, hi);
        let Ok(current) = self.edited.doc.number(&edit.path) else {
            return true;
        };
        if value == current {
            self.message = Some(format!(
                "{} is already {}",
                control.label(),
                spec.show(value)
            ));
            return true;
        }
        self.apply_number(&edit, current, value);
        true
    }

    fn submit_name(&mut self, kind: FileKind, text: &str) -> bool {
        let (_, ext) = kind.default_name();
        if text.is_empty() {
            self.message = Some("type a file name (Esc cancels)".into());
            return false;
        }
        if text.contains(['/', '\\']) || text == "." || text == ".." {
            self.message = Some(format!(
                "a file name only: kneesim writes it in {}",
                self.out_dir
                    .as_deref()
                    .map_or(".".into(), |d| d.display().to_string())
            ));
            return false;
        }
        let name = if Path::new(text).extension().is_some_and(|e| e == ext) {
            text.to_string()
        } else {
            format!("{text}.{ext}")
        };
        // A figure is written as its SVG and its PNG: neither may exist.
        let mut names = vec![name.clone()];
        if kind == FileKind::Figure {
            names.push(Path::new(&name).with_extension("png").display().to_string());
        }
        if let Some(dir) = &self.out_dir
            && let Some(taken) = names
                .iter()
                .find(|n| dir.join(n).symlink_metadata().is_ok())
        {
            self.message = Some(format!(
                "{taken} exists: kneesim writes no file over another; type another name"
            ));
            return false;
        }
        self.effects.push(Effect::Write(kind, name));
        true
    }
}

use super::Focus;
