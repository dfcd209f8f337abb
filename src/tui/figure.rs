//! The plot on screen as a figure (`w`): the output and the conditions the
//! plot shows, with the edits, and the compared knee's curves as the plot
//! pairs them; the selected condition's ligament forces on the ligament
//! plot; in the trade-off, its sweep of the plot's cost (or of the peak
//! hamstring activation). Drawn by `kneesim::figure` as `kneesim plot`
//! draws (docs/figures.md), written as an SVG and a PNG of the same name,
//! each atomically, each carrying the provenance the interface's files do.
//! A figure is one plot: strips and differences are drawn as the values
//! overlaid.

use std::io;
use std::path::{Path, PathBuf};

use super::app::{App, PlotKind, TradeOffState};
use super::files;
use crate::figure::sweeps::{self, TradeOffOutput};
use crate::figure::{self, Figure, Series, Style};
use crate::ligament::Ligament;
use crate::output::Destination;
use crate::outputs;
use crate::tradeoff::COSTS;

/// Writes the figure of the plot on screen at `path` (its SVG) and beside
/// it with the extension `.png`; neither is left where the other fails.
pub fn write(app: &App, path: &Path) -> io::Result<PathBuf> {
    let figure =
        on_screen(app).ok_or_else(|| io::Error::other("the plot has nothing drawn yet"))?;
    let metadata = serde_json::to_string_pretty(&files::figure_provenance(app).to_json())
        .map_err(io::Error::other)?;
    // The journal figure's size, taller where its legend needs the room (a
    // comparison of many curves): the interface has no --size to give.
    let mut style = Style::default();
    let svg = loop {
        match figure::svg(&figure, &style, &metadata) {
            Err(figure::FigureError::TooSmall) if style.height < 3 * Style::default().height => {
                style.height += Style::default().height / 2;
            }
            drawn => break drawn.map_err(io::Error::other)?,
        }
    };
    let png = figure::png(&svg, &style, &metadata).map_err(io::Error::other)?;
    let written = |e: crate::output::OutputError| io::Error::other(e.to_string());
    Destination::new(path, false)
        .write(|w| w.write_all(svg.as_bytes()))
        .map_err(written)?;
    let png_path = path.with_extension("png");
    if let Err(e) = Destination::new(&png_path, false).write(|w| w.write_all(&png)) {
        // The pair or nothing: the SVG goes again.
        let _ = std::fs::remove_file(path);
        return Err(written(e));
    }
    Ok(path.to_path_buf())
}

/// The compared knee's condition drawn with a condition of the edited one.
type Pairs<'a> = dyn Fn(usize) -> Option<usize> + 'a;

/// The figure of what the plot shows now; `None` where the trade-off shows
/// and is not computed.
pub fn on_screen(app: &App) -> Option<Figure> {
    if app.tradeoff_open() {
        return trade_off(app);
    }
    let scenario = app.scenario();
    let compared = app.comparison();
    let names = files::condition_names(app);
    let (series, pairing): (Vec<Series>, Box<Pairs>) = match app.plot() {
        PlotKind::Ligaments => {
            let condition = app.condition();
            let series = Ligament::ALL
                .iter()
                .filter_map(|l| {
                    Some(Series {
                        condition,
                        output: outputs::find(&format!("{}_ap_n", l.key()))?.clone(),
                        name: Some(format!("{} AP", l.short_label())),
                    })
                })
                .collect();
            (series, Box::new(|_| app.compared_condition()))
        }
        plot => {
            let output = plot.output()?;
            let series = app
                .shown_conditions()
                .into_iter()
                .map(|condition| Series {
                    condition,
                    output: output.clone(),
                    name: Some(names[condition].clone()),
                })
                .collect();
            (series, Box::new(|i| app.compared_shown(i)))
        }
    };
    let mut figure = figure::paired(
        scenario,
        app.study(),
        &series,
        compared.map(|c| (c.scenario(), c.study(), &*pairing as figure::Pairing<'_>)),
    );
    if app.plot() == PlotKind::Ligaments {
        figure.y_title = format!("ligament AP force of {} (N)", names[app.condition()]);
    }
    Some(figure)
}

/// The trade-off's figure: the plot's output where it is one of the
/// trade-off's costs, else the peak hamstring activation; the compared
/// knee's sweep of the same condition beside it where it is computed.
fn trade_off(app: &App) -> Option<Figure> {
    let TradeOffState::Ready {
        condition, points, ..
    } = app.tradeoff()
    else {
        return None;
    };
    let key = app
        .plot()
        .output()
        .map(|o| o.key.as_str())
        .filter(|k| COSTS.contains(k))
        .unwrap_or(COSTS[0]);
    let what = TradeOffOutput::new(outputs::find(key)?)?;
    let name = files::condition_names(app)[*condition].clone();
    let compared = app.comparison().and_then(|c| match c.tradeoff() {
        TradeOffState::Ready { points, .. } => Some((c.name(), points.as_slice())),
        _ => None,
    });
    Some(sweeps::trade_off(
        (&name, *condition),
        (app.scenario().name.as_str(), points),
        compared,
        &what,
    ))
}
