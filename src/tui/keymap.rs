//! The interface's keys: every action a key can trigger, the default bindings,
//! and the help screen generated from them, so that help always matches.

use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

pub use super::app::Action;

/// A key, as bindings name it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Key {
    Char(char),
    Ctrl(char),
    Code(KeyCode),
    /// A code with Shift held.
    Shift(KeyCode),
    /// Any of 1–9.
    Digit,
}

impl Key {
    fn matches(self, event: &KeyEvent) -> bool {
        let shift = event.modifiers.contains(KeyModifiers::SHIFT);
        let ctrl = event.modifiers.contains(KeyModifiers::CONTROL);
        match (self, event.code) {
            (Key::Ctrl(c), KeyCode::Char(d)) => ctrl && c == d,
            (Key::Char(c), KeyCode::Char(d)) => !ctrl && c == d,
            (Key::Digit, KeyCode::Char(d)) => !ctrl && ('1'..='9').contains(&d),
            (Key::Shift(code), other) => shift && code == other,
            (Key::Code(code), other) => !shift && code == other,
            _ => false,
        }
    }

    /// How help writes the key.
    pub fn name(self) -> String {
        let code = |c: KeyCode| match c {
            KeyCode::Left => "←".to_string(),
            KeyCode::Right => "→".to_string(),
            KeyCode::Up => "↑".to_string(),
            KeyCode::Down => "↓".to_string(),
            KeyCode::Tab | KeyCode::BackTab => "Tab".to_string(),
            KeyCode::Esc => "Esc".to_string(),
            other => format!("{other:?}"),
        };
        match self {
            // Terminals send Shift-Tab as BackTab, with or without Shift.
            Key::Code(KeyCode::BackTab) | Key::Shift(KeyCode::BackTab) => "Shift-Tab".to_string(),
            Key::Char(' ') => "Space".to_string(),
            Key::Char(c) => c.to_string(),
            Key::Ctrl(c) => format!("Ctrl-{}", c.to_ascii_uppercase()),
            Key::Code(c) => code(c),
            Key::Shift(c) => format!("Shift-{}", code(c)),
            Key::Digit => "1–9".to_string(),
        }
    }
}

/// One binding: the keys, the action, and what it does in words.
pub struct Binding {
    pub keys: &'static [Key],
    pub action: Action,
    pub help: &'static str,
}

use Key::{Char, Code, Ctrl, Digit, Shift};

/// The key map: dispatch and help both read it, so help always matches.
pub const BINDINGS: &[Binding] = &[
    Binding {
        keys: &[Char('q')],
        action: Action::Quit,
        help: "close help, picker, trade-off, layout, focus, compare; then quit (asks if unsaved)",
    },
    Binding {
        keys: &[Code(KeyCode::Esc)],
        action: Action::Escape,
        help: "as q, but from the plain view asks (twice quits; never over unsaved edits)",
    },
    Binding {
        keys: &[Ctrl('c')],
        action: Action::ForceQuit,
        help: "quit at once",
    },
    Binding {
        keys: &[Char('?')],
        action: Action::ToggleHelp,
        help: "show or hide this help",
    },
    Binding {
        keys: &[Code(KeyCode::Tab)],
        action: Action::FocusNext,
        help: "focus the next pane (plot, controls, peaks)",
    },
    Binding {
        keys: &[Shift(KeyCode::BackTab), Code(KeyCode::BackTab)],
        action: Action::FocusPrevious,
        help: "focus the previous pane (comparing: the peaks of both knees)",
    },
    Binding {
        keys: &[Code(KeyCode::Up), Char('k')],
        action: Action::Up,
        help: "previous plot, control or peaks row (by focus)",
    },
    Binding {
        keys: &[Code(KeyCode::Down), Char('j')],
        action: Action::Down,
        help: "next plot, control or peaks row (by focus)",
    },
    Binding {
        keys: &[Code(KeyCode::Left), Char('h'), Char('-')],
        action: Action::Decrease,
        help: "cursor back, or the focused control down",
    },
    Binding {
        keys: &[Code(KeyCode::Right), Char('l'), Char('+')],
        action: Action::Increase,
        help: "cursor on, or the focused control up",
    },
    Binding {
        keys: &[Shift(KeyCode::Left), Char('H'), Char('_')],
        action: Action::DecreaseMore,
        help: "10 samples back, or a big step down",
    },
    Binding {
        keys: &[Shift(KeyCode::Right), Char('L'), Char('=')],
        action: Action::IncreaseMore,
        help: "10 samples on, or a big step up",
    },
    Binding {
        keys: &[Char(',')],
        action: Action::CursorBack,
        help: "cursor back one sample, whatever has focus",
    },
    Binding {
        keys: &[Char('.')],
        action: Action::CursorOn,
        help: "cursor on one sample, whatever has focus",
    },
    Binding {
        keys: &[Char('<')],
        action: Action::CursorBackMore,
        help: "cursor back 10 samples",
    },
    Binding {
        keys: &[Char('>')],
        action: Action::CursorOnMore,
        help: "cursor on 10 samples",
    },
    Binding {
        keys: &[Digit],
        action: Action::SelectCondition(0),
        help: "select a condition (and show it)",
    },
    Binding {
        keys: &[Char('c')],
        action: Action::ToggleShown,
        help: "show or hide the selected condition on the plot",
    },
    Binding {
        keys: &[Char('a')],
        action: Action::ShowAll,
        help: "show every condition",
    },
    Binding {
        keys: &[Char('o')],
        action: Action::ShowOnly,
        help: "show only the selected condition",
    },
    Binding {
        keys: &[Char('p')],
        action: Action::NextPlot,
        help: "next plot",
    },
    Binding {
        keys: &[Char('P')],
        action: Action::PreviousPlot,
        help: "previous plot",
    },
    Binding {
        keys: &[Char('m')],
        action: Action::NextMode,
        help: "plot style: overlay, strips, difference from healthy",
    },
    Binding {
        keys: &[Char('t')],
        action: Action::ToggleTradeOff,
        help: "the compensation trade-off, 0 to 100 %",
    },
    Binding {
        keys: &[Char('v')],
        action: Action::NextPanel,
        help: "next panel (compare, detail, knee, peaks)",
    },
    Binding {
        keys: &[Char('f')],
        action: Action::TogglePresentation,
        help: "presentation: the plot has the screen, values at the cursor",
    },
    Binding {
        keys: &[Char(' ')],
        action: Action::TogglePlay,
        help: "play or pause the gait cycle",
    },
    Binding {
        keys: &[Char('[')],
        action: Action::Slower,
        help: "play slower",
    },
    Binding {
        keys: &[Char(']')],
        action: Action::Faster,
        help: "play faster",
    },
    Binding {
        keys: &[Char('r')],
        action: Action::Reset,
        help: "reset every parameter to the scenario's (asks first)",
    },
    Binding {
        keys: &[Char('y')],
        action: Action::Confirm,
        help: "yes, reset (after r)",
    },
    Binding {
        keys: &[Char('u')],
        action: Action::Undo,
        help: "undo the last edit (a step, a cut, a reset)",
    },
    Binding {
        keys: &[Ctrl('r')],
        action: Action::Redo,
        help: "redo what u undid",
    },
    Binding {
        keys: &[Char('e')],
        action: Action::Export,
        help: "export the results (CSV; in the trade-off, its sweep), asks the name",
    },
    Binding {
        keys: &[Char('s')],
        action: Action::Save,
        help: "save the edited parameters (scenario TOML), asks the name",
    },
    Binding {
        keys: &[Char('w')],
        action: Action::WriteFigure,
        help: "write the plot as a figure (SVG and PNG), asks the name",
    },
    Binding {
        keys: &[Char('O')],
        action: Action::OpenPicker,
        help: "open another scenario (the scenario picker)",
    },
    Binding {
        keys: &[Code(KeyCode::Enter)],
        action: Action::Choose,
        help: "type a focused control's value; in the picker: open the picked one",
    },
    Binding {
        keys: &[Char('C')],
        action: Action::Compare,
        help: "in the picker: compare with it; else stop comparing",
    },
    Binding {
        keys: &[Char('b')],
        action: Action::CompareScope,
        help: "comparing: the 2nd knee's curves for one or all conditions",
    },
];

/// The action of a key press, if it has one.
pub fn action_for(event: KeyEvent) -> Option<Action> {
    let binding = BINDINGS
        .iter()
        .find(|b| b.keys.iter().any(|k| k.matches(&event)))?;
    Some(match (binding.action, event.code) {
        (Action::SelectCondition(_), KeyCode::Char(d)) => {
            Action::SelectCondition(d as usize - '1' as usize)
        }
        (action, _) => action,
    })
}

/// The action of a key press in the interface as it stands: while a line is
/// typed (a value, a file name), every printable key types, Backspace
/// erases, Enter takes the line and Esc cancels it.
pub fn action_in(app: &super::app::App, event: KeyEvent) -> Option<Action> {
    if app.prompt().is_none() {
        return action_for(event);
    }
    let ctrl = event.modifiers.contains(KeyModifiers::CONTROL);
    match event.code {
        KeyCode::Char('c') if ctrl => Some(Action::ForceQuit),
        KeyCode::Char(c) if !ctrl => Some(Action::Type(c)),
        KeyCode::Backspace => Some(Action::Erase),
        KeyCode::Enter => Some(Action::Choose),
        KeyCode::Esc => Some(Action::Escape),
        _ => None,
    }
}

/// The help screen's lines: each binding's keys and what it does.
pub fn help_lines() -> Vec<(String, &'static str)> {
    BINDINGS
        .iter()
        .map(|b| {
            let mut names: Vec<String> = b.keys.iter().map(|k| k.name()).collect();
            names.dedup();
            (names.join(" "), b.help)
        })
        .collect()
}

/// Parses a key sequence as `kneesim render --keys` takes it: characters stand
/// for themselves; `<Tab>`, `<S-Tab>`, `<Left>`, `<Right>`, `<Up>`, `<Down>`,
/// `<Esc>`, `<Enter>`, `<BS>` (Backspace), `<Space>`, `<S-Left>`, `<S-Right>`, `<C-c>`, `<C-r>`
/// for the others.
pub fn parse_keys(keys: &str) -> Result<Vec<KeyEvent>, String> {
    let mut out = Vec::new();
    let mut chars = keys.chars();
    while let Some(c) = chars.next() {
        if c != '<' {
            out.push(KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE));
            continue;
        }
        let name: String = chars.by_ref().take_while(|c| *c != '>').collect();
        let event = match name.as_str() {
            "Tab" => KeyEvent::new(KeyCode::Tab, KeyModifiers::NONE),
            "S-Tab" => KeyEvent::new(KeyCode::BackTab, KeyModifiers::SHIFT),
            "Left" => KeyEvent::new(KeyCode::Left, KeyModifiers::NONE),
            "Right" => KeyEvent::new(KeyCode::Right, KeyModifiers::NONE),
            "S-Left" => KeyEvent::new(KeyCode::Left, KeyModifiers::SHIFT),
            "S-Right" => KeyEvent::new(KeyCode::Right, KeyModifiers::SHIFT),
            "Up" => KeyEvent::new(KeyCode::Up, KeyModifiers::NONE),
            "Down" => KeyEvent::new(KeyCode::Down, KeyModifiers::NONE),
            "Esc" => KeyEvent::new(KeyCode::Esc, KeyModifiers::NONE),
            "Enter" => KeyEvent::new(KeyCode::Enter, KeyModifiers::NONE),
            "BS" => KeyEvent::new(KeyCode::Backspace, KeyModifiers::NONE),
            "Space" => KeyEvent::new(KeyCode::Char(' '), KeyModifiers::NONE),
            "C-c" => KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL),
            "C-r" => KeyEvent::new(KeyCode::Char('r'), KeyModifiers::CONTROL),
            "lt" => KeyEvent::new(KeyCode::Char('<'), KeyModifiers::NONE),
            other => {
                return Err(format!(
                    "unknown key <{other}> (expected Tab, S-Tab, Left, Right, S-Left, S-Right, Up, Down, Esc, Enter, BS, Space, C-c, C-r or lt)"
                ));
            }
        };
        out.push(event);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn press(code: KeyCode, modifiers: KeyModifiers) -> Option<Action> {
        action_for(KeyEvent::new(code, modifiers))
    }

    #[test]
    fn conventional_keys() {
        assert_eq!(
            press(KeyCode::Char('q'), KeyModifiers::NONE),
            Some(Action::Quit)
        );
        assert_eq!(
            press(KeyCode::Esc, KeyModifiers::NONE),
            Some(Action::Escape)
        );
        assert_eq!(
            press(KeyCode::Char('c'), KeyModifiers::CONTROL),
            Some(Action::ForceQuit)
        );
        assert_eq!(
            press(KeyCode::Char('c'), KeyModifiers::NONE),
            Some(Action::ToggleShown)
        );
        assert_eq!(
            press(KeyCode::Left, KeyModifiers::NONE),
            Some(Action::Decrease)
        );
        assert_eq!(
            press(KeyCode::Left, KeyModifiers::SHIFT),
            Some(Action::DecreaseMore)
        );
        assert_eq!(
            press(KeyCode::Char('L'), KeyModifiers::SHIFT),
            Some(Action::IncreaseMore)
        );
        assert_eq!(
            press(KeyCode::BackTab, KeyModifiers::SHIFT),
            Some(Action::FocusPrevious)
        );
        assert_eq!(
            press(KeyCode::Char('?'), KeyModifiers::SHIFT),
            Some(Action::ToggleHelp)
        );
        assert_eq!(
            press(KeyCode::Char('3'), KeyModifiers::NONE),
            Some(Action::SelectCondition(2))
        );
        assert_eq!(press(KeyCode::Char('x'), KeyModifiers::NONE), None);
    }

    /// No two bindings claim one key, and help writes every binding.
    #[test]
    fn bindings_are_unique_and_all_in_help() {
        let keys: Vec<Key> = BINDINGS
            .iter()
            .flat_map(|b| b.keys.iter().copied())
            .collect();
        for (i, k) in keys.iter().enumerate() {
            assert!(!keys[i + 1..].contains(k), "{k:?} is bound twice");
        }
        let help = help_lines();
        assert_eq!(help.len(), BINDINGS.len());
        assert!(
            help.iter()
                .any(|(keys, what)| keys == "Ctrl-C" && *what == "quit at once"),
            "{help:?}"
        );
    }

    #[test]
    fn key_sequences_parse() {
        let keys = parse_keys("2<Tab><Right>l<S-Tab>").unwrap();
        assert_eq!(keys.len(), 5);
        assert_eq!(keys[1].code, KeyCode::Tab);
        assert_eq!(keys[4].code, KeyCode::BackTab);
        assert!(parse_keys("<Nope>").is_err());
    }
}
