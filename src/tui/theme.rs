//! How the interface looks: named styles for every role (text, axes,
//! conditions, warnings, focus), a dark and a light palette, and the glyphs
//! that tell conditions apart without colour (`NO_COLOR`) and without Unicode
//! (`--ascii`). A condition has one glyph and one colour everywhere: on the
//! plot, in its legend, in the readout and in the peaks.

use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::Marker;

/// The palette: dark for a terminal, light for a projector (dark ink on a
/// white ground).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Palette {
    #[default]
    Dark,
    Light,
}

impl Palette {
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "dark" => Some(Palette::Dark),
            "light" => Some(Palette::Light),
            _ => None,
        }
    }
}

/// How to draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Theme {
    /// Colours at all (off with `NO_COLOR`).
    pub color: bool,
    /// Plain characters only, for fonts without Braille and symbols.
    pub ascii: bool,
    pub palette: Palette,
}

/// The series' colours: the same hue for a condition in both palettes
/// (blue, orange, green, magenta, …), light on dark and dark on light.
const DARK_SERIES: [Color; 8] = [
    Color::Cyan,
    Color::Yellow,
    Color::LightGreen,
    Color::LightMagenta,
    Color::LightRed,
    Color::LightBlue,
    Color::White,
    Color::Gray,
];

const LIGHT_SERIES: [Color; 8] = [
    Color::Blue,
    Color::Rgb(170, 90, 0),
    Color::Rgb(0, 120, 0),
    Color::Magenta,
    Color::Red,
    Color::Rgb(0, 120, 140),
    Color::Black,
    Color::DarkGray,
];

/// A condition's glyph is filled; the same condition of the compared knee
/// has it hollow (`●` and `○`), so that no glyph means two things.
const UNICODE_GLYPHS: [char; 8] = ['●', '◆', '■', '▲', '▼', '★', '♠', '♣'];
const UNICODE_COMPARED: [char; 8] = ['○', '◇', '□', '△', '▽', '☆', '♤', '♧'];
/// No ASCII glyph means anything else in an ASCII frame: not `+` (a
/// corner, a sign), `#` and `=` (the focused border), `*` (above 1 × MIF),
/// `%`, `!`, `X`, `x`, `-`, `:`, `.`, `^`, `<`, `>`, `v`, nor a ligament's or
/// the knee drawing's letter. The compared knee's are capitals.
const ASCII_GLYPHS: [char; 8] = ['o', '@', '&', '$', '~', 'z', 'n', 'w'];
const ASCII_COMPARED: [char; 8] = ['O', 'G', 'S', 'Y', 'E', 'Z', 'N', 'W'];

/// Each ligament's glyph on the ligament plot: letters, so that none is
/// mistaken for a condition's (aACL, pACL, aPCL, pPCL, MCL, LCL, capsule).
const LIGAMENT_GLYPHS: [char; 7] = ['a', 'p', 'A', 'P', 'M', 'L', 'C'];

impl Theme {
    pub const PLAIN: Theme = Theme {
        color: false,
        ascii: false,
        palette: Palette::Dark,
    };

    fn fg(&self, dark: Color, light: Color) -> Style {
        if !self.color {
            return Style::default();
        }
        Style::default().fg(match self.palette {
            Palette::Dark => dark,
            Palette::Light => light,
        })
    }

    /// The whole frame's ground: the light palette paints it white.
    pub fn base(&self) -> Style {
        match (self.color, self.palette) {
            (true, Palette::Light) => Style::default().fg(Color::Black).bg(Color::White),
            _ => Style::default(),
        }
    }

    /// The n-th series' (condition's) colour.
    pub fn series_color(&self, n: usize) -> Option<Color> {
        self.color.then(|| match self.palette {
            Palette::Dark => DARK_SERIES[n % DARK_SERIES.len()],
            Palette::Light => LIGHT_SERIES[n % LIGHT_SERIES.len()],
        })
    }

    pub fn series(&self, n: usize) -> Style {
        match self.series_color(n) {
            Some(c) => Style::default().fg(c),
            None => Style::default(),
        }
    }

    /// The n-th series' glyph: the same on the plot, in the legend, in the
    /// readout and in the peaks.
    pub fn glyph(&self, n: usize) -> char {
        if self.ascii {
            ASCII_GLYPHS[n % ASCII_GLYPHS.len()]
        } else {
            UNICODE_GLYPHS[n % UNICODE_GLYPHS.len()]
        }
    }

    /// The compared knee's n-th condition's glyph: its condition's, hollow
    /// (a capital in ASCII).
    pub fn compared_glyph(&self, n: usize) -> char {
        if self.ascii {
            ASCII_COMPARED[n % ASCII_COMPARED.len()]
        } else {
            UNICODE_COMPARED[n % UNICODE_COMPARED.len()]
        }
    }

    /// The compared knee's n-th condition's style: its condition's colour,
    /// dimmer (its line is dashed too: see the plot).
    pub fn compared_series(&self, n: usize) -> Style {
        match self.series_color(n) {
            Some(c) => Style::default().fg(c).add_modifier(Modifier::DIM),
            None => Style::default(),
        }
    }

    /// What draws the n-th series' line: Braille dots, or in ASCII the
    /// series' own glyph in every cell it crosses.
    pub fn line_marker(&self, n: usize) -> Marker {
        if self.ascii {
            Marker::Custom(self.glyph(n))
        } else {
            Marker::Braille
        }
    }

    /// A ligament's glyph on the ligament plot (the same in both fonts).
    pub fn ligament_glyph(&self, l: crate::ligament::Ligament) -> char {
        LIGAMENT_GLYPHS[l.index()]
    }

    /// The minimum activation's line on the hamstring plot.
    pub fn minimum_glyph(&self) -> char {
        if self.ascii { '.' } else { '·' }
    }

    /// After a control's value where there is no room to say what it was:
    /// edited (never `*`, which marks an activation above 1 × MIF).
    pub fn edited_mark(&self) -> char {
        if self.ascii { '\'' } else { '•' }
    }

    /// The cursor's mark under an axis.
    pub fn cursor_mark(&self) -> &'static str {
        if self.ascii { "^" } else { "↑" }
    }

    /// A tick on a vertical axis, after its label.
    pub fn tick(&self) -> char {
        if self.ascii { '|' } else { '┤' }
    }

    /// The line under a plot's axis, and the compensation window on it.
    pub fn axis_line(&self) -> char {
        if self.ascii { '-' } else { '─' }
    }

    pub fn window_line(&self) -> char {
        if self.ascii { '=' } else { '═' }
    }

    /// Arrows that say rows are hidden above or below.
    pub fn more_below(&self) -> &'static str {
        if self.ascii { "v" } else { "↓" }
    }

    pub fn more_above(&self) -> &'static str {
        if self.ascii { "^" } else { "↑" }
    }

    /// The name of the line at 1 × the maximal isometric force.
    pub fn mif_label(&self) -> &'static str {
        if self.ascii { "1 x MIF" } else { "1 × MIF" }
    }

    /// The mark of a sample with no equilibrium.
    pub fn infeasible_glyph(&self) -> char {
        if self.ascii { 'X' } else { '✕' }
    }

    /// The mark of a sample whose compensation target no activation reaches.
    pub fn unreachable_glyph(&self) -> char {
        '!'
    }

    /// A compensation target's mark.
    pub fn target_glyph(&self) -> char {
        if self.ascii { '-' } else { '╌' }
    }

    /// A dashed vertical line (toe-off).
    pub fn dashed_vertical(&self) -> char {
        if self.ascii { ':' } else { '┊' }
    }

    /// A dashed horizontal line (zero, 1 × MIF).
    pub fn dashed_horizontal(&self) -> char {
        if self.ascii { '-' } else { '┄' }
    }

    /// A degree sign as the theme writes it after a number.
    pub fn degrees(&self) -> &'static str {
        if self.ascii { " deg" } else { "°" }
    }

    /// What stands in an ASCII frame for a character that is not ASCII
    /// (text the model writes, such as an arrow in a message or a unit).
    pub fn ascii_for(c: char) -> char {
        match c {
            '·' | '•' => '.',
            '–' | '—' | '─' | '┄' | '╌' | '═' => '-',
            '│' | '┊' | '║' => '|',
            '←' | '∠' => '<',
            '→' | '▶' => '>',
            '↑' => '^',
            '↓' => 'v',
            '°' => 'd',
            '×' | '✕' => 'x',
            // Not `~`, an ASCII condition glyph.
            '…' => '_',
            c if c.is_ascii() => c,
            _ => '?',
        }
    }

    pub fn text(&self) -> Style {
        self.base()
    }

    /// Less important text: units, slack ligaments, the window's label.
    /// On the light ground a dark grey of its own, not the terminal's grey
    /// (often too pale to read on a projector).
    pub fn dim(&self) -> Style {
        self.fg(Color::Gray, Color::Rgb(85, 85, 85))
    }

    pub fn axis(&self) -> Style {
        self.fg(Color::Gray, Color::Rgb(60, 60, 60))
    }

    /// Headings: bold in the text's colour, never faint.
    pub fn heading(&self) -> Style {
        self.text().add_modifier(Modifier::BOLD)
    }

    pub fn bold(&self) -> Style {
        Style::default().add_modifier(Modifier::BOLD)
    }

    /// A warning or a message for the user.
    pub fn warning(&self) -> Style {
        self.fg(Color::Yellow, Color::Rgb(150, 60, 0))
            .add_modifier(Modifier::BOLD)
    }

    /// The cursor's column on a plot, and the selected control.
    pub fn cursor(&self) -> Style {
        Style::default().add_modifier(Modifier::REVERSED)
    }

    /// The compensation window's ground on a plot (colour only; without
    /// colour the window is marked under the axis).
    pub fn window(&self) -> Style {
        if !self.color {
            return Style::default();
        }
        Style::default().bg(match self.palette {
            Palette::Dark => Color::Rgb(40, 40, 60),
            Palette::Light => Color::Rgb(225, 230, 245),
        })
    }

    /// A loaded ligament, a slack one, and the most loaded.
    pub fn loaded(&self) -> Style {
        self.fg(Color::Cyan, Color::Blue)
    }

    pub fn muscle(&self) -> Style {
        self.fg(Color::LightRed, Color::Red)
    }

    pub fn contact(&self) -> Style {
        self.fg(Color::LightGreen, Color::Rgb(0, 120, 0))
    }

    pub fn bone(&self) -> Style {
        self.fg(Color::White, Color::Black)
    }

    pub fn patella(&self) -> Style {
        self.fg(Color::Yellow, Color::Rgb(170, 90, 0))
    }

    /// The colour a canvas shape takes for a style (canvas shapes carry a
    /// colour, not a style).
    pub fn color_of(&self, style: Style) -> Color {
        style.fg.unwrap_or(Color::Reset)
    }
}
