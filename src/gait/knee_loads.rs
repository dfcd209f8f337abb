//! The knee-loads format: per sample, the knee and shank angles and the
//! resultant on the tibia of everything that crosses the knee, in the tibial
//! frame T, with its moment about the knee joint centre — what any
//! inverse-dynamics pipeline gives (docs/model.md §4). Optionally the ankle
//! moment and the knee and ankle markers, which a gastrocnemius needs
//! (docs/model.md §4.1).

use csv::StringRecord;

use super::sample::{GivenKneeLoad, ShankLoad};
use super::table::Header;
use crate::error::InputError;
use crate::geometry::Vec2;

/// The column whose presence makes a gait file one in the knee-loads format.
pub const FORMAT_COLUMN: &str = "knee_force_anterior_n";

/// The columns a gait file in the knee-loads format must have.
pub const KNEE_LOADS_COLUMNS: [(&str, &str); 6] = [
    ("pct_stride", "% of the gait cycle"),
    ("knee_theta_deg", "knee flexion angle (deg)"),
    ("leg_theta_deg", "shank angle (deg)"),
    (
        FORMAT_COLUMN,
        "force on the tibia across the knee, anterior in T (N)",
    ),
    (
        "knee_force_proximal_n",
        "force on the tibia across the knee, proximal in T (N)",
    ),
    (
        "knee_moment_nm",
        "moment on the tibia about the knee joint centre, extension positive (N·m)",
    ),
];

/// The optional ankle moment.
pub const ANKLE_MOMENT_COLUMN: (&str, &str) = (
    "ankle_moment_nm",
    "plantarflexor moment of the foot on the shank (N·m)",
);

/// Optional columns, all or none: the knee and ankle joint centres in G.
pub const MARKER_COLUMNS: [(&str, &str); 4] = [
    ("knee_marker_x_m", "knee joint centre X (m)"),
    ("knee_marker_y_m", "knee joint centre Y (m)"),
    ("ankle_marker_x_m", "ankle joint centre X (m)"),
    ("ankle_marker_y_m", "ankle joint centre Y (m)"),
];

/// Where the knee-loads format's columns are (the first three, % of cycle
/// and the angles, are read by the caller).
pub struct Columns {
    loads: [usize; 3],
    ankle_moment: Option<usize>,
    markers: Option<Vec<usize>>,
}

impl Columns {
    pub fn find(header: &Header<'_>) -> Result<Self, InputError> {
        let mut loads = [0usize; 3];
        for (slot, (name, what)) in loads.iter_mut().zip(&KNEE_LOADS_COLUMNS[3..]) {
            *slot = header.require(name, what)?;
        }
        Ok(Self {
            loads,
            ankle_moment: header.find(ANKLE_MOMENT_COLUMN.0),
            markers: header.all_or_none(&MARKER_COLUMNS, "the knee and ankle markers")?,
        })
    }

    pub fn row(
        &self,
        header: &Header<'_>,
        record: &StringRecord,
        line: usize,
    ) -> Result<ShankLoad, InputError> {
        let cell = |i: usize| header.cell(record, line, i);
        let [x, y, m] = self.loads;
        let markers = match self.markers.as_deref() {
            Some(&[kx, ky, ax, ay]) => Some((
                Vec2::new(cell(kx)?, cell(ky)?),
                Vec2::new(cell(ax)?, cell(ay)?),
            )),
            _ => None,
        };
        Ok(ShankLoad::Knee(GivenKneeLoad {
            force: Vec2::new(cell(x)?, cell(y)?),
            moment_nm: cell(m)?,
            ankle_moment: self.ankle_moment.map(cell).transpose()?,
            markers,
        }))
    }
}

#[cfg(test)]
mod tests {
    use crate::gait::{GaitCycle, GaitFormat, ShankLoad};
    use crate::geometry::Vec2;

    const HEADER: &str = "pct_stride,event,knee_theta_deg,leg_theta_deg,knee_force_anterior_n,\
                          knee_force_proximal_n,knee_moment_nm";

    fn text(rows: &[&str]) -> String {
        format!("# knee loads\n{HEADER}\n{}\n", rows.join("\n"))
    }

    #[test]
    fn the_header_picks_the_format() {
        let cycle = GaitCycle::parse(
            "k.csv",
            &text(&[
                "0,HCR,1,100,-50,-300,10",
                "50,TOR,20,90,0,-800,-5",
                "100,,2,101,10,-20,1",
            ]),
        )
        .unwrap();
        assert_eq!(cycle.format, GaitFormat::KneeLoads);
        assert_eq!(cycle.toe_off_pct, Some(50.0));
        let ShankLoad::Knee(k) = cycle.samples[1].load else {
            panic!("a knee-loads sample")
        };
        assert_eq!((k.force, k.moment_nm), (Vec2::new(0.0, -800.0), -5.0));
        assert_eq!((k.ankle_moment, k.markers), (None, None));
        assert_eq!(cycle.samples[1].knee_marker(), None);
    }

    #[test]
    fn its_columns_are_required_and_range_checked_where_they_are() {
        let e = GaitCycle::parse(
            "k.csv",
            &text(&[
                "0,,1,100,-50,-300",
                "1,,1,100,-50,-300",
                "2,,1,100,-50,-300",
            ])
            .replace(",knee_moment_nm", ""),
        )
        .unwrap_err();
        assert_eq!(e.field.as_deref(), Some("knee_moment_nm"));
        assert_eq!(e.location.line, Some(2));
        assert!(e.message.contains("missing column"), "{e}");

        let e = GaitCycle::parse(
            "k.csv",
            &text(&[
                "0,,1,100,-50,-300,10",
                "1,,1,100,-50,-300,45000",
                "2,,1,100,-50,-300,1",
            ]),
        )
        .unwrap_err();
        assert_eq!((e.location.line, e.location.column), (Some(4), Some(7)));
        assert_eq!(e.field.as_deref(), Some("knee_moment_nm"));
        assert!(
            e.message
                .contains("is it in N·mm? the column is in N·m, so write 45"),
            "{e}"
        );
    }

    #[test]
    fn the_markers_come_all_together_and_a_gastrocnemius_needs_them() {
        let partial = text(&[
            "0,,1,100,-50,-300,10",
            "1,,1,100,-50,-300,1",
            "2,,1,100,-50,-300,1",
        ])
        .replace(HEADER, &format!("{HEADER},knee_marker_x_m"))
        .replace(",10\n", ",10,1\n")
        .replace(",1\n", ",1,1\n");
        let e = GaitCycle::parse("k.csv", &partial).unwrap_err();
        assert_eq!(e.field.as_deref(), Some("knee_marker_y_m"));

        let heel_only = text(&[
            "0,,1,100,-50,-300,10,1,0",
            "1,,1,100,-50,-300,1,1,0",
            "2,,1,100,-50,-300,1,1,0",
        ])
        .replace(HEADER, &format!("{HEADER},heel_x_m,heel_y_m"));
        let cycle = GaitCycle::parse("k.csv", &heel_only).unwrap();
        let e = cycle.require_heel_marker().unwrap_err();
        assert_eq!(e.field.as_deref(), Some("knee_marker_x_m"));
        assert!(e.message.contains("the knee and ankle markers"), "{e}");
    }
}
