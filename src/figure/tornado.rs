//! A robustness run's sensitivity as a figure: a tornado chart, one bar per
//! sampled parameter (the largest |ρ| first), Spearman's ρ of one peak with
//! that parameter over the knees, to the right in blue where the peak rises
//! with it and to the left in vermillion where it falls, each bar labelled
//! with its ρ (so the sign reads in greyscale too). Drawn as the cycle
//! figures are (`svg`): the same font, ink and provenance.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::curves::{FigureError, Style};
use super::svg::{COLOURS, draw_error, ink_and_ground, register, text_in, with_metadata};

/// What a tornado shows.
#[derive(Debug, Clone, PartialEq)]
pub struct Tornado {
    /// What the bars are of: `peak ATT (mm) of acld over 1000 knees`.
    pub title: String,
    /// Each parameter's path and ρ, the largest |ρ| first.
    pub bars: Vec<(String, f64)>,
    /// The parameters not drawn: how many, and the largest |ρ| among them.
    pub more: Option<(usize, f64)>,
}

/// The tornado as SVG text, `metadata` (its provenance) in its `<metadata>`.
pub fn svg(tornado: &Tornado, style: &Style, metadata: &str) -> Result<String, FigureError> {
    register();
    if tornado.bars.is_empty() {
        return Err(FigureError::Empty);
    }
    let (ink, ground) = ink_and_ground(style);
    let text = |size: f64| text_in(size, ink);
    let rows = tornado.bars.len();
    let widest = tornado
        .bars
        .iter()
        .map(|(p, _)| p.chars().count())
        .max()
        .unwrap_or(1) as f64;
    // Each row needs a line of text; the labels their width beside it.
    let title_px = style.font * if tornado.more.is_some() { 3.4 } else { 2.2 };
    let needed = title_px + style.font * (3.4 + 1.6 * rows as f64);
    let label_px = style.font * (1.2 + 0.56 * widest);
    if needed > style.height as f64 || label_px > style.width as f64 * 0.6 {
        return Err(FigureError::TooSmall);
    }
    let mut out = String::new();
    {
        let root =
            SVGBackend::with_string(&mut out, (style.width, style.height)).into_drawing_area();
        root.fill(&ground).map_err(draw_error)?;
        let (top, area) = root.split_vertically(title_px as u32);
        top.draw(&Text::new(
            tornado.title.clone(),
            ((style.font * 0.8) as i32, (style.font * 0.9) as i32),
            text(style.font).pos(Pos::new(HPos::Left, VPos::Top)),
        ))
        .map_err(draw_error)?;
        // The parameters left out, said under the title.
        if let Some((n, r)) = tornado.more {
            top.draw(&Text::new(
                format!(
                    "the {rows} largest |ρ| of {} parameters; the other {n} ≤ {r:.2}",
                    rows + n
                ),
                ((style.font * 0.8) as i32, (style.font * 2.2) as i32),
                text(style.font * 0.85).pos(Pos::new(HPos::Left, VPos::Top)),
            ))
            .map_err(draw_error)?;
        }
        let x_title = "Spearman's ρ";
        let mut chart = ChartBuilder::on(&area)
            .margin(style.font * 0.8)
            .x_label_area_size(style.font * 3.2)
            .y_label_area_size(label_px)
            .build_cartesian_2d(-1.25f64..1.25f64, 0f64..rows as f64)
            .map_err(draw_error)?;
        // Row 0 at the top, the largest |ρ| first; row i spans [top − 1, top].
        let top = move |i: usize| (rows - i) as f64;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .disable_y_mesh()
            .x_labels(11)
            .y_labels(0)
            .x_label_formatter(&|x| crate::format::fixed(*x, 1))
            .axis_style(ink)
            .label_style(text(style.font * 0.9))
            .axis_desc_style(text(style.font))
            .x_desc(x_title)
            .draw()
            .map_err(draw_error)?;
        let gap = (style.font * 0.25) as u32;
        for (i, (path, r)) in tornado.bars.iter().enumerate() {
            let colour = if *r < 0.0 { COLOURS[1] } else { COLOURS[0] };
            let centre = top(i) - 0.5;
            let mut bar = Rectangle::new([(0.0, top(i) - 1.0), (*r, top(i))], colour.filled());
            bar.set_margin(gap, gap, 0, 0);
            chart.draw_series([bar]).map_err(draw_error)?;
            // The parameter's path beside the axis, in the gutter left of it.
            chart
                .draw_series([EmptyElement::at((-1.25, centre))
                    + Text::new(
                        path.clone(),
                        (-(style.font * 0.6) as i32, 0),
                        text(style.font * 0.9).pos(Pos::new(HPos::Right, VPos::Center)),
                    )])
                .map_err(draw_error)?;
            let (x, h) = if *r < 0.0 {
                (r - 0.03, HPos::Right)
            } else {
                (r + 0.03, HPos::Left)
            };
            chart
                .draw_series([Text::new(
                    format!("{r:+.2}"),
                    (x, centre),
                    text(style.font * 0.85).pos(Pos::new(h, VPos::Center)),
                )])
                .map_err(draw_error)?;
        }
        // The axis the bars grow from.
        chart
            .draw_series(LineSeries::new(
                [(0.0, 0.0), (0.0, rows as f64)],
                ink.stroke_width(1),
            ))
            .map_err(draw_error)?;
        root.present().map_err(draw_error)?;
    }
    Ok(with_metadata(out, metadata))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One bar is drawn as a bar (a range of one row is not a point), its
    /// path and ρ beside it; none is nothing to draw.
    #[test]
    fn one_bar_is_a_bar() {
        let one = Tornado {
            title: "peak".into(),
            bars: vec![("plateau.slope-deg".into(), 0.5)],
            more: None,
        };
        let svg = svg(&one, &Style::default(), "{}").unwrap();
        assert!(svg.contains("\nplateau.slope-deg\n") && svg.contains("\n+0.50\n"));
        let bar = svg
            .split("<rect")
            .find(|r| r.contains("fill=\"#0072B2\""))
            .expect("a blue bar");
        let height: f64 = bar
            .split("height=\"")
            .nth(1)
            .and_then(|h| h.split('"').next())
            .and_then(|h| h.parse().ok())
            .unwrap();
        assert!(height > 100.0, "{bar}");
        let none = Tornado {
            bars: Vec::new(),
            ..one
        };
        assert!(matches!(svg_of(&none), Err(FigureError::Empty)));
    }

    fn svg_of(t: &Tornado) -> Result<String, FigureError> {
        svg(t, &Style::default(), "{}")
    }
}
