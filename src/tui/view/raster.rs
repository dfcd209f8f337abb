//! A plot's drawing surface: lines rasterised into Braille dots (2 × 4 per
//! cell) or, for plain-character fonts, into whole cells of a series' own
//! glyph. Positions are fractions of the surface (0 at the left and bottom),
//! and the same mapping places tick labels, marks and the cursor, so they
//! line up with the lines exactly.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;

/// A surface `width × height` cells.
pub struct Raster {
    pub width: u16,
    pub height: u16,
    braille: bool,
    /// Braille dot bits per cell.
    dots: Vec<u8>,
    /// The glyph drawn in a cell (plain characters), or a mark over the dots.
    glyphs: Vec<Option<char>>,
    /// The style of the last series drawn in a cell.
    styles: Vec<Option<Style>>,
}

/// Dot bits of a Braille cell, by row (0–3) and column (0–1).
const BRAILLE_BITS: [[u8; 2]; 4] = [[0x01, 0x08], [0x02, 0x10], [0x04, 0x20], [0x40, 0x80]];

impl Raster {
    pub fn new(width: u16, height: u16, braille: bool) -> Self {
        let n = width as usize * height as usize;
        Self {
            width,
            height,
            braille,
            dots: vec![0; n],
            glyphs: vec![None; n],
            styles: vec![None; n],
        }
    }

    fn resolution(&self) -> (usize, usize) {
        let (w, h) = (self.width as usize, self.height as usize);
        if self.braille { (2 * w, 4 * h) } else { (w, h) }
    }

    /// The dot a position falls on.
    fn dot(&self, fx: f64, fy: f64) -> (i64, i64) {
        let (rw, rh) = self.resolution();
        let x = (fx.clamp(0.0, 1.0) * (rw.max(1) - 1) as f64).round() as i64;
        let y = ((1.0 - fy.clamp(0.0, 1.0)) * (rh.max(1) - 1) as f64).round() as i64;
        (x, y)
    }

    /// The cell (column, row from the top) a position falls in.
    pub fn cell(&self, fx: f64, fy: f64) -> (u16, u16) {
        let (x, y) = self.dot(fx, fy);
        if self.braille {
            ((x / 2) as u16, (y / 4) as u16)
        } else {
            (x as u16, y as u16)
        }
    }

    fn index(&self, col: u16, row: u16) -> Option<usize> {
        (col < self.width && row < self.height)
            .then(|| row as usize * self.width as usize + col as usize)
    }

    fn plot_dot(&mut self, x: i64, y: i64, glyph: char, style: Style) {
        let (cx, cy) = if self.braille { (x / 2, y / 4) } else { (x, y) };
        if x < 0 || y < 0 {
            return;
        }
        let Some(i) = self.index(cx as u16, cy as u16) else {
            return;
        };
        if self.braille {
            self.dots[i] |= BRAILLE_BITS[(y % 4) as usize][(x % 2) as usize];
        } else {
            self.glyphs[i] = Some(glyph);
        }
        self.styles[i] = Some(style);
    }

    /// A straight line between two positions (Bresenham's, in dots).
    pub fn line(&mut self, from: (f64, f64), to: (f64, f64), glyph: char, style: Style) {
        self.line_with(from, to, glyph, style, None);
    }

    /// A dashed line: two dots drawn, two left out, counted along the whole
    /// curve by `step` (in plain characters, every cell: the glyph tells it).
    pub fn dashed_line(
        &mut self,
        from: (f64, f64),
        to: (f64, f64),
        glyph: char,
        style: Style,
        step: &mut u32,
    ) {
        self.line_with(from, to, glyph, style, Some(step));
    }

    fn line_with(
        &mut self,
        from: (f64, f64),
        to: (f64, f64),
        glyph: char,
        style: Style,
        mut step: Option<&mut u32>,
    ) {
        let braille = self.braille;
        let (mut x0, mut y0) = self.dot(from.0, from.1);
        let (x1, y1) = self.dot(to.0, to.1);
        let (dx, dy) = ((x1 - x0).abs(), -(y1 - y0).abs());
        let (sx, sy) = (if x0 < x1 { 1 } else { -1 }, if y0 < y1 { 1 } else { -1 });
        let mut err = dx + dy;
        let mut first = true;
        loop {
            let draw = match step.as_deref_mut() {
                Some(n) if braille => {
                    // A segment's first dot is the last one's end: counted once.
                    if !first {
                        *n += 1;
                    }
                    *n % 4 < 2
                }
                _ => true,
            };
            first = false;
            if draw {
                self.plot_dot(x0, y0, glyph, style);
            }
            if x0 == x1 && y0 == y1 {
                break;
            }
            let e2 = 2 * err;
            if e2 >= dy {
                err += dy;
                x0 += sx;
            }
            if e2 <= dx {
                err += dx;
                y0 += sy;
            }
        }
    }

    /// A glyph in the cell of a position, over whatever is there.
    pub fn mark(&mut self, at: (f64, f64), glyph: char, style: Style) {
        let (c, r) = self.cell(at.0, at.1);
        self.mark_cell(c, r, glyph, style);
    }

    pub fn mark_cell(&mut self, col: u16, row: u16, glyph: char, style: Style) {
        if let Some(i) = self.index(col, row) {
            self.glyphs[i] = Some(glyph);
            self.styles[i] = Some(style);
        }
    }

    /// A glyph in a cell where nothing is drawn yet (a reference line that
    /// must not hide data).
    pub fn underlay_cell(&mut self, col: u16, row: u16, glyph: char, style: Style) {
        if let Some(i) = self.index(col, row)
            && self.dots[i] == 0
            && self.glyphs[i].is_none()
        {
            self.glyphs[i] = Some(glyph);
            self.styles[i] = Some(style);
        }
    }

    pub fn is_empty_cell(&self, col: u16, row: u16) -> bool {
        self.index(col, row)
            .is_some_and(|i| self.dots[i] == 0 && self.glyphs[i].is_none())
    }

    /// Writes the surface into `area` of a buffer (the top-left cell first).
    pub fn render(&self, buf: &mut Buffer, area: Rect) {
        for row in 0..self.height.min(area.height) {
            for col in 0..self.width.min(area.width) {
                let i = row as usize * self.width as usize + col as usize;
                let symbol = match (self.glyphs[i], self.dots[i]) {
                    (Some(g), _) => g,
                    (None, 0) => continue,
                    (None, bits) => char::from_u32(0x2800 + bits as u32).unwrap_or(' '),
                };
                let cell = &mut buf[(area.x + col, area.y + row)];
                cell.set_char(symbol);
                if let Some(style) = self.styles[i] {
                    cell.set_style(style);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_map_to_the_cells_lines_are_drawn_in() {
        let mut r = Raster::new(10, 5, true);
        assert_eq!(r.cell(0.0, 0.0), (0, 4));
        assert_eq!(r.cell(1.0, 1.0), (9, 0));
        r.line((0.0, 0.5), (1.0, 0.5), '*', Style::default());
        let (_, row) = r.cell(0.3, 0.5);
        assert!((0..10).all(|c| !r.is_empty_cell(c, row)));
        let mut plain = Raster::new(10, 5, false);
        plain.line((0.0, 0.0), (1.0, 1.0), '+', Style::default());
        assert!(!plain.is_empty_cell(0, 4) && !plain.is_empty_cell(9, 0));
        assert!(plain.is_empty_cell(9, 4));
    }
}
