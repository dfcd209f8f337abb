//! `kneesim render`: the interface drawn into a text buffer after an optional
//! key sequence, and printed (headless). The work each key asks for is done
//! before the next, and no wall-clock figure is drawn unless asked for, so
//! every run prints the same bytes. With `--color` the frame is written with
//! its styles as ANSI sequences (`tui::ansi`).

use kneesim::tui::app::PlotKind;
use kneesim::tui::{self, keymap};

use kneesim::tui::theme::Palette;

use super::interactive::Scenarios;
use super::{Failure, Outcome, emit, parse_palette, theme};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub scenarios: Scenarios,
    /// The condition to select.
    #[arg(long, value_name = "NAME")]
    pub condition: Option<String>,
    /// The plot: att, hamstring, quadriceps, tf, pf or ligaments.
    #[arg(long, value_name = "NAME", default_value = "att")]
    pub plot: String,
    /// The cursor's sample (1-based); default: where the interface opens.
    #[arg(long, value_name = "N")]
    pub sample: Option<usize>,
    /// The buffer's size.
    #[arg(long, value_name = "WxH", default_value = "80x24", value_parser = parse_size)]
    pub size: (u16, u16),
    /// Keys to press first: characters, and <Tab>, <S-Tab>, <Left>, <Right>,
    /// <Up>, <Down>, <S-Left>, <S-Right>, <Space>, <Esc>, <Enter>, <BS>,
    /// <C-c>, <C-r>, <lt> (for <).
    #[arg(long, value_name = "KEYS", default_value = "")]
    pub keys: String,
    /// Plain characters only, for fonts without Braille and symbols.
    #[arg(long)]
    pub ascii: bool,
    /// Say how long the last solve took, as the interface does (the frame
    /// then differs from run to run; without it, every run prints the same).
    #[arg(long)]
    pub timings: bool,
    /// The palette: dark, or light (dark ink on white, for a projector).
    #[arg(long, value_name = "dark|light", default_value = "dark", value_parser = parse_palette)]
    pub theme: Palette,
    /// Write the frame in colour (ANSI escape sequences, in the --theme
    /// palette), for a terminal or a slide; asked for, it holds even where
    /// NO_COLOR is set.
    #[arg(long)]
    pub color: bool,
}

fn parse_size(s: &str) -> Result<(u16, u16), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("expected WxH, such as 80x24, found {s:?}"))?;
    let parse = |v: &str| {
        v.trim()
            .parse::<u16>()
            .ok()
            .filter(|n| (1..=1000).contains(n))
    };
    match (parse(w), parse(h)) {
        (Some(w), Some(h)) => Ok((w, h)),
        _ => Err(format!(
            "expected a width and height from 1 to 1000, such as 80x24, found {s:?}"
        )),
    }
}

pub fn run(args: &Args) -> Outcome {
    let app = args.scenarios.app()?;
    let scenario = app.scenario();
    let plot = PlotKind::from_key(&args.plot).ok_or_else(|| {
        let names: Vec<&str> = PlotKind::ALL.iter().map(|p| p.key()).collect();
        Failure::input(format!(
            "no plot named {:?}: expected one of {}",
            args.plot,
            names.join(", ")
        ))
    })?;
    let samples = scenario.gait.len();
    if let Some(n) = args.sample.filter(|n| !(1..=samples).contains(n)) {
        return Err(Failure::input(format!(
            "--sample {n}: expected a sample from 1 to {samples}"
        )));
    }
    let condition = match &args.condition {
        None => 0,
        Some(name) => scenario
            .condition_index(name)
            .map_err(|e| Failure::input(e.to_string()))?,
    };
    let keys =
        keymap::parse_keys(&args.keys).map_err(|e| Failure::input(format!("--keys: {e}")))?;
    let mut app = app
        .with_condition(condition)
        .with_plot(plot)
        .with_timings(args.timings);
    if let Some(n) = args.sample {
        app = app.with_cursor(n - 1);
    }
    let (w, h) = args.size;
    let mut theme = theme(args.ascii, args.theme);
    theme.color |= args.color;
    // Keys after a quit are pressed too: the frame shows them.
    let _quits = tui::replay(&mut app, &keys, (w, h), theme, None, true);
    let text = if args.color {
        tui::ansi::buffer_ansi(&tui::render_buffer(&app, w, h, theme))
    } else {
        tui::render_text(&app, w, h, theme)
    };
    emit(None, |out| write!(out, "{text}"))
}
