//! Figures for papers and slides: an output of the catalogue over the gait
//! cycle for chosen conditions (and a second knee's), the published study's
//! Figures 3–9 with the published values marked (`published`), the
//! trade-off and a sweep over a parameter (`sweeps`), a robustness run's
//! sensitivities (`tornado`), drawn as SVG by
//! `plotters` (`svg`) and rasterised to PNG by `resvg` with a font of its own
//! (`raster`), each carrying its provenance. The same conventions as the
//! interface: each condition its colour *and* its mark and line style, the
//! stance and swing phases and the compensation window shaded, a sample that
//! did not solve a gap in its curve with a mark under the axis, never drawn
//! as if solved.

mod curves;
pub mod published;
mod raster;
mod svg;
pub mod sweeps;
pub mod tornado;

pub use curves::{
    Curve, Figure, FigureError, Pairing, Published, PublishedKind, Series, Style, cycle, paired,
    series, status_mark,
};
pub use raster::{PROVENANCE_KEY, png, read_png};
pub use svg::{read_metadata, svg};
