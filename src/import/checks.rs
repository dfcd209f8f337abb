//! Self-checks of an imported cycle, each a warning with its numbers: the
//! knee compressed in stance (before pre-swing), the shank's moment balance
//! where the ankle moment and the markers are given, and the stance foot
//! nearly still (on the floor) or moving steadily with a treadmill's belt,
//! where the markers allow.

use super::cycle::Events;
use crate::gait::{GaitCycle, GaitSample, ShankLoad};
use crate::geometry::{Rotation, Vec2, cross};

/// A knee pulled apart by more than this in stance (N) is worth a warning:
/// walking compresses the knee by hundreds of N.
const LEAST_TENSION_N: f64 = 50.0;

/// The part of the cycle the foot is flat on the ground in walking (% of
/// cycle): after loading response, before heel-off.
const FOOT_FLAT_PCT: [f64; 2] = [10.0, 30.0];

/// The fastest the ankle moves (m/s) while the foot is flat before a warning
/// (walking moves it a few cm/s then; a frame moving with a treadmill's belt
/// or a cycle cut at the wrong heel strikes moves it at walking speed).
const STILL_ANKLE_M_S: f64 = 0.3;

/// The share of the stance ankle moment's peak that the shank's moment
/// balance may miss by (median over stance) before a warning: the shank's
/// weight and inertia, which the balance leaves out, make some 5% of it.
const BALANCE_SHARE: f64 = 0.25;

/// The end of stance the compression check leaves out (% of the cycle
/// before toe-off): in pre-swing the foot carries a few tens of N and the
/// knee may truly be pulled apart by the shank's own weight and motion.
const PRE_SWING_PCT: f64 = 5.0;

/// What the stance foot stands on.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub enum Ground {
    /// The lab's floor: the flat foot is nearly still in the lab's frame.
    #[default]
    Still,
    /// A treadmill's belt, at the given speed (m/s) or at a speed read off
    /// the ankle: the flat foot moves with the belt, steadily.
    Treadmill { belt_m_s: Option<f64> },
}

/// A walking stride's duration (s) and its stance's share of it (% of the
/// cycle) outside these are worth a warning: walking strides take about
/// 0.8–1.6 s with stance about 55–68% of the cycle (Winter's: 0.99 s and 61%);
/// a stride cut at a blip of the contact column, or running, falls outside.
const STRIDE_S: [f64; 2] = [0.6, 2.5];
const STANCE_PCT: [f64; 2] = [45.0, 80.0];

/// Every check's warnings.
pub fn run(cycle: &GaitCycle, times: &[f64], events: &Events, ground: Ground) -> Vec<String> {
    let stance: Vec<&GaitSample> = match cycle.toe_off_pct {
        Some(t) => cycle.samples.iter().filter(|s| s.pct < t).collect(),
        None => Vec::new(),
    };
    let loaded: Vec<&GaitSample> = stance
        .iter()
        .copied()
        .filter(|s| cycle.toe_off_pct.is_some_and(|t| s.pct < t - PRE_SWING_PCT))
        .collect();
    let mut warnings = Vec::new();
    if stance.is_empty() {
        warnings.push(
            "no toe-off: no contact column was read and no toe-off time given (--toe-off \
             SECONDS, or the mapping's toe-off-s), so the stance checks were not run and the \
             plots mark no toe-off"
                .to_string(),
        );
    }
    warnings.extend(compressed_in_stance(&loaded));
    warnings.extend(moment_balance(&stance));
    warnings.extend(foot_still(cycle, times, ground));
    let [start, end] = events.heel_strikes;
    warnings.extend(walking_stride(end - start, cycle.toe_off_pct));
    if let Some(t) = events.toe_off
        && !(start..end).contains(&t)
    {
        warnings.push(format!(
            "toe-off at {t} s lies outside the cycle, {start} s to {end} s"
        ));
    }
    warnings
}

/// A stride too short or too long for walking, or a stance share that is not
/// walking's: the heel strikes found are likely not one stride's.
fn walking_stride(duration_s: f64, toe_off_pct: Option<f64>) -> Option<String> {
    let mut odd = Vec::new();
    if !(STRIDE_S[0]..=STRIDE_S[1]).contains(&duration_s) {
        odd.push(format!(
            "the cycle lasts {duration_s:.3} s (a walking stride takes {}–{} s)",
            STRIDE_S[0], STRIDE_S[1]
        ));
    }
    if let Some(t) = toe_off_pct
        && !(STANCE_PCT[0]..=STANCE_PCT[1]).contains(&t)
    {
        odd.push(format!(
            "stance is {t:.1}% of it (walking's is {}–{}%)",
            STANCE_PCT[0], STANCE_PCT[1]
        ));
    }
    (!odd.is_empty()).then(|| {
        format!(
            "{}: are the heel strikes one stride's? (a blip of the contact column, a threshold too low, or --after may help)",
            odd.join(", and ")
        )
    })
}

/// The knee-loads format's force on the tibia (T, N), where given.
fn knee_force(s: &GaitSample) -> Option<Vec2> {
    match &s.load {
        ShankLoad::Knee(k) => Some(k.force),
        ShankLoad::Shank(_) => None,
    }
}

fn compressed_in_stance(stance: &[&GaitSample]) -> Option<String> {
    let pulled: Vec<(f64, f64)> = stance
        .iter()
        .filter_map(|s| knee_force(s).map(|f| (s.pct, f.y)))
        .filter(|&(_, fy)| fy > LEAST_TENSION_N)
        .collect();
    let (pct, worst) = pulled.iter().copied().max_by(|a, b| a.1.total_cmp(&b.1))?;
    Some(format!(
        "the knee is pulled apart in stance at {} of {} samples before pre-swing \
         (knee_force_proximal_n up to {worst:.0} N at {pct}%), where walking compresses it: is \
         the force the one on the femur rather than the tibia, or its sign reversed?",
        pulled.len(),
        stance.len()
    ))
}

/// About the ankle A, the shank's free body without its weight and inertia:
/// `M_K + (K − A) × F_K + M_ankle ≈ 0`, with the ankle's force `≈ −F_K`.
fn moment_balance(stance: &[&GaitSample]) -> Option<String> {
    let mut misses = Vec::new();
    let mut peak: f64 = 0.0;
    for s in stance {
        let ShankLoad::Knee(k) = &s.load else {
            return None;
        };
        let ((knee, ankle), ankle_moment) = (k.markers?, k.ankle_moment?);
        let force = Rotation::new((s.leg_angle_deg - 90.0).to_radians()).apply(k.force);
        misses.push((k.moment_nm + cross(knee - ankle, force) + ankle_moment).abs());
        peak = peak.max(ankle_moment.abs());
    }
    if misses.is_empty() {
        return None;
    }
    misses.sort_by(f64::total_cmp);
    let median = misses[misses.len() / 2];
    (median > BALANCE_SHARE * peak).then(|| {
        format!(
            "the shank's moment balance about the ankle misses by {median:.1} N·m (median over \
             stance) against a peak ankle moment of {peak:.1} N·m: are the knee moment's sign, \
             the point it is about, or the ankle moment's sign as kneesim reads them (extension \
             and plantarflexion positive)?"
        )
    })
}

/// The ankle's velocity (m/s) between samples while the foot is flat, with
/// the % of cycle it ends at.
fn flat_foot_velocities(cycle: &GaitCycle, times: &[f64]) -> Option<Vec<(f64, Vec2)>> {
    let ankle: Vec<Vec2> = cycle
        .samples
        .iter()
        .map(|s| s.ankle_marker())
        .collect::<Option<_>>()?;
    let velocities: Vec<(f64, Vec2)> = (1..ankle.len())
        .filter(|&i| (FOOT_FLAT_PCT[0]..=FOOT_FLAT_PCT[1]).contains(&cycle.samples[i].pct))
        .map(|i| {
            let v = (ankle[i] - ankle[i - 1]) / (times[i] - times[i - 1]);
            (cycle.samples[i].pct, v)
        })
        .collect();
    (!velocities.is_empty()).then_some(velocities)
}

/// The flat foot is still on the lab's floor, or moves steadily with a
/// treadmill's belt (backward, along X, at the belt's speed).
fn foot_still(cycle: &GaitCycle, times: &[f64], ground: Ground) -> Option<String> {
    let velocities = flat_foot_velocities(cycle, times)?;
    let belt = match ground {
        Ground::Still => Vec2::new(0.0, 0.0),
        Ground::Treadmill {
            belt_m_s: Some(speed),
        } => {
            // The belt runs against the walking direction, whichever way
            // the lab's X points: the side the flat foot moves to.
            let mean = velocities.iter().map(|(_, v)| v.x).sum::<f64>();
            Vec2::new(-speed.abs() * if mean < 0.0 { 1.0 } else { -1.0 }, 0.0)
        }
        Ground::Treadmill { belt_m_s: None } => {
            let n = velocities.len() as f64;
            Vec2::new(velocities.iter().map(|(_, v)| v.x).sum::<f64>() / n, 0.0)
        }
    };
    let (pct, speed) = velocities
        .iter()
        .map(|(pct, v)| (*pct, (*v - belt).norm()))
        .max_by(|a, b| a.1.total_cmp(&b.1))?;
    (speed > STILL_ANKLE_M_S).then(|| match ground {
        Ground::Still => format!(
            "the ankle moves at {speed:.2} m/s at {pct}% of the cycle, while the foot should be \
             flat ({}–{}%): are the markers in a frame that moves (a treadmill's: say so with \
             --treadmill), or is the cycle cut at the wrong heel strikes?",
            FOOT_FLAT_PCT[0], FOOT_FLAT_PCT[1]
        ),
        Ground::Treadmill { .. } => format!(
            "the ankle moves at {speed:.2} m/s against the belt ({:.2} m/s) at {pct}% of the \
             cycle, while the foot should be flat on it ({}–{}%): is the belt's speed right, or \
             is the cycle cut at the wrong heel strikes?",
            belt.x.abs(),
            FOOT_FLAT_PCT[0],
            FOOT_FLAT_PCT[1]
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stride_that_is_not_walking_is_worth_a_warning() {
        assert_eq!(walking_stride(0.99, Some(60.9)), None);
        let short = walking_stride(0.2, Some(1.4)).unwrap();
        assert!(short.contains("the cycle lasts 0.200 s"), "{short}");
        assert!(short.contains("stance is 1.4% of it"), "{short}");
        assert!(
            walking_stride(1.0, Some(90.0))
                .unwrap()
                .contains("stance is 90.0%")
        );
        assert!(walking_stride(3.0, None).unwrap().contains("3.000 s"));
    }
}
