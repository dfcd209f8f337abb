//! The output catalogue: every per-sample output of a solve (docs/model.md §7),
//! with its CSV key, its label and short label, its unit, its precision,
//! whether it is a headline quantity, and how to read it off a solution.
//!
//! The CSV and JSON writers, the study summary, the calibration targets'
//! validation and the interface's plots and readout all read this table, so a
//! new output is one entry here.

use std::sync::LazyLock;

use crate::format::fixed;
use crate::ligament::Ligament;
use crate::solver::{Equilibrium, SampleSolution};

/// How an output's value is read off a sample.
#[derive(Debug, Clone, Copy)]
enum Read {
    /// Defined on every sample.
    Sample(fn(&SampleSolution) -> f64),
    /// Defined where the sample says so (a target, a minimum activation).
    Optional(fn(&SampleSolution) -> Option<f64>),
    /// Defined where the sample has an equilibrium.
    Solved(fn(&Equilibrium) -> f64),
    /// A ligament's tension.
    Tension(Ligament),
    /// A ligament's anterior–posterior force component (x in T).
    Ap(Ligament),
}

/// Which studies an output belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Presence {
    /// Every study.
    Always,
    /// Only studies of a knee with a gastrocnemius (docs/model.md §4.1).
    WithGastrocnemius,
}

/// How many digits a value is shown with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Precision {
    /// This many decimals.
    Fixed(usize),
    /// Scientific notation with this many decimals (residuals).
    Exponent(usize),
}

/// One per-sample output.
#[derive(Debug, Clone)]
pub struct Output {
    /// The CSV column and JSON key (`att_mm`).
    pub key: String,
    /// What a newcomer reads (`anterior tibial translation`).
    pub label: String,
    /// The short form where room is scarce (`ATT`), explained in the help and
    /// docs/interface.md (*Reading the screen*).
    pub short: String,
    /// `mm`, `N`, `MIF`, `°`, `%`, or empty for a pure number.
    pub unit: &'static str,
    pub precision: Precision,
    /// Its rank among the published study's headline quantities, which come
    /// first in summaries and readouts.
    pub headline: Option<usize>,
    /// Whether a study summary reports its peak (not for % of cycle and the
    /// residual).
    pub summarised: bool,
    pub presence: Presence,
    read: Read,
    /// What a value is divided by as read: 1, or one body weight in N for
    /// a force shown in body weights (see [`Units`]).
    divisor: f64,
}

/// The unit forces are given in.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub enum Units {
    #[default]
    Newtons,
    /// Body weights of this many N (the scenario's subject: mass × g).
    BodyWeights(f64),
}

/// A force's unit in body weights, and the ending of its key (`tf_contact_bw`).
pub const BODY_WEIGHTS: &str = "BW";
const NEWTON_KEY: &str = "_n";
const BODY_WEIGHT_KEY: &str = "_bw";

impl Output {
    fn new(key: &str, label: &str, short: &str, unit: &'static str, read: Read) -> Self {
        let precision = Precision::Fixed(match unit {
            "N" => 0,
            "MIF" => 3,
            "°" | "%" => 1,
            _ => 2,
        });
        Self {
            key: key.to_string(),
            label: label.to_string(),
            short: short.to_string(),
            unit,
            precision,
            headline: None,
            summarised: true,
            presence: Presence::Always,
            read,
            divisor: 1.0,
        }
    }

    fn headline(mut self, rank: usize) -> Self {
        self.headline = Some(rank);
        self
    }

    fn not_summarised(mut self) -> Self {
        self.summarised = false;
        self
    }

    fn with_gastrocnemius(mut self) -> Self {
        self.presence = Presence::WithGastrocnemius;
        self
    }

    fn precision(mut self, precision: Precision) -> Self {
        self.precision = precision;
        self
    }

    /// The value at a sample; `None` where it is undefined (an infeasible
    /// sample's forces) or not finite.
    pub fn value(&self, sample: &SampleSolution) -> Option<f64> {
        let eq = sample.equilibrium.as_ref();
        match self.read {
            Read::Sample(f) => Some(f(sample)),
            Read::Optional(f) => f(sample),
            Read::Solved(f) => eq.map(f),
            Read::Tension(l) => eq.map(|e| e.ligament_tensions[l.index()]),
            Read::Ap(l) => eq.map(|e| e.ligament_forces[l.index()].x),
        }
        .map(|v| v / self.divisor)
        .filter(|v| v.is_finite())
    }

    /// This output in `units`: a force in body weights is keyed `…_bw`, in
    /// `BW` with two decimals, its values divided by one body weight; any
    /// other output is itself.
    pub fn in_units(&self, units: Units) -> Output {
        match units {
            Units::BodyWeights(bw) if self.unit == "N" => Output {
                key: body_weight_key(&self.key),
                unit: BODY_WEIGHTS,
                precision: Precision::Fixed(2),
                divisor: bw,
                ..self.clone()
            },
            _ => self.clone(),
        }
    }

    /// Whether this is the catalogue's output `key` (`tf_contact_n`), in N
    /// or in body weights (`tf_contact_bw`).
    pub fn is(&self, key: &str) -> bool {
        self.key == key || (self.unit == BODY_WEIGHTS && self.key == body_weight_key(key))
    }

    /// A value of this output's quantity in the catalogue's unit (N for a
    /// force) in this output's own (body weights where it is in them).
    pub fn from_catalogue_unit(&self, v: f64) -> f64 {
        v / self.divisor
    }

    /// A value with this output's precision, without its unit. A value that
    /// rounds to zero has no sign (`0`, never `-0`).
    pub fn format(&self, v: f64) -> String {
        match self.precision {
            Precision::Fixed(decimals) => fixed(v, decimals),
            Precision::Exponent(decimals) => format!("{v:.decimals$e}"),
        }
    }

    /// A value with its unit (`7.99 mm`, `0.600 MIF`, `9.4°`).
    pub fn format_with_unit(&self, v: f64) -> String {
        match self.unit {
            "" => self.format(v),
            "°" | "%" => format!("{}{}", self.format(v), self.unit),
            unit => format!("{} {unit}", self.format(v)),
        }
    }

    /// The label with its unit (`anterior tibial translation (mm)`).
    pub fn label_with_unit(&self) -> String {
        with_unit(&self.label, self.unit)
    }

    /// The short label with its unit (`ATT (mm)`).
    pub fn short_with_unit(&self) -> String {
        with_unit(&self.short, self.unit)
    }
}

fn with_unit(label: &str, unit: &str) -> String {
    if unit.is_empty() {
        label.to_string()
    } else {
        format!("{label} ({unit})")
    }
}

/// Every output, in the order of `kneesim solve`'s columns.
pub fn catalogue() -> &'static [Output] {
    static CATALOGUE: LazyLock<Vec<Output>> = LazyLock::new(build);
    &CATALOGUE
}

/// The output with this key.
pub fn find(key: &str) -> Option<&'static Output> {
    catalogue().iter().find(|o| o.key == key)
}

/// A force's key in body weights: `tf_contact_n` → `tf_contact_bw`.
fn body_weight_key(key: &str) -> String {
    format!(
        "{}{BODY_WEIGHT_KEY}",
        key.strip_suffix(NEWTON_KEY).unwrap_or(key)
    )
}

/// The output with this key, a force in body weights (`…_bw`) included; its
/// values are read in N unless `units` says otherwise.
pub fn find_in(key: &str, units: Units) -> Option<Output> {
    if let Some(o) = find(key) {
        return Some(o.in_units(units));
    }
    let newton_key = format!("{}{NEWTON_KEY}", key.strip_suffix(BODY_WEIGHT_KEY)?);
    let units = match units {
        Units::Newtons => Units::BodyWeights(1.0),
        bw => bw,
    };
    find(&newton_key).map(|o| o.in_units(units))
}

/// The first `count` headline outputs, in their rank (ATT, the hamstring and
/// quadriceps activations, TF and PF contact, the ACL bundles' AP forces, …).
pub fn headlines(count: usize) -> Vec<&'static Output> {
    let mut out: Vec<&Output> = catalogue()
        .iter()
        .filter(|o| o.headline.is_some_and(|r| r < count))
        .collect();
    out.sort_by_key(|o| o.headline);
    out
}

/// The outputs of results made of these samples, in catalogue order: all
/// but those of a model they were not solved with (the gastrocnemius force
/// belongs to a knee with a gastrocnemius only).
pub fn present<'s>(samples: impl IntoIterator<Item = &'s SampleSolution>) -> Vec<&'static Output> {
    let gastrocnemius = samples.into_iter().any(|s| s.gastrocnemius_force.is_some());
    catalogue()
        .iter()
        .filter(|o| match o.presence {
            Presence::Always => true,
            Presence::WithGastrocnemius => gastrocnemius,
        })
        .collect()
}

/// The outputs a study summary reports for these samples, headline
/// quantities first (in their rank), then the rest in catalogue order.
pub fn summarised<'s>(
    samples: impl IntoIterator<Item = &'s SampleSolution>,
) -> Vec<&'static Output> {
    let mut out: Vec<&Output> = present(samples)
        .into_iter()
        .filter(|o| o.summarised)
        .collect();
    out.sort_by_key(|o| o.headline.unwrap_or(usize::MAX));
    out
}

/// Outputs in `units` (see [`Output::in_units`]).
pub fn in_units(outputs: &[&Output], units: Units) -> Vec<Output> {
    outputs.iter().map(|o| o.in_units(units)).collect()
}

fn build() -> Vec<Output> {
    use Read::{Optional, Sample, Solved};
    let mut out = vec![
        Output::new("pct", "% of gait cycle", "%", "%", Sample(|s| s.pct)).not_summarised(),
        Output::new(
            "knee_angle_deg",
            "knee flexion",
            "knee",
            "°",
            Sample(|s| s.flexion_deg),
        ),
        Output::new("x0_mm", "femur position X0", "X0", "mm", Solved(|e| e.x0)),
        Output::new("y0_mm", "femur position Y0", "Y0", "mm", Solved(|e| e.y0)),
        Output::new(
            "att_mm",
            "anterior tibial translation",
            "ATT",
            "mm",
            Solved(|e| e.att),
        )
        .headline(0),
        Output::new(
            "att_target_mm",
            "ATT target",
            "target",
            "mm",
            Optional(|s| s.att_target),
        ),
        Output::new(
            "hamstring_activation",
            "hamstring activation",
            "ham",
            "MIF",
            Sample(|s| s.activation),
        )
        .headline(1),
        Output::new(
            "min_hamstring_activation",
            "minimum hamstring activation",
            "min ham",
            "MIF",
            Optional(|s| s.min_activation),
        ),
        Output::new(
            "hamstring_force_n",
            "hamstring force",
            "ham F",
            "N",
            Solved(|e| e.hamstring_force),
        ),
        Output::new(
            "quadriceps_activation",
            "quadriceps activation",
            "quad",
            "MIF",
            Solved(|e| e.quadriceps_activation),
        )
        .headline(2),
        Output::new(
            "quadriceps_force_n",
            "quadriceps force",
            "quad F",
            "N",
            Solved(|e| e.quadriceps_force),
        ),
        Output::new(
            "patellar_tendon_n",
            "patellar tendon tension",
            "tendon",
            "N",
            Solved(|e| e.tendon_tension),
        ),
        Output::new(
            "tf_contact_n",
            "tibiofemoral contact force",
            "TF",
            "N",
            Solved(|e| e.tf_contact_force),
        )
        .headline(3),
        Output::new(
            "pf_contact_n",
            "patellofemoral contact force",
            "PF",
            "N",
            Solved(|e| e.pf_contact_force),
        )
        .headline(4),
        Output::new(
            "acl_n",
            "ACL tension (both bundles)",
            "ACL",
            "N",
            Solved(|e| {
                e.ligament_tensions[Ligament::Aacl.index()]
                    + e.ligament_tensions[Ligament::Pacl.index()]
            }),
        )
        .headline(5),
        Output::new(
            "gastrocnemius_force_n",
            "gastrocnemius force",
            "gastroc",
            "N",
            Optional(|s| s.gastrocnemius_force),
        )
        .with_gastrocnemius(),
    ];
    // The ACL bundles' AP components, then their tensions, lead the ligaments
    // among the headline quantities (the published figures are AP).
    for l in Ligament::ALL {
        let rank = |offset: usize| match l {
            Ligament::Aacl => Some(6 + offset),
            Ligament::Pacl => Some(7 + offset),
            _ => None,
        };
        let mut tension = Output::new(
            &format!("{}_n", l.key()),
            &format!("{} tension", l.label()),
            l.short_label(),
            "N",
            Read::Tension(l),
        );
        tension.headline = rank(2);
        let mut ap = Output::new(
            &format!("{}_ap_n", l.key()),
            &format!("{} AP force", l.label()),
            &format!("{} AP", l.short_label()),
            "N",
            Read::Ap(l),
        );
        ap.headline = rank(0);
        out.extend([tension, ap]);
    }
    out.extend([
        Output::new(
            "tf_contact_x_mm",
            "TF contact point x",
            "TF x",
            "mm",
            Solved(|e| e.tf_contact_point.x),
        ),
        Output::new(
            "tf_contact_y_mm",
            "TF contact point y",
            "TF y",
            "mm",
            Solved(|e| e.tf_contact_point.y),
        ),
        Output::new(
            "pf_contact_x_mm",
            "PF contact point x",
            "PF x",
            "mm",
            Solved(|e| e.patella.contact.x),
        ),
        Output::new(
            "pf_contact_y_mm",
            "PF contact point y",
            "PF y",
            "mm",
            Solved(|e| e.patella.contact.y),
        ),
        Output::new(
            "hamstring_angle_deg",
            "hamstring line vs tibia",
            "ham∠",
            "°",
            Solved(|e| e.hamstring_angle_deg()),
        ),
        Output::new(
            "tendon_angle_deg",
            "patellar tendon vs tibia",
            "PT∠",
            "°",
            Solved(|e| e.tendon_angle_deg()),
        ),
        Output::new(
            "residual",
            "largest relative residual",
            "resid",
            "",
            Solved(|e| e.residual()),
        )
        .precision(Precision::Exponent(1))
        .not_summarised(),
    ]);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_output_is_its_catalogue_key_in_either_unit() {
        let tf = find("tf_contact_n").unwrap();
        let in_bw = find_in("tf_contact_n", Units::BodyWeights(700.0)).unwrap();
        assert!(tf.is("tf_contact_n") && in_bw.is("tf_contact_n"));
        assert!(!in_bw.is("pf_contact_n") && !tf.is("tf_contact_bw_x"));
        assert!(find("att_mm").unwrap().is("att_mm"));
    }

    #[test]
    fn keys_labels_and_short_labels_are_unique() {
        let all = catalogue();
        for (i, a) in all.iter().enumerate() {
            for b in &all[i + 1..] {
                assert_ne!(a.key, b.key);
                assert_ne!(a.label, b.label);
                assert_ne!(a.short, b.short, "{} and {}", a.key, b.key);
            }
        }
    }

    #[test]
    fn headline_ranks_are_contiguous() {
        let mut ranks: Vec<usize> = catalogue().iter().filter_map(|o| o.headline).collect();
        ranks.sort();
        assert_eq!(ranks, (0..10).collect::<Vec<_>>());
        let first: Vec<&str> = summarised([])[..3].iter().map(|o| o.key.as_str()).collect();
        assert_eq!(
            first,
            ["att_mm", "hamstring_activation", "quadriceps_activation"]
        );
    }

    #[test]
    fn values_keep_the_precision_of_their_unit() {
        let f = |key: &str, v: f64| find(key).unwrap().format(v);
        assert_eq!(f("tf_contact_n", 3089.96), "3090");
        assert_eq!(f("att_mm", 9.6767), "9.68");
        assert_eq!(f("hamstring_activation", 0.6), "0.600");
        assert_eq!(f("mcl_ap_n", -0.4), "0");
        assert_eq!(f("att_mm", -0.001), "0.00");
        assert_eq!(f("residual", 6.2e-16), "6.2e-16");
        assert_eq!(
            find("knee_angle_deg").unwrap().format_with_unit(9.44),
            "9.4°"
        );
        assert_eq!(find("att_mm").unwrap().format_with_unit(7.991), "7.99 mm");
    }

    #[test]
    fn labels_carry_units() {
        assert_eq!(
            find("att_mm").unwrap().label_with_unit(),
            "anterior tibial translation (mm)"
        );
        assert_eq!(find("aacl_ap_n").unwrap().short_with_unit(), "aACL AP (N)");
        assert_eq!(
            find("capsule_n").unwrap().label_with_unit(),
            "medial capsule tension (N)"
        );
        assert_eq!(
            find("residual").unwrap().label_with_unit(),
            "largest relative residual"
        );
    }
}
