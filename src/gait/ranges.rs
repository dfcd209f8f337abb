//! The plausible range of every gait column (docs/model.md §4): a value
//! outside it is a unit or convention slip, not a gait, and the message says
//! which slip it most likely is.

/// The plausible range of a gait column's values, and the unit slip a value
/// outside it most likely is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColumnRange {
    pub column: &'static str,
    pub min: f64,
    pub max: f64,
    /// What the column holds, for the message.
    pub what: &'static str,
    /// A likely slip: the factor that brings a value written in that unit
    /// into the column's, and the unit.
    pub slip: Option<(f64, &'static str)>,
    /// What a value outside the range probably means, where no slip explains it.
    pub meaning: &'static str,
}

const fn range(
    column: &'static str,
    min: f64,
    max: f64,
    what: &'static str,
    slip: Option<(f64, &'static str)>,
    meaning: &'static str,
) -> ColumnRange {
    ColumnRange {
        column,
        min,
        max,
        what,
        slip,
        meaning,
    }
}

const MM: Option<(f64, &str)> = Some((1e-3, "mm"));
const POSITION: &str = "a laboratory is not that large: is it in mm, or in another frame?";
const FORCE: &str = "no walking or running trial loads the shank so: is it in another unit?";

/// The plausible range of every gait column (docs/model.md §4), generous
/// enough for any human walking or running trial: % of cycle may run a little
/// past one stride; a knee flexes −30° (hyperextension) to 150°; the shank
/// angle, CCW from +X, may be written in any turn (±360°); shank angular
/// accelerations stay within ±2000 rad/s² and accelerations of its centre of
/// mass within ±1000 m/s² (100 g, past any heel strike); positions are in a
/// laboratory frame, within 100 m forward and 10 m up or down; forces within
/// 20 kN (25 body weights) and moments within 2000 N·m. A value outside is a
/// unit or convention slip, not a gait, and is refused before any solve.
pub const COLUMN_RANGES: [ColumnRange; 24] = [
    range(
        "pct_stride",
        -5.0,
        105.0,
        "a % of the gait cycle (%)",
        None,
        "% of cycle runs from 0 to 100 over one stride: is it a frame number or a time?",
    ),
    range(
        "knee_theta_deg",
        -30.0,
        150.0,
        "a knee flexion angle (deg)",
        None,
        "no knee flexes so far: is the column flexion in degrees, 0 straight and positive flexed?",
    ),
    range(
        "leg_theta_deg",
        -360.0,
        360.0,
        "a shank angle (deg)",
        None,
        "an angle in degrees lies within one turn either way: is it in another unit?",
    ),
    range(
        "leg_alpha_rad_s2",
        -2000.0,
        2000.0,
        "a shank angular acceleration (rad/s²)",
        Some((std::f64::consts::PI / 180.0, "deg/s²")),
        "no shank accelerates so: is it in another unit?",
    ),
    range(
        "leg_com_x_m",
        -100.0,
        100.0,
        "a shank centre of mass X (m)",
        MM,
        POSITION,
    ),
    range(
        "leg_com_y_m",
        -10.0,
        10.0,
        "a shank centre of mass Y (m)",
        MM,
        POSITION,
    ),
    range(
        "leg_com_ax_m_s2",
        -1000.0,
        1000.0,
        "a shank centre of mass acceleration X (m/s²)",
        Some((1e-3, "mm/s²")),
        "that is past 100 g: is it in another unit?",
    ),
    range(
        "leg_com_ay_m_s2",
        -1000.0,
        1000.0,
        "a shank centre of mass acceleration Y (m/s²)",
        Some((1e-3, "mm/s²")),
        "that is past 100 g: is it in another unit?",
    ),
    range(
        "knee_marker_x_m",
        -100.0,
        100.0,
        "a knee joint centre X (m)",
        MM,
        POSITION,
    ),
    range(
        "knee_marker_y_m",
        -10.0,
        10.0,
        "a knee joint centre Y (m)",
        MM,
        POSITION,
    ),
    range(
        "ankle_marker_x_m",
        -100.0,
        100.0,
        "an ankle joint centre X (m)",
        MM,
        POSITION,
    ),
    range(
        "ankle_marker_y_m",
        -10.0,
        10.0,
        "an ankle joint centre Y (m)",
        MM,
        POSITION,
    ),
    range(
        "leg_ankle_rx_N",
        -20000.0,
        20000.0,
        "a force on the shank at the ankle, X (N)",
        None,
        FORCE,
    ),
    range(
        "leg_ankle_ry_N",
        -20000.0,
        20000.0,
        "a force on the shank at the ankle, Y (N)",
        None,
        FORCE,
    ),
    range(
        "leg_ankle_moment_Nm",
        -2000.0,
        2000.0,
        "a moment on the shank at the ankle (N·m)",
        Some((1e-3, "N·mm")),
        FORCE,
    ),
    range(
        "leg_knee_rx_N",
        -20000.0,
        20000.0,
        "a knee reaction on the shank, X (N)",
        None,
        FORCE,
    ),
    range(
        "leg_knee_ry_N",
        -20000.0,
        20000.0,
        "a knee reaction on the shank, Y (N)",
        None,
        FORCE,
    ),
    range(
        "leg_knee_moment_Nm",
        -2000.0,
        2000.0,
        "a knee reaction moment on the shank (N·m)",
        Some((1e-3, "N·mm")),
        FORCE,
    ),
    range(
        "heel_x_m",
        -100.0,
        100.0,
        "a heel marker X (m)",
        MM,
        POSITION,
    ),
    range("heel_y_m", -10.0, 10.0, "a heel marker Y (m)", MM, POSITION),
    range(
        "knee_force_anterior_n",
        -20000.0,
        20000.0,
        "a force on the tibia across the knee, anterior (N)",
        None,
        FORCE,
    ),
    range(
        "knee_force_proximal_n",
        -20000.0,
        20000.0,
        "a force on the tibia across the knee, proximal (N)",
        None,
        FORCE,
    ),
    range(
        "knee_moment_nm",
        -2000.0,
        2000.0,
        "a moment on the tibia about the knee (N·m)",
        Some((1e-3, "N·mm")),
        FORCE,
    ),
    range(
        "ankle_moment_nm",
        -2000.0,
        2000.0,
        "a plantarflexor moment at the ankle (N·m)",
        Some((1e-3, "N·mm")),
        FORCE,
    ),
];

impl ColumnRange {
    /// The range of a column, by name.
    pub fn of(column: &str) -> Option<&'static ColumnRange> {
        COLUMN_RANGES.iter().find(|r| r.column == column)
    }

    /// `Err` with the range and what the value probably means, where `v` is
    /// outside it.
    /// `written` is the value as the file has it.
    pub fn check(&self, v: f64, written: &str) -> Result<(), String> {
        if (self.min..=self.max).contains(&v) {
            return Ok(());
        }
        let unit = self
            .what
            .rsplit_once('(')
            .map_or("", |(_, u)| u.trim_end_matches(')'));
        let hint = match self.slip {
            Some((factor, slip)) if (self.min..=self.max).contains(&(v * factor)) => format!(
                "is it in {slip}? the column is in {unit}, so write {}",
                crate::format::format_number(crate::format::round_significant(v * factor, 6))
            ),
            _ => self.meaning.to_string(),
        };
        Err(format!(
            "{written} is outside the plausible range of {}, {} to {} {unit}; {hint}",
            self.what, self.min, self.max
        ))
    }
}
