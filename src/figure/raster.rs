//! A figure's SVG rasterised to PNG by `resvg`, with Noto Sans (SIL Open
//! Font License, from the `notosans` crate) as its only font: no font of the
//! machine is looked for, so a fresh machine, a container or CI draws the
//! same pixels. The provenance goes in an `iTXt` chunk.

use resvg::tiny_skia::{Pixmap, Transform};
use resvg::usvg;

use super::curves::{FigureError, Style};
use super::svg::FONT;

/// The PNG's text chunk that holds the provenance.
pub const PROVENANCE_KEY: &str = "kneesim-provenance";

/// `svg` drawn at `style.scale` pixels per SVG pixel, as PNG bytes.
pub fn png(svg: &str, style: &Style, provenance: &str) -> Result<Vec<u8>, FigureError> {
    let draw = |e: &dyn std::fmt::Display| FigureError::Draw(e.to_string());
    let mut options = usvg::Options::default();
    options
        .fontdb_mut()
        .load_font_data(notosans::REGULAR_TTF.to_vec());
    options.font_family = FONT.to_string();
    let tree = usvg::Tree::from_str(svg, &options).map_err(|e| draw(&e))?;
    let scale = style.scale as f32;
    let width = (tree.size().width() * scale).round() as u32;
    let height = (tree.size().height() * scale).round() as u32;
    let mut pixmap = Pixmap::new(width, height)
        .ok_or_else(|| FigureError::Draw(format!("no image of {width} × {height} pixels")))?;
    resvg::render(
        &tree,
        Transform::from_scale(scale, scale),
        &mut pixmap.as_mut(),
    );
    // tiny-skia keeps premultiplied colours; PNG wants them straight.
    let rgba: Vec<u8> = pixmap
        .pixels()
        .iter()
        .flat_map(|p| {
            let c = p.demultiply();
            [c.red(), c.green(), c.blue(), c.alpha()]
        })
        .collect();
    let mut out = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut out, width, height);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        // 300 dpi at the default scale of 2 (a print figure), recorded.
        encoder.set_pixel_dims(Some(png::PixelDimensions {
            xppu: (11811.0 * style.scale / 2.0).round() as u32,
            yppu: (11811.0 * style.scale / 2.0).round() as u32,
            unit: png::Unit::Meter,
        }));
        encoder
            .add_itxt_chunk(PROVENANCE_KEY.to_string(), provenance.to_string())
            .map_err(|e| draw(&e))?;
        let mut writer = encoder.write_header().map_err(|e| draw(&e))?;
        writer.write_image_data(&rgba).map_err(|e| draw(&e))?;
    }
    Ok(out)
}

/// The provenance a PNG of kneesim's carries, and its pixels (RGBA) with
/// its width and height: what a test reads back.
pub fn read_png(bytes: &[u8]) -> Result<(Option<String>, Vec<u8>, u32, u32), String> {
    let decoder = png::Decoder::new(bytes);
    let mut reader = decoder.read_info().map_err(|e| e.to_string())?;
    let mut pixels = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut pixels).map_err(|e| e.to_string())?;
    let text = reader
        .info()
        .utf8_text
        .iter()
        .find(|t| t.keyword == PROVENANCE_KEY)
        .and_then(|t| t.get_text().ok());
    pixels.truncate(info.buffer_size());
    Ok((text, pixels, info.width, info.height))
}
