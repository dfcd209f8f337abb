//! The knee at the cursor, as the library draws it (`schematic`): femur,
//! tibia and patella outlined and named, anterior marked, every ligament a
//! line that is solid when it carries load and dotted when slack (the most
//! loaded named with its force), and the muscle and contact forces as arrows
//! whose length is proportional to their size.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::Marker;
use ratatui::text::Span;
use ratatui::widgets::canvas::{Canvas, Context, Line as CanvasLine};
use ratatui::widgets::{Paragraph, Wrap};

use super::frame::pane;
use crate::geometry::{Rotation, Vec2};
use crate::schematic::{ForceKind, Schematic, schematic};
use crate::tui::app::App;
use crate::tui::theme::Theme;

/// The longest arrow (mm): the largest force at the sample.
const LONGEST_ARROW_MM: f64 = 40.0;

pub fn draw(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let c = app.condition();
    let s = &app.study().conditions[c].samples[app.cursor()];
    let (name, pct, deg) = (app.condition_label(c), s.pct, theme.degrees());
    let flexion = format!("flexion {:.0}{deg}", s.flexion_deg);
    let forms = [
        format!("{name} knee at {pct:.1}% of cycle ({flexion})"),
        format!("{name} knee at {pct:.1}% ({flexion})"),
        format!("{name} at {pct:.1}%, {flexion}"),
        format!("{name} at {pct:.1}%"),
        "knee".to_string(),
    ];
    let block = pane(&forms, area.width, false, theme);
    let Some(eq) = s.equilibrium else {
        let text = "no feasible equilibrium at this sample: nothing to draw";
        // Wrapped: a narrow panel shows the whole message, not its start.
        frame.render_widget(
            Paragraph::new(text).wrap(Wrap { trim: true }).block(block),
            area,
        );
        return;
    };
    let inner = block.inner(area);
    frame.render_widget(block, area);
    if inner.width < 20 || inner.height < 8 {
        return;
    }
    let knee = schematic(
        &app.scenario().model,
        app.study().conditions[c].cut,
        s.flexion_deg.to_radians(),
        &eq,
    );
    // The forces and the most loaded ligament in words, under the picture.
    let legend = legend(&knee, theme, inner.width as usize);
    let picture = Rect {
        height: inner.height - legend.len() as u16,
        ..inner
    };
    let words = Rect {
        y: picture.y + picture.height,
        height: legend.len() as u16,
        ..inner
    };
    frame.render_widget(Paragraph::new(legend), words);
    let bounds = bounds(&knee, picture);
    let theme = *theme;
    let mm_per_cell = (bounds.0[1] - bounds.0[0]) / picture.width.max(1) as f64;
    let canvas = Canvas::default()
        .marker(if theme.ascii {
            Marker::Custom('.')
        } else {
            Marker::Braille
        })
        // The theme's ground, not the terminal's: the light theme's white.
        .background_color(theme.base().bg.unwrap_or(ratatui::style::Color::Reset))
        .x_bounds(bounds.0)
        .y_bounds(bounds.1)
        .paint(move |ctx| paint(ctx, &knee, &theme, mm_per_cell, bounds));
    frame.render_widget(canvas, picture);
    // Orientation, in the panel's corner.
    let arrow = if theme.ascii {
        "anterior ->"
    } else {
        "anterior →"
    };
    // A space before it, so that a tag of the picture never runs into it.
    let arrow = format!(" {arrow}");
    let w = arrow.chars().count() as u16;
    if inner.width > w {
        frame
            .buffer_mut()
            .set_string(inner.x + inner.width - w, inner.y, &arrow, theme.dim());
    }
}

/// A force's tag on the picture and its name in the legend.
fn tag(force: ForceKind) -> char {
    match force {
        ForceKind::Quadriceps => 'Q',
        ForceKind::Hamstrings => 'H',
        ForceKind::TfContact => 'T',
        // Not P: pPCL's letter on the ligament plot.
        ForceKind::PfContact => 'F',
    }
}

fn force_style(force: ForceKind, theme: &Theme) -> Style {
    match force {
        ForceKind::Quadriceps | ForceKind::Hamstrings => theme.muscle(),
        ForceKind::TfContact | ForceKind::PfContact => theme.contact(),
    }
}

/// The legend under the picture: each force with its tag and size, the
/// most loaded ligament, and what the line styles mean; wrapped to `width`.
fn legend(knee: &Schematic, theme: &Theme, width: usize) -> Vec<ratatui::text::Line<'static>> {
    let mut items: Vec<Span<'static>> = knee
        .arrows
        .iter()
        .map(|a| {
            Span::styled(
                format!("{} {} {:.0} N", tag(a.force), a.force.label(), a.magnitude),
                force_style(a.force, theme),
            )
        })
        .collect();
    items.push(Span::styled(
        // A force that rounds to 0 N is no load worth naming.
        match knee.most_loaded().filter(|l| l.tension >= 0.5) {
            Some(l) => format!("most loaded: {} {:.0} N", l.ligament.label(), l.tension),
            None => "no ligament loaded".to_string(),
        },
        theme.loaded().add_modifier(Modifier::BOLD),
    ));
    items.push(Span::styled(
        "ligaments: solid loaded, dotted slack".to_string(),
        theme.dim(),
    ));
    let mut lines: Vec<Vec<Span<'static>>> = vec![Vec::new()];
    let mut used = 0;
    for item in items {
        let w = item.content.chars().count();
        if used > 0 && used + 3 + w > width {
            lines.push(Vec::new());
            used = 0;
        }
        let line = lines.last_mut().expect("a line");
        if used > 0 {
            line.push(Span::raw(" · "));
            used += 3;
        }
        used += w;
        line.push(item);
    }
    lines.into_iter().map(ratatui::text::Line::from).collect()
}

/// Bounds that hold the joint (the shafts run out of the picture) with
/// millimetres square (a cell is about twice as tall as it is wide).
fn bounds(knee: &Schematic, area: Rect) -> ([f64; 2], [f64; 2]) {
    let (mut lo, mut hi) = (Vec2::new(-40.0, -45.0), Vec2::new(50.0, 60.0));
    let joint = knee
        .condyle
        .iter()
        .copied()
        .chain(knee.patella)
        .chain([knee.tendon.from, knee.plateau.from, knee.plateau.to])
        .chain(
            knee.ligaments
                .iter()
                .flat_map(|l| [l.segment.from, l.segment.to]),
        );
    for p in joint {
        lo = lo.inf(&p);
        hi = hi.sup(&p);
    }
    let (w, h) = (area.width as f64, area.height as f64 * 2.0);
    let (span_x, span_y) = (hi.x - lo.x, hi.y - lo.y);
    // Widen whichever span is short for the panel's shape.
    if span_x / w < span_y / h {
        let extra = span_y / h * w - span_x;
        lo.x -= extra / 2.0;
        hi.x += extra / 2.0;
    } else {
        let extra = span_x / w * h - span_y;
        lo.y -= extra / 2.0;
        hi.y += extra / 2.0;
    }
    ([lo.x, hi.x], [lo.y, hi.y])
}

fn color(theme: &Theme, style: Style) -> Color {
    theme.color_of(style)
}

fn paint(
    ctx: &mut Context<'_>,
    knee: &Schematic,
    theme: &Theme,
    mm_per_cell: f64,
    bounds: ([f64; 2], [f64; 2]),
) {
    // A label inside the picture, a little in from its edges.
    let inside = |p: Vec2| {
        let margin = 2.0 * mm_per_cell;
        Vec2::new(
            p.x.clamp(bounds.0[0] + margin, bounds.0[1] - margin),
            p.y.clamp(bounds.1[0] + margin, bounds.1[1] - margin),
        )
    };
    let line = |a: Vec2, b: Vec2, c: Color| CanvasLine::new(a.x, a.y, b.x, b.y, c);
    let bone = color(theme, theme.bone());
    // Bones.
    for pair in knee.condyle.windows(2) {
        ctx.draw(&line(pair[0], pair[1], bone));
    }
    for s in knee.femur_shaft.iter().chain(&knee.tibia_shaft) {
        ctx.draw(&line(s.from, s.to, bone));
    }
    ctx.draw(&line(knee.plateau.from, knee.plateau.to, bone));
    let patella = color(theme, theme.patella());
    for k in 0..4 {
        ctx.draw(&line(knee.patella[k], knee.patella[(k + 1) % 4], patella));
    }
    ctx.draw(&line(knee.tendon.from, knee.tendon.to, patella));
    // Ligaments: solid when loaded, dotted when slack (in plain characters,
    // `#` when loaded and `.` when slack).
    let loaded = color(theme, theme.loaded());
    let slack = color(theme, theme.dim());
    ctx.layer();
    for l in knee.ligaments.iter().filter(|l| l.tension <= 0.0) {
        dotted(ctx, l.segment.from, l.segment.to, slack);
    }
    if theme.ascii {
        ctx.marker(Marker::Custom('#'));
    }
    for l in knee.ligaments.iter().filter(|l| l.tension > 0.0) {
        ctx.draw(&line(l.segment.from, l.segment.to, loaded));
    }
    if theme.ascii {
        ctx.marker(Marker::Custom('*'));
    }
    // Forces: arrows in proportion, each named with its size.
    ctx.layer();
    let largest = knee
        .arrows
        .iter()
        .map(|a| a.magnitude)
        .fold(0.0f64, f64::max);
    for a in knee.arrows.iter().filter(|a| a.magnitude > 0.0) {
        let style = force_style(a.force, theme);
        let c = color(theme, style);
        let length = LONGEST_ARROW_MM * a.magnitude / largest;
        // Contacts push on the bone: the arrow ends where the force acts.
        let (tail, tip) = match a.force {
            ForceKind::TfContact | ForceKind::PfContact => (a.at - length * a.direction, a.at),
            _ => (a.at, a.at + length * a.direction),
        };
        ctx.draw(&line(tail, tip, c));
        for turn in [2.6, -2.6] {
            let back = Rotation::new(turn).apply(a.direction) * 4.0;
            ctx.draw(&line(tip, tip + back, c));
        }
        // The tag beside the arrow's middle, where it stays in the picture.
        let at = inside(0.5 * (tail + tip) + crate::geometry::perp(a.direction) * 4.0);
        ctx.print(
            at.x,
            at.y,
            Span::styled(tag(a.force).to_string(), style.add_modifier(Modifier::BOLD)),
        );
    }
    // The bones' names, beside them (the femur's and tibia's on their
    // posterior side, the patella's in front of it).
    let name = theme.bold().patch(theme.bone());
    // A word ends well behind its bone: it is written from its left end.
    let behind = |p: Vec2, word: &str| p - (22.0 + mm_per_cell * word.len() as f64) * knee.anterior;
    // A word whole in the picture: moved in from an edge it would cross.
    let whole = |p: Vec2, word: &str| {
        let length = mm_per_cell * (word.len() + 1) as f64;
        let p = inside(p);
        Vec2::new(p.x.min(bounds.0[1] - length).max(bounds.0[0]), p.y)
    };
    let f = whole(behind(knee.femur_label, "femur"), "femur");
    ctx.print(f.x, f.y, Span::styled("femur", name));
    let t = whole(behind(knee.tibia_label, "tibia"), "tibia");
    ctx.print(t.x, t.y, Span::styled("tibia", name));
    let p = whole(knee.patella_label + 14.0 * knee.anterior, "patella");
    ctx.print(
        p.x,
        p.y,
        Span::styled("patella", theme.bold().patch(theme.patella())),
    );
}

/// A line drawn in short dashes.
fn dotted(ctx: &mut Context<'_>, a: Vec2, b: Vec2, c: Color) {
    let pieces = ((b - a).norm() / 2.0).ceil().max(1.0) as usize;
    for k in (0..pieces).step_by(2) {
        let p = a + (b - a) * (k as f64 / pieces as f64);
        let q = a + (b - a) * ((k + 1) as f64 / pieces as f64);
        ctx.draw(&CanvasLine::new(p.x, p.y, q.x, q.y, c));
    }
}
