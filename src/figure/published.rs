//! The published study's Figures 3–9 redrawn from a scenario (docs/figures.md
//! *The published figures*): which curves each shows, and the published
//! healthy-knee figures that calibration targets carry (the built-in
//! `scenarios/targets/paper-healthy.toml`, docs/model.md §8) marked on the
//! curves they are figures of, so that the model's value and the published
//! one are read side by side.

use super::curves::{Curve, Published, PublishedKind, Series};
use crate::calibrate::{TargetKind, TargetSet};
use crate::outputs::{self, Output, Units};
use crate::scenario::Scenario;
use crate::study::ActivationRule;

/// The published healthy-knee figures, built into the binary.
pub const PAPER_TARGETS_FILE: &str = "scenarios/targets/paper-healthy.toml";
pub const PAPER_TARGETS_TEXT: &str = include_str!("../../scenarios/targets/paper-healthy.toml");

/// The built-in published figures as a target set.
pub fn paper_targets() -> TargetSet {
    TargetSet::parse(
        &format!("{PAPER_TARGETS_FILE} (built in)"),
        PAPER_TARGETS_TEXT,
    )
    .expect("the built-in targets are valid (checked by tests)")
}

/// What a published figure draws.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Content {
    /// One output for each condition chosen (default: every one).
    Conditions(&'static str),
    /// Several outputs of one condition (default: the first), each
    /// `(key, name in the legend)`.
    Outputs(&'static [(&'static str, &'static str)]),
    /// The minimum hamstring activation of each condition chosen (default:
    /// those not compensated), and the activation chosen for the first.
    Activation,
}

/// One of the published study's figures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PublishedFigure {
    pub number: u8,
    /// Its name for `--figure` (as its number is).
    pub name: &'static str,
    /// What it shows, for the help and the docs.
    pub what: &'static str,
    pub content: Content,
    /// The y axis' title where the curves are of several outputs.
    pub y_title: Option<&'static str>,
}

/// Figures 3–9, in the published order.
pub const FIGURES: [PublishedFigure; 7] = [
    PublishedFigure {
        number: 3,
        name: "activation",
        what: "the minimum hamstring activation needed, and the activation chosen",
        content: Content::Activation,
        y_title: Some("hamstring activation (MIF)"),
    },
    PublishedFigure {
        number: 4,
        name: "ligaments",
        what: "ligament forces of one knee: the ACL bundles' AP forces, the MCL and the medial capsule",
        content: Content::Outputs(&[
            ("aacl_ap_n", "aACL, AP"),
            ("pacl_ap_n", "pACL, AP"),
            ("mcl_n", "MCL"),
            ("capsule_n", "medial capsule"),
        ]),
        y_title: Some("ligament force"),
    },
    PublishedFigure {
        number: 5,
        name: "att",
        what: "anterior tibial translation",
        content: Content::Conditions("att_mm"),
        y_title: None,
    },
    PublishedFigure {
        number: 6,
        name: "hamstrings",
        what: "hamstring activation",
        content: Content::Conditions("hamstring_activation"),
        y_title: None,
    },
    PublishedFigure {
        number: 7,
        name: "tf",
        what: "tibiofemoral contact force",
        content: Content::Conditions("tf_contact_n"),
        y_title: None,
    },
    PublishedFigure {
        number: 8,
        name: "pf",
        what: "patellofemoral contact force",
        content: Content::Conditions("pf_contact_n"),
        y_title: None,
    },
    PublishedFigure {
        number: 9,
        name: "quadriceps",
        what: "quadriceps activation",
        content: Content::Conditions("quadriceps_activation"),
        y_title: None,
    },
];

/// The figure `--figure` names, by number (`5`) or name (`att`).
pub fn find(name: &str) -> Option<&'static PublishedFigure> {
    let name = name.trim();
    FIGURES
        .iter()
        .find(|f| f.name.eq_ignore_ascii_case(name) || f.number.to_string() == name)
}

impl PublishedFigure {
    /// The curves it draws of `scenario`, for `chosen` conditions (indices;
    /// empty: its default), in `units`.
    pub fn series(&self, scenario: &Scenario, chosen: &[usize], units: Units) -> Vec<Series> {
        let output = |key: &str| {
            outputs::find_in(key, units).expect("a published figure's outputs are in the catalogue")
        };
        let all: Vec<usize> = (0..scenario.conditions.len()).collect();
        match self.content {
            Content::Conditions(key) => {
                let conditions = if chosen.is_empty() { &all } else { chosen };
                conditions
                    .iter()
                    .map(|&condition| Series {
                        condition,
                        output: output(key),
                        name: None,
                    })
                    .collect()
            }
            Content::Outputs(keys) => {
                let condition = chosen.first().copied().unwrap_or(0);
                keys.iter()
                    .map(|(key, name)| Series {
                        condition,
                        output: output(key),
                        name: Some(name.to_string()),
                    })
                    .collect()
            }
            Content::Activation => {
                let uncompensated: Vec<usize> = all
                    .iter()
                    .copied()
                    .filter(|&i| {
                        !matches!(scenario.conditions[i].rule, ActivationRule::Compensate(_))
                    })
                    .collect();
                let conditions = match (chosen.is_empty(), uncompensated.is_empty()) {
                    (false, _) => chosen,
                    (true, false) => &uncompensated,
                    (true, true) => &all,
                };
                let minimum = conditions.iter().map(|&condition| Series {
                    condition,
                    output: output("min_hamstring_activation"),
                    name: Some(format!(
                        "minimum needed ({})",
                        scenario.conditions[condition].name
                    )),
                });
                let first = conditions[0];
                let chosen = Series {
                    condition: first,
                    output: output("hamstring_activation"),
                    name: Some(format!("chosen ({})", scenario.conditions[first].name)),
                };
                minimum.chain([chosen]).collect()
            }
        }
    }

    /// The y axis' title: its own, with the condition where its curves
    /// are one condition's outputs (`ligament force of healthy`), and with
    /// their unit.
    pub fn y_title(&self, scenario: &Scenario, series: &[Series]) -> Option<String> {
        let first = series.first()?;
        let unit = first.output.unit;
        self.y_title.map(|t| {
            let t = match self.content {
                Content::Outputs(_) => {
                    format!("{t} of {}", scenario.conditions[first.condition].name)
                }
                _ => t.to_string(),
            };
            if t.ends_with(')') || unit.is_empty() {
                t
            } else {
                format!("{t} ({unit})")
            }
        })
    }
}

/// The targets of `targets` that are figures of a curve in `series`, as
/// marks: a peak with its timing (a `peak-pct` of the same condition and
/// output) or a value `at` a % a point, a peak without a timing a level
/// over its window, a range a band. Values are shown in each curve's unit
/// (a target in N on a curve in body weights is divided by one body
/// weight of `scenario`'s subject).
///
/// A published peak is a magnitude (as calibration compares it): it is
/// drawn on the side of the model's own peak on that curve (`curves`, the
/// figure's, in the order of `series`), so that a posterior force the model
/// gives as negative is set beside its published size.
pub fn marks(
    targets: &TargetSet,
    scenario: &Scenario,
    series: &[Series],
    curves: &[Curve],
) -> Vec<Published> {
    let mut marks = Vec::new();
    for (k, s) in series.iter().enumerate() {
        let sign = |window: (f64, f64)| curves.get(k).map_or(1.0, |c| peak_sign(c, window));
        let condition = &scenario.conditions[s.condition].name;
        let of_curve: Vec<_> = targets
            .targets
            .iter()
            .filter(|t| &t.condition == condition && s.output.is(&t.output))
            .collect();
        // A target's value in the curve's unit, its own N per unit applied.
        let shown = |v: f64, per_unit: f64| match (s.output.unit, scenario.body_weight_n()) {
            (outputs::BODY_WEIGHTS, Some(bw)) => v * per_unit / bw,
            _ => v * per_unit,
        };
        // A peak's timing is a `peak-pct` of the same window.
        let timing = |of: (f64, f64)| {
            of_curve.iter().find_map(|t| match t.kind {
                TargetKind::PeakPct { value, window, .. } if window == of => Some(value),
                _ => None,
            })
        };
        for t in &of_curve {
            let label = |v: f64| short(&s.output, v);
            let (label, kind) = match t.kind {
                TargetKind::Peak { value, window, .. } => {
                    let y = sign(window) * shown(value, t.per_unit).abs();
                    let kind = match timing(window) {
                        Some(x) => PublishedKind::Point { x, y },
                        None => PublishedKind::Level { y, window },
                    };
                    (label(y), kind)
                }
                TargetKind::At { value, pct, .. } => {
                    let y = shown(value, t.per_unit);
                    (label(y), PublishedKind::Point { x: pct, y })
                }
                TargetKind::Range { min, max, window } => {
                    let (min, max) = (shown(min, t.per_unit), shown(max, t.per_unit));
                    let bounds = if min == max {
                        label(min)
                    } else {
                        format!("{} to {}", label(min), label(max))
                    };
                    (
                        format!("{bounds} from {} to {} %", window.0, window.1),
                        PublishedKind::Range { min, max, window },
                    )
                }
                // Drawn with its peak.
                TargetKind::PeakPct { .. } => continue,
            };
            marks.push(Published {
                curve: k,
                label,
                kind,
            });
        }
    }
    marks
}

/// The sign of a curve's peak (its largest magnitude) over a window of the
/// cycle; + where it has none.
fn peak_sign(curve: &Curve, (from, to): (f64, f64)) -> f64 {
    let peak = curve
        .x
        .iter()
        .zip(&curve.values)
        .filter(|(x, _)| (from..=to).contains(*x))
        .filter_map(|(_, v)| *v)
        .fold(0.0f64, |p, v| if v.abs() > p.abs() { v } else { p });
    if peak < 0.0 { -1.0 } else { 1.0 }
}

/// A published value as its label gives it: as written where it is short
/// (`0.71 MIF`, `12 mm`), else with the output's precision (a force in body
/// weights).
fn short(output: &Output, v: f64) -> String {
    let written = format!("{v}");
    let number = if written.len() <= 6 {
        written
    } else {
        output.format(v)
    };
    match output.unit {
        "" => number,
        "°" | "%" => format!("{number}{}", output.unit),
        unit => format!("{number} {unit}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_built_in_targets_are_valid_and_every_figure_is_found() {
        assert!(!paper_targets().targets.is_empty());
        for f in &FIGURES {
            assert_eq!(find(&f.number.to_string()), Some(f));
            assert_eq!(find(f.name), Some(f));
        }
        assert_eq!(find("2"), None);
        assert_eq!(find("nothing"), None);
    }

    /// The published study's figures carry the published healthy-knee
    /// figures on the healthy knee's curves: the aACL's 450 N at 45 %, the
    /// ATT's 12 mm (no timing: a level), the zero minimum on 8–73 %.
    #[test]
    fn the_published_values_are_marked_on_the_healthy_knee() {
        let scenario = Scenario::embedded();
        let targets = paper_targets();
        let marks_of = |n: &str| {
            let f = find(n).unwrap();
            let series = f.series(&scenario, &[], Units::Newtons);
            (series.clone(), marks(&targets, &scenario, &series, &[]))
        };
        let (series, ligaments) = marks_of("4");
        assert_eq!(series.len(), 4);
        assert!(ligaments.iter().any(|m| m.curve == 0
            && m.kind == PublishedKind::Point { x: 45.0, y: 450.0 }
            && m.label == "450 N"));
        assert_eq!(ligaments.len(), 4);
        // Drawn on the side of the model's peak: a curve whose peak is
        // negative has its published magnitude below the axis.
        let falling = Curve {
            name: "aACL".into(),
            look: 0,
            compared: false,
            x: vec![0.0, 1.0],
            values: vec![Some(-60.0), Some(10.0)],
            marks: vec![None, None],
        };
        let ligament = find("4").unwrap();
        let series = ligament.series(&scenario, &[], Units::Newtons);
        let signed = marks(&targets, &scenario, &series[..1], &[falling]);
        assert_eq!(signed[0].kind, PublishedKind::Point { x: 45.0, y: -450.0 });
        assert_eq!(signed[0].label, "-450 N");
        let (_, att) = marks_of("att");
        assert_eq!(att.len(), 1);
        assert_eq!(att[0].curve, 0, "the healthy knee's");
        assert!(matches!(att[0].kind, PublishedKind::Level { y, .. } if y == 12.0));
        let (series, activation) = marks_of("3");
        assert_eq!(series.len(), 3, "healthy's and acld's minimum, the chosen");
        assert!(activation.iter().any(|m| m.kind
            == PublishedKind::Range {
                min: 0.0,
                max: 0.0,
                window: (8.0, 73.0)
            }));
        // In body weights, a force's published value is too.
        let f = find("tf").unwrap();
        let bw = Units::BodyWeights(scenario.body_weight_n().unwrap());
        let series = f.series(&scenario, &[], bw);
        let tf = marks(&targets, &scenario, &series, &[]);
        let PublishedKind::Level { y, .. } = tf[0].kind else {
            panic!("{tf:?}")
        };
        assert!((y - 4590.0 / scenario.body_weight_n().unwrap()).abs() < 1e-9);
    }

    /// Two peaks of one output over two windows each keep their own
    /// timing: the in-vivo targets' TF peaks (0–30 % and 30–60 %), only the
    /// second of which has a published timing.
    #[test]
    fn a_peak_takes_the_timing_of_its_own_window() {
        let scenario = Scenario::embedded();
        let mut targets = TargetSet::load(std::path::Path::new(
            "scenarios/targets/in-vivo-walking.toml",
        ))
        .unwrap();
        targets
            .resolve_units(scenario.body_weight_n(), &scenario.source)
            .unwrap();
        let series = find("tf").unwrap().series(&scenario, &[0], Units::Newtons);
        let tf = marks(&targets, &scenario, &series, &[]);
        let points: Vec<_> = tf
            .iter()
            .filter_map(|m| match m.kind {
                PublishedKind::Point { x, .. } => Some(x),
                _ => None,
            })
            .collect();
        let levels: Vec<_> = tf
            .iter()
            .filter_map(|m| match m.kind {
                PublishedKind::Level { window, .. } => Some(window),
                _ => None,
            })
            .collect();
        assert_eq!(points.len(), 1, "{tf:?}");
        assert!((30.0..=60.0).contains(&points[0]), "{tf:?}");
        assert_eq!(levels, vec![(0.0, 30.0)], "{tf:?}");
    }
}
