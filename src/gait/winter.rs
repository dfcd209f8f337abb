//! The Winter format: the shank's motion and the loads the foot puts on it,
//! per sample (the built-in data, Winter 2009 Appendix A; docs/model.md §4).

use csv::StringRecord;

use super::sample::{ShankDynamics, ShankLoad};
use super::table::Header;
use crate::error::InputError;
use crate::geometry::Vec2;

/// The columns a gait file in the Winter format must have, with what each is.
pub const REQUIRED_COLUMNS: [(&str, &str); 15] = [
    ("pct_stride", "% of the gait cycle"),
    ("knee_theta_deg", "knee flexion angle (deg)"),
    ("leg_theta_deg", "shank angle (deg)"),
    ("leg_alpha_rad_s2", "shank angular acceleration (rad/s²)"),
    ("leg_com_x_m", "shank centre of mass X (m)"),
    ("leg_com_y_m", "shank centre of mass Y (m)"),
    (
        "leg_com_ax_m_s2",
        "shank centre of mass acceleration X (m/s²)",
    ),
    (
        "leg_com_ay_m_s2",
        "shank centre of mass acceleration Y (m/s²)",
    ),
    ("knee_marker_x_m", "knee joint centre X (m)"),
    ("knee_marker_y_m", "knee joint centre Y (m)"),
    ("ankle_marker_x_m", "ankle joint centre X (m)"),
    ("ankle_marker_y_m", "ankle joint centre Y (m)"),
    ("leg_ankle_rx_N", "force on the shank at the ankle, X (N)"),
    ("leg_ankle_ry_N", "force on the shank at the ankle, Y (N)"),
    (
        "leg_ankle_moment_Nm",
        "moment on the shank at the ankle (N·m)",
    ),
];

/// Optional columns: the data set's own knee reaction on the shank.
pub const CHECK_COLUMNS: [&str; 3] = ["leg_knee_rx_N", "leg_knee_ry_N", "leg_knee_moment_Nm"];

/// Where the Winter format's columns are (the first three, % of cycle and
/// the angles, are read by the caller).
pub struct Columns {
    required: [usize; 15],
    check: Option<[usize; 3]>,
}

impl Columns {
    pub fn find(header: &Header<'_>) -> Result<Self, InputError> {
        let mut required = [0usize; 15];
        for (slot, (name, what)) in required.iter_mut().zip(REQUIRED_COLUMNS) {
            *slot = header.require(name, what)?;
        }
        let check = match CHECK_COLUMNS.map(|n| header.find(n)) {
            [Some(x), Some(y), Some(m)] => Some([x, y, m]),
            _ => None,
        };
        Ok(Self { required, check })
    }

    /// One row's loads, and the data set's knee reaction where given.
    pub fn row(
        &self,
        header: &Header<'_>,
        record: &StringRecord,
        line: usize,
    ) -> Result<(ShankLoad, Option<(Vec2, f64)>), InputError> {
        let v: Vec<f64> = self.required[3..]
            .iter()
            .map(|&i| header.cell(record, line, i))
            .collect::<Result<_, _>>()?;
        let knee_reaction = match self.check {
            Some([x, y, m]) => Some((
                Vec2::new(header.cell(record, line, x)?, header.cell(record, line, y)?),
                header.cell(record, line, m)?,
            )),
            None => None,
        };
        let load = ShankLoad::Shank(ShankDynamics {
            leg_alpha_rad_s2: v[0],
            com: Vec2::new(v[1], v[2]),
            com_acceleration: Vec2::new(v[3], v[4]),
            knee_marker: Vec2::new(v[5], v[6]),
            ankle_marker: Vec2::new(v[7], v[8]),
            ankle_force: Vec2::new(v[9], v[10]),
            ankle_moment: v[11],
        });
        Ok((load, knee_reaction))
    }
}
