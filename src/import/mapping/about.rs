//! The point a mapping's knee moment is taken about, and K's place in its
//! frame (docs/own-data.md, docs/model.md §4): checked where the mapping
//! writes them.

use super::columns::{column_of, units_of};
use super::raw::RawQuantity;
use crate::checks::{Checker, Plausible, Point};
use crate::error::InputError;
use crate::import::table::Table;

/// Most a point of the knee lies from the knee joint centre (mm): a metre
/// away is a unit slip.
const KNEE_POINT_MM: f64 = 500.0;

/// The point a moment is taken about.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum About {
    /// A point fixed in T: `Q − K` (m), from the knee joint centre K.
    Fixed([f64; 2]),
    /// A point read per row: its x and y columns of the quantity's table,
    /// times `scale` to m, in a frame of T's axes where K is at
    /// `knee_centre_m`.
    Columns {
        x: usize,
        y: usize,
        scale: f64,
        knee_centre_m: [f64; 2],
    },
}

/// The point a knee moment is about: `about-mm` (fixed, from K), or
/// `about-columns` (per row) with `knee-centre-mm`.
pub(super) fn about(
    ck: &Checker<'_>,
    column: &str,
    q: &RawQuantity,
    field: &str,
    table: &Table,
) -> Result<Option<About>, InputError> {
    let point = |p: &Point, key: &str| {
        ck.point(
            p,
            &format!("{field}.{key}"),
            Plausible::new(
                -KNEE_POINT_MM,
                KNEE_POINT_MM,
                "mm",
                "a position in the knee",
            ),
        )
        .map(|v| [v.x / 1000.0, v.y / 1000.0])
    };
    let only_the_knee_moment = |span: std::ops::Range<usize>, key: &str| {
        Err(ck.error(
            span,
            &format!("{field}.{key}"),
            "only the knee moment (knee_moment_nm) is taken about a point",
        ))
    };
    match (&q.about_mm, &q.about_columns, &q.knee_centre_mm) {
        (None, None, None) => Ok(None),
        (Some(p), _, _) if column != "knee_moment_nm" => only_the_knee_moment(p.span(), "about-mm"),
        (_, Some(c), _) if column != "knee_moment_nm" => {
            only_the_knee_moment(c.span(), "about-columns")
        }
        (Some(p), Some(_), _) => Err(ck.error(
            p.span(),
            &format!("{field}.about-mm"),
            "give about-mm (a fixed point) or about-columns (a point per row), not both",
        )),
        (Some(p), None, None) => Ok(Some(About::Fixed(point(p, "about-mm")?))),
        (_, None, Some(k)) => Err(ck.error(
            k.span(),
            &format!("{field}.knee-centre-mm"),
            "knee-centre-mm places K in the frame of about-columns, which this entry does not have",
        )),
        (None, Some(c), centre) => {
            let c = c.get_ref();
            let key = format!("{field}.about-columns");
            let (_, scale) = units_of("point_m")
                .iter()
                .find(|(n, _)| n == c.unit.get_ref())
                .ok_or_else(|| {
                    ck.error(
                        c.unit.span(),
                        &format!("{key}.unit"),
                        format!("unknown unit {:?}: expected m or mm", c.unit.get_ref()),
                    )
                })?;
            let x = column_of(ck, table, c.x.get_ref(), c.x.span(), &format!("{key}.x"))?;
            let y = column_of(ck, table, c.y.get_ref(), c.y.span(), &format!("{key}.y"))?;
            for (j, name) in [(x, &c.x), (y, &c.y)] {
                if let Some((i, row)) = table
                    .rows
                    .iter()
                    .enumerate()
                    .find(|(_, r)| (r[j] * scale * 1000.0).abs() > KNEE_POINT_MM)
                {
                    return Err(InputError::new(
                        table.location(Some(i), Some(j)),
                        Some(name.get_ref()),
                        format!(
                            "a point {} m from the tibia's origin, where {} reads the point the \
                             knee moment is about in {}: is the unit right?",
                            crate::format::format_number(row[j] * scale),
                            ck.file,
                            c.unit.get_ref()
                        ),
                    ));
                }
            }
            let knee_centre_m = match centre {
                Some(k) => point(k, "knee-centre-mm")?,
                None => [0.0, 0.0],
            };
            Ok(Some(About::Columns {
                x,
                y,
                scale: *scale,
                knee_centre_m,
            }))
        }
    }
}
