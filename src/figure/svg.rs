//! A figure drawn as SVG by `plotters`: the conditions' curves in the
//! Okabe–Ito colours (safe for colour-blind readers), each with its own line
//! style and mark (legible in greyscale too), the swing phase and the
//! compensation window shaded, the samples that did not solve marked under
//! the curves (`!` unreachable, `×` infeasible) and left as gaps. Text is set
//! in Noto Sans, the font the PNG is drawn with (`raster`), and laid out by
//! that font's own metrics, so that no machine's fonts change the layout.

use std::sync::Once;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{FontStyle, register_font};

use super::curves::{Figure, FigureError, PublishedKind, Style};

/// The family every text of a figure is set in (embedded: `raster`).
pub const FONT: &str = "Noto Sans";

/// Okabe & Ito (2008), "Color Universal Design": blue, vermillion, bluish
/// green, reddish purple, orange, sky blue.
pub(super) const COLOURS: [RGBColor; 6] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
];

/// Each look's line: solid, dashed, dotted, long-dashed (dash and gap, px).
const DASHES: [Option<(u32, u32)>; 4] = [None, Some((8, 4)), Some((2, 3)), Some((14, 4))];

/// A mark every this many samples along a curve (each look offset).
const MARK_EVERY: usize = 7;

/// A curve of at most this many points has a mark at every point.
const FEW_POINTS: usize = 25;

pub(super) fn register() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The bytes are a valid font (the crate's own test reads them).
        let _ = register_font(FONT, FontStyle::Normal, notosans::REGULAR_TTF);
    });
}

/// The ink and the ground of a figure: dark on white for print, light on
/// a dark ground for slides.
pub(super) fn ink_and_ground(style: &Style) -> (RGBColor, RGBColor) {
    if style.dark {
        (RGBColor(230, 230, 230), RGBColor(22, 22, 30))
    } else {
        (RGBColor(20, 20, 20), WHITE)
    }
}

/// Text of `size` pixels in `colour`, in the figure's font: plotters draws
/// text at 1/1.24 of the size asked, so it is asked for that much more.
pub(super) fn text_in(size: f64, colour: RGBColor) -> TextStyle<'static> {
    TextStyle {
        color: colour.to_backend_color(),
        ..TextStyle::from((FONT, size * 1.24).into_font())
    }
}

pub(super) fn draw_error(e: impl std::fmt::Display) -> FigureError {
    FigureError::Draw(e.to_string())
}

/// The figure as SVG text, `metadata` (its provenance) in its `<metadata>`.
pub fn svg(figure: &Figure, style: &Style, metadata: &str) -> Result<String, FigureError> {
    register();
    // Each curve's pieces, found once.
    let runs: Vec<Vec<Vec<(f64, f64)>>> = figure.curves.iter().map(|c| c.runs()).collect();
    if runs.iter().flatten().next().is_none() {
        return Err(FigureError::Empty);
    }
    // The published figures count in the bounds: each is drawn.
    let published = figure.published.iter().flat_map(|p| match p.kind {
        PublishedKind::Point { y, .. } | PublishedKind::Level { y, .. } => vec![y],
        PublishedKind::Range { min, max, .. } => vec![min, max],
    });
    let published: Vec<f64> = published.collect();
    let values = || {
        runs.iter()
            .flatten()
            .flatten()
            .map(|(_, v)| *v)
            .chain(published.iter().copied())
    };
    // Bounds that hold 0, the reference and every value; a range too small
    // to read (all zeros) is widened to one unit about it.
    let mut lo = values().chain([0.0]).fold(f64::INFINITY, f64::min);
    let mut hi = values()
        .chain([0.0])
        .chain(figure.reference)
        .fold(f64::NEG_INFINITY, f64::max);
    if hi - lo < 1e-6 {
        (lo, hi) = (lo.min(0.0) - 0.5, hi.max(0.0) + 0.5);
    }
    let pad = (hi - lo) * 0.06;
    // Rows under the curves for the marks of unsolved samples, one per
    // curve that has them.
    let marked = figure
        .curves
        .iter()
        .filter(|c| c.marks.iter().any(Option::is_some))
        .count();

    let (ink, ground) = ink_and_ground(style);
    let text = |size: f64| text_in(size, ink);
    let mut out = String::new();
    {
        let root =
            SVGBackend::with_string(&mut out, (style.width, style.height)).into_drawing_area();
        root.fill(&ground).map_err(draw_error)?;
        // The legend in rows of its own above the plot: it hides no curve.
        // Each entry is its line and mark (32 px) and its name, laid out
        // left to right and wrapped, measured in the figure's own font.
        let mut entries: Vec<String> = figure
            .curves
            .iter()
            .zip(&runs)
            .map(|(c, pieces)| {
                // A curve with nothing to draw says why: nothing solved,
                // or no value of this output where something did.
                if !pieces.is_empty() {
                    c.name.clone()
                } else if c.marks.iter().all(Option::is_some) {
                    format!("{} (nothing solved)", c.name)
                } else {
                    format!("{} (no value of this output)", c.name)
                }
            })
            .collect();
        // After the curves: the published figures' mark, and what the
        // marks under the curves mean where a figure says.
        if !figure.published.is_empty() {
            entries.push("published".to_string());
        }
        if let Some(note) = &figure.mark_note {
            entries.push(note.clone());
        }
        let label = text(style.font * 0.9);
        let gap = (style.font * 1.2) as i32;
        let left = (style.font * 0.8) as i32;
        let mut placed: Vec<(i32, usize)> = Vec::new();
        let (mut x, mut row) = (left, 0usize);
        for name in &entries {
            let (w, _) = root.estimate_text_size(name, &label).map_err(draw_error)?;
            // ab_glyph's estimate runs about a tenth short of the text
            // as drawn: room for it.
            let width = 32 + (w as f64 * 1.12).ceil() as i32;
            if x > left && x + width > style.width as i32 - left {
                x = left;
                row += 1;
            }
            placed.push((x, row));
            x += width + gap;
        }
        let row_height = (style.font * 1.5) as i32;
        let legend_height = (row as i32 + 1) * row_height + (style.font * 0.6) as i32;
        // The plot's rows in pixels: what is left under the legend, above the
        // x axis' labels and title. Too few for the text, and the figure is
        // refused rather than drawn over itself.
        let plot_px = style.height as f64
            - legend_height as f64
            - style.font * (3.2 + 1.6)
            - style.font * 1.2 * marked as f64;
        if plot_px < style.font * 8.0 || (legend_height as f64) > style.height as f64 / 3.0 {
            return Err(FigureError::TooSmall);
        }
        // A band at the top for the phases' and the window's names, and the
        // rows of marks at the bottom, each sized from the font.
        let named = figure.toe_off_pct.is_some() || figure.window_pct.is_some();
        let per_px = (hi - lo + 2.0 * pad) / plot_px;
        let band = if named {
            style.font * 2.6 * per_px
        } else {
            0.0
        };
        let mark_row = style.font * 1.2 * per_px;
        let (y0, y1) = (lo - pad - mark_row * marked as f64, hi + pad + band);
        let (legend_area, area) = root.split_vertically(legend_height as u32);
        // The y labels as many decimals as their step needs, and room for
        // the widest beside the axis' title.
        let decimals = |step: f64| (-step.log10()).ceil().clamp(0.0, 6.0) as usize;
        let (x_lo, x_hi) = figure.x_range;
        let x_decimals = decimals((x_hi - x_lo) / 10.0);
        let y_decimals = decimals((y1 - y0) / 8.0);
        // A label that rounds to zero reads 0, not -0.
        // No value is named beside the rows of marks or the band of names:
        // only the data's range has a scale.
        let (shown_lo, shown_hi) = (lo - pad * 1.01, hi + pad * 1.01);
        let y_label = move |v: &f64| {
            if *v < shown_lo || *v > shown_hi {
                String::new()
            } else {
                crate::format::fixed(*v, y_decimals)
            }
        };
        // A whole number reads as one (a sweep's 4, 5, 6, not 4.0, 5.0).
        let x_label = move |v: &f64| {
            if (v - v.round()).abs() < 1e-9 {
                crate::format::fixed(*v, 0)
            } else {
                crate::format::fixed(*v, x_decimals)
            }
        };
        let widest = [lo, hi, (lo + hi) / 2.0]
            .iter()
            .map(|v| y_label(v).chars().count())
            .max()
            .unwrap_or(1) as f64;
        let mut chart = ChartBuilder::on(&area)
            .margin(style.font * 0.8)
            .x_label_area_size(style.font * 3.2)
            .y_label_area_size(style.font * (2.4 + 0.62 * widest))
            .build_cartesian_2d(x_lo..x_hi, y0..y1)
            .map_err(draw_error)?;
        // Shading first, under everything: the swing phase, the window.
        let shade = |x0: f64, x1: f64, colour: RGBColor, alpha: f64| {
            Rectangle::new([(x0, y0), (x1, y1)], colour.mix(alpha).filled())
        };
        if let Some(t) = figure.toe_off_pct {
            chart
                .draw_series([shade(t, x_hi, RGBColor(128, 128, 128), 0.2)])
                .map_err(draw_error)?;
        }
        if let Some((a, b)) = figure.window_pct {
            chart
                .draw_series([shade(a, b, COLOURS[0], if style.dark { 0.3 } else { 0.1 })])
                .map_err(draw_error)?;
        }
        chart
            .configure_mesh()
            .disable_x_mesh()
            .disable_y_mesh()
            .x_labels(11)
            .y_labels(8)
            .x_label_formatter(&x_label)
            .y_label_formatter(&y_label)
            .axis_style(ink)
            .label_style(text(style.font))
            .axis_desc_style(text(style.font))
            .x_desc(figure.x_title.as_str())
            .y_desc(figure.y_title.as_str())
            .draw()
            .map_err(draw_error)?;
        // The phases named along the top, the window a line under them,
        // in the band above the data.
        let top = y1 - style.font * 0.2 * per_px;
        let second = y1 - style.font * 1.3 * per_px;
        let small = text(style.font * 0.85);
        let mut names: Vec<(f64, f64, &str)> = Vec::new();
        if let Some(t) = figure.toe_off_pct {
            names.push((t / 2.0, top, "stance"));
            names.push(((t + x_hi) / 2.0, top, "swing"));
        }
        if let Some((a, b)) = figure.window_pct {
            names.push(((a + b) / 2.0, second, "compensation window"));
        }
        for (x, y, name) in names {
            let style = small.clone().pos(Pos::new(HPos::Center, VPos::Top));
            chart
                .draw_series([Text::new(name, (x, y), style)])
                .map_err(draw_error)?;
        }
        if let Some(r) = figure.reference {
            let grey = ink.mix(0.6);
            chart
                .draw_series(DashedLineSeries::new(
                    [(x_lo, r), (x_hi, r)],
                    4,
                    4,
                    grey.stroke_width(1),
                ))
                .map_err(draw_error)?;
            let anchor = Pos::new(HPos::Right, VPos::Bottom);
            chart
                .draw_series([Text::new(
                    "1 × MIF",
                    (x_hi - (x_hi - x_lo) * 0.01, r),
                    small.clone().pos(anchor),
                )])
                .map_err(draw_error)?;
        }
        let mut row = 0;
        for (curve, pieces) in figure.curves.iter().zip(&runs) {
            let colour = COLOURS[curve.look % COLOURS.len()];
            let width = if curve.compared { 1 } else { 2 };
            let line = colour.stroke_width(width);
            let dash = DASHES[curve.look % DASHES.len()];
            let (look, hollow) = (curve.look, curve.compared);
            // A curve of few points (a trade-off, a sweep) marks each.
            let every = if curve.x.len() <= FEW_POINTS {
                1
            } else {
                MARK_EVERY
            };
            for run in pieces {
                match dash {
                    None => chart.draw_series(LineSeries::new(run.clone(), line)),
                    Some((on, off)) => {
                        chart.draw_series(DashedLineSeries::new(run.clone(), on, off, line))
                    }
                }
                .map_err(draw_error)?;
                // Marks along the run, each look at its own offset.
                let marks: Vec<(f64, f64)> = run
                    .iter()
                    .enumerate()
                    .filter(|(k, _)| every == 1 || run.len() == 1 || (k + 2 * look) % every == 0)
                    .map(|(_, p)| *p)
                    .collect();
                chart
                    .draw_series(
                        marks
                            .into_iter()
                            .map(|p| EmptyElement::at(p) + mark(look, hollow, colour, (0, 0))),
                    )
                    .map_err(draw_error)?;
            }
            // The samples that did not solve, in a row of the curve's own.
            let unsolved: Vec<(f64, char)> = curve
                .x
                .iter()
                .zip(&curve.marks)
                .filter_map(|(x, m)| m.map(|m| (*x, m)))
                .collect();
            if !unsolved.is_empty() {
                let y = lo - pad - mark_row * (row as f64 + 0.5);
                row += 1;
                // Whose row: the curve's mark at its start.
                chart
                    // In the gutter left of the axis, clear of a mark at
                    // the first point.
                    .draw_series([EmptyElement::at((x_lo, y))
                        + mark(look, hollow, colour, (-(style.font * 0.7) as i32, 0))])
                    .map_err(draw_error)?;
                let centre = Pos::new(HPos::Center, VPos::Center);
                let ts = text_in(style.font * 0.8, colour).pos(centre);
                chart
                    .draw_series(
                        unsolved
                            .into_iter()
                            .map(|(p, s)| Text::new(s.to_string(), (p, y), ts.clone())),
                    )
                    .map_err(draw_error)?;
            }
        }
        // The published figures, each in its curve's colour with an ink
        // outline: a diamond at a value with its timing, a dotted level over
        // the window of a peak whose timing is not given, a band for bounds;
        // each labelled with its value.
        let plot_width = style.width as f64 - style.font * (2.4 + 0.62 * widest + 1.6);
        let x_per_px = (x_hi - x_lo) / plot_width.max(1.0);
        let beside = Pos::new(HPos::Left, VPos::Bottom);
        for p in &figure.published {
            let look = figure.curves.get(p.curve).map_or(0, |c| c.look);
            let colour = COLOURS[look % COLOURS.len()];
            let (at, anchor) = match p.kind {
                PublishedKind::Point { x, y } => ((x + 6.0 * x_per_px, y + 4.0 * per_px), beside),
                PublishedKind::Level { y, window: (a, b) } => {
                    chart
                        .draw_series(DashedLineSeries::new(
                            [(a, y), (b, y)],
                            3,
                            3,
                            colour.stroke_width(2),
                        ))
                        .map_err(draw_error)?;
                    // Its label above the line's end, inside the plot.
                    let before = Pos::new(HPos::Right, VPos::Bottom);
                    ((b - 8.0 * x_per_px, y + 3.0 * per_px), before)
                }
                PublishedKind::Range {
                    min,
                    max,
                    window: (a, b),
                } => {
                    // Bounds that are one value are a band 4 px high.
                    let half = (2.0 * per_px - (max - min) / 2.0).max(0.0);
                    chart
                        .draw_series([Rectangle::new(
                            [(a, min - half), (b, max + half)],
                            colour.mix(0.45).filled(),
                        )])
                        .map_err(draw_error)?;
                    // Its label under the band's start, clear of the
                    // curves it bounds.
                    let under = Pos::new(HPos::Left, VPos::Top);
                    ((a, min - half - 3.0 * per_px), under)
                }
            };
            let (x, y) = match p.kind {
                PublishedKind::Point { x, y } => (x, y),
                PublishedKind::Level { y, window } => (window.1, y),
                PublishedKind::Range { window, .. } => (window.0, f64::NAN),
            };
            if y.is_finite() {
                let (fill, outline) = diamond(colour, ink);
                chart
                    .draw_series([EmptyElement::at((x, y)) + fill + outline])
                    .map_err(draw_error)?;
            }
            let ts = text_in(style.font * 0.8, ink).pos(anchor);
            chart
                .draw_series([Text::new(p.label.clone(), at, ts)])
                .map_err(draw_error)?;
        }
        // The legend: each curve's line (its dashes), its mark, its name.
        let top = (style.font * 1.1) as i32;
        for (k, curve) in figure.curves.iter().enumerate() {
            let (left, row) = placed[k];
            let y = top + row_height * row as i32;
            let colour = COLOURS[curve.look % COLOURS.len()];
            let line = colour.stroke_width(if curve.compared { 1 } else { 2 });
            let pieces: Vec<(i32, i32)> = match DASHES[curve.look % DASHES.len()] {
                None => vec![(0, 26)],
                Some((on, off)) => (0..26)
                    .step_by((on + off) as usize)
                    .map(|a| (a, (a + on as i32).min(26)))
                    .collect(),
            };
            for (a, b) in pieces {
                legend_area
                    .draw(&PathElement::new(vec![(left + a, y), (left + b, y)], line))
                    .map_err(draw_error)?;
            }
            legend_area
                .draw(
                    &(EmptyElement::at((left + 13, y))
                        + mark(curve.look, curve.compared, colour, (0, 0))),
                )
                .map_err(draw_error)?;
            let name = entries[k].clone();
            let anchor = Pos::new(HPos::Left, VPos::Center);
            legend_area
                .draw(&Text::new(name, (left + 32, y), label.clone().pos(anchor)))
                .map_err(draw_error)?;
        }
        // Then the published figures' diamond (in ink) and the marks' note.
        let text_at = |k: usize| {
            let (left, row) = placed[k];
            (left, top + row_height * row as i32)
        };
        let left_centre = Pos::new(HPos::Left, VPos::Center);
        let firsts = figure.curves.len();
        for (k, entry) in entries.iter().enumerate().skip(firsts) {
            let (left, y) = text_at(k);
            if k == firsts && !figure.published.is_empty() {
                let (fill, outline) = diamond(ink, ink);
                legend_area
                    .draw(&(EmptyElement::at((left + 13, y)) + fill + outline))
                    .map_err(draw_error)?;
            }
            legend_area
                .draw(&Text::new(
                    entry.clone(),
                    (left + 32, y),
                    label.clone().pos(left_centre),
                ))
                .map_err(draw_error)?;
        }
        root.present().map_err(draw_error)?;
    }
    Ok(with_metadata(out, metadata))
}

/// A point in pixels about an element's anchor.
type Pixel = (i32, i32);

/// A published figure's mark: a diamond in `fill`, outlined in `ink`
/// (pixels about its point, to add to an `EmptyElement`).
fn diamond(fill: RGBColor, ink: RGBColor) -> (Polygon<Pixel>, PathElement<Pixel>) {
    let corners = vec![(0, -5), (5, 0), (0, 5), (-5, 0)];
    let mut outline = corners.clone();
    outline.push(corners[0]);
    (
        Polygon::new(corners, fill.filled()),
        PathElement::new(outline, ink.stroke_width(1)),
    )
}

/// A look's mark at `at` (relative pixels): circle, triangle, square, cross;
/// hollow for a second knee's curve.
fn mark<DB: DrawingBackend>(
    look: usize,
    hollow: bool,
    colour: RGBColor,
    at: (i32, i32),
) -> DynElement<'static, DB, (i32, i32)> {
    let style = if hollow {
        colour.stroke_width(1)
    } else {
        colour.filled()
    };
    match look % 4 {
        0 => Circle::new(at, 3, style).into_dyn(),
        1 => TriangleMarker::new(at, 4, style).into_dyn(),
        2 => Rectangle::new([(at.0 - 3, at.1 - 3), (at.0 + 3, at.1 + 3)], style).into_dyn(),
        _ => Cross::new(at, 3, colour.stroke_width(2)).into_dyn(),
    }
}

/// The SVG with its provenance in a `<metadata>` element, first inside it.
pub(super) fn with_metadata(svg: String, metadata: &str) -> String {
    let escaped = metadata
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;");
    // A viewer without the font falls back to its own sans-serif.
    let svg = svg.replace(
        &format!("font-family=\"{FONT}\""),
        &format!("font-family=\"{FONT}, sans-serif\""),
    );
    match svg
        .find("<svg")
        .and_then(|s| svg[s..].find('>').map(|e| s + e + 1))
    {
        Some(at) => format!(
            "{}\n<metadata id=\"kneesim-provenance\">{escaped}</metadata>{}",
            &svg[..at],
            &svg[at..]
        ),
        None => svg,
    }
}

/// The provenance an SVG of kneesim's carries (as [`svg`] wrote it).
pub fn read_metadata(svg: &str) -> Option<String> {
    let start = svg.find("<metadata id=\"kneesim-provenance\">")?;
    let body = &svg[start + "<metadata id=\"kneesim-provenance\">".len()..];
    let end = body.find("</metadata>")?;
    Some(
        body[..end]
            .replace("&lt;", "<")
            .replace("&gt;", ">")
            .replace("&amp;", "&"),
    )
}
