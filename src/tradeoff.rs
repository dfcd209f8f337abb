//! The compensation trade-off: a compensated condition's fraction swept from
//! 0 to 100 %, and at each fraction what the hamstrings and the knee pay (the
//! peak hamstring and quadriceps activations, the peak tibiofemoral and
//! patellofemoral contact forces) for the ATT they take back. The published
//! study's conclusion as curves instead of two points (docs/model.md §6).

use std::sync::atomic::AtomicUsize;

use crate::outputs;
use crate::scenario::Scenario;
use crate::solver::{SampleSolution, Status};
use crate::study::{ActivationRule, StudyResult};
use crate::summary::{Peak, peak};
use crate::sweep::{self, Axis, SweepError};

/// The fraction's step: 5 %.
pub const STEP: f64 = 0.05;

/// The outputs whose peaks a trade-off reports, in order.
pub const COSTS: [&str; 4] = [
    "hamstring_activation",
    "quadriceps_activation",
    "tf_contact_n",
    "pf_contact_n",
];

/// One fraction's results.
#[derive(Debug, Clone, PartialEq)]
pub struct TradeOffPoint {
    pub fraction: f64,
    /// The peak of each of [`COSTS`] over the solved samples of the cycle.
    pub peaks: [Option<Peak>; 4],
    /// The share of the extra ATT taken back (%), averaged over the window's
    /// samples that have a target: 100 brings the deficient knee back to the
    /// healthy one; `None` where no sample has a target.
    pub att_reduction_pct: Option<f64>,
    /// Samples of the window with a target that no activation reaches.
    pub unreachable: usize,
    /// Samples of the window with a target.
    pub targets: usize,
}

/// The trade-off of condition `index` (a compensated one) of `scenario`.
pub fn trade_off(scenario: &Scenario, index: usize) -> Result<Vec<TradeOffPoint>, SweepError> {
    trade_off_unless(scenario, index, &|| false).map(|points| points.unwrap_or_default())
}

/// The trade-off, given up (`None`) as soon as `stale` says no one waits
/// for it any more: each fraction's study asks first.
pub fn trade_off_unless(
    scenario: &Scenario,
    index: usize,
    stale: &(dyn Fn() -> bool + Sync),
) -> Result<Option<Vec<TradeOffPoint>>, SweepError> {
    let name = scenario.conditions[index].name.clone();
    let ActivationRule::Compensate(comp) = &scenario.conditions[index].rule else {
        return Err(SweepError::Axis {
            argument: name,
            message: "not a compensated condition".into(),
        });
    };
    let (healthy, deficient) = (comp.healthy.clone(), comp.deficient.clone());
    let path = format!("conditions[{index}].activation.compensate.fraction");
    let axis = Axis::new(&format!("{path}=0:1:{STEP}"), &path, 0.0, 1.0, STEP)?;
    let points = sweep::points(scenario, &[axis])?;
    let done = AtomicUsize::new(0);
    Ok(sweep::run_unless(&points, &done, stale, |p, study| {
        point(p.values[0], &study, &name, &healthy, &deficient)
    }))
}

/// The points as CSV: one row per fraction, each cost's peak and where in
/// the cycle it is (empty where no sample solved), the share of the extra
/// ATT taken back, and the targets missed of those in the window.
pub fn write_csv(w: &mut dyn std::io::Write, points: &[TradeOffPoint]) -> std::io::Result<()> {
    let mut header = vec!["fraction_pct".to_string()];
    for key in COSTS {
        header.push(format!("peak_{key}"));
        header.push(format!("peak_{key}_at_pct"));
    }
    header.extend(["att_taken_back_pct", "unreachable", "targets"].map(String::from));
    writeln!(w, "{}", header.join(","))?;
    let number = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v}"));
    for p in points {
        let mut row = vec![format!("{}", (p.fraction * 100.0 * 1e6).round() / 1e6)];
        for peak in &p.peaks {
            row.push(number(peak.map(|k| k.value)));
            row.push(number(peak.map(|k| k.pct)));
        }
        row.push(number(p.att_reduction_pct));
        row.push(p.unreachable.to_string());
        row.push(p.targets.to_string());
        writeln!(w, "{}", row.join(","))?;
    }
    Ok(())
}

fn point(
    fraction: f64,
    study: &StudyResult,
    name: &str,
    healthy: &str,
    deficient: &str,
) -> TradeOffPoint {
    let samples = |n: &str| {
        study
            .condition(n)
            .map(|c| c.samples.as_slice())
            .unwrap_or_default()
    };
    let (comp, h, d) = (samples(name), samples(healthy), samples(deficient));
    let peaks = COSTS.map(|key| outputs::find(key).and_then(|o| peak(o, comp)));
    let (reduction, unreachable, targets) = reduction(comp, h, d);
    TradeOffPoint {
        fraction,
        peaks,
        att_reduction_pct: reduction,
        unreachable,
        targets,
    }
}

/// The mean share of the extra ATT taken back over the samples with a target
/// (unreachable ones count with the lowest ATT found), the number of those
/// that are unreachable, and of those with a target.
fn reduction(
    comp: &[SampleSolution],
    healthy: &[SampleSolution],
    deficient: &[SampleSolution],
) -> (Option<f64>, usize, usize) {
    let att = |s: &SampleSolution| s.equilibrium.map(|e| e.att);
    let mut shares = Vec::new();
    let (mut unreachable, mut targets) = (0, 0);
    for ((c, h), d) in comp.iter().zip(healthy).zip(deficient) {
        if c.att_target.is_none() {
            continue;
        }
        targets += 1;
        unreachable += usize::from(c.status == Status::Unreachable);
        if let (Some(c), Some(h), Some(d)) = (att(c), att(h), att(d))
            && d > h
        {
            shares.push((d - c) / (d - h) * 100.0);
        }
    }
    let mean = (!shares.is_empty()).then(|| shares.iter().sum::<f64>() / shares.len() as f64);
    (mean, unreachable, targets)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_trade_off_runs_from_the_deficient_knee_to_full_compensation() {
        let scenario = Scenario::embedded();
        let comp50 = scenario.condition_index("comp50").unwrap();
        let curve = trade_off(&scenario, comp50).unwrap();
        assert_eq!(curve.len(), 21);
        assert_eq!(curve[10].fraction, 0.5);
        // At 0 nothing is taken back, and the costs are the deficient knee's.
        assert!(curve[0].att_reduction_pct.unwrap().abs() < 1e-6);
        let study = scenario.run_study();
        let acld = &study.condition("acld").unwrap().samples;
        let tf = outputs::find("tf_contact_n").unwrap();
        assert_eq!(curve[0].peaks[2], peak(tf, acld));
        // At the scenario's own 50 % the costs are the study's comp50 costs.
        let comp = &study.condition("comp50").unwrap().samples;
        assert_eq!(curve[10].peaks[2], peak(tf, comp));
        // More compensation takes more ATT back.
        let reached: Vec<f64> = curve.iter().map(|p| p.att_reduction_pct.unwrap()).collect();
        assert!(
            reached[20] > reached[10] && reached[10] > reached[0],
            "{reached:?}"
        );
        assert!(
            trade_off(&scenario, 0).is_err(),
            "healthy is not compensated"
        );
    }

    /// A sweep made stale stops: no study runs once `stale` says so, and
    /// none is answered. Not stale, it runs whole.
    #[test]
    fn a_stale_trade_off_stops() {
        use std::sync::atomic::{AtomicBool, Ordering};
        let scenario = Scenario::embedded();
        let comp50 = scenario.condition_index("comp50").unwrap();
        assert!(
            trade_off_unless(&scenario, comp50, &|| true)
                .unwrap()
                .is_none()
        );
        let asked = AtomicBool::new(false);
        let fresh = trade_off_unless(&scenario, comp50, &|| {
            asked.store(true, Ordering::Relaxed);
            false
        })
        .unwrap()
        .unwrap();
        assert!(asked.load(Ordering::Relaxed), "each study asks first");
        assert_eq!(fresh.len(), 21);
        let mut csv = Vec::new();
        write_csv(&mut csv, &fresh).unwrap();
        let csv = String::from_utf8(csv).unwrap();
        assert_eq!(csv.lines().count(), 22, "{csv}");
        assert!(csv.starts_with("fraction_pct,peak_"), "{csv}");
    }
}
