//! Which gait data a scenario names: a file beside it, or the built-in copy
//! of the default data when no such file exists; and the offset from the
//! file's knee angle to the model's flexion.

use std::path::Path;

use toml::Spanned;

use super::builtin;
use crate::checks::{Checker, Num, Plausible, Rule};
use crate::error::InputError;
use crate::gait::{GaitCycle, GaitSample};

/// A knee angle's zero may differ from the model's full extension by a few
/// degrees (an implant's coordinates, a lab's marker set), not by more than
/// a third of a right angle.
const OFFSET: Plausible = Plausible::new(-30.0, 30.0, "deg", "a knee angle's offset");

/// `[scenario] knee-angle-offset-deg`: added to the gait file's knee angle to
/// give the model's flexion α (docs/model.md §4.2); 0 where not given.
pub fn knee_angle_offset(ck: &Checker<'_>, raw: Option<&Num>) -> Result<f64, InputError> {
    raw.map(|v| ck.plausible(v, "scenario.knee-angle-offset-deg", Rule::Finite, OFFSET))
        .transpose()
        .map(Option::unwrap_or_default)
}

/// A gait sample as the model sees it: its knee angle moved by the offset.
pub fn as_model_sees(sample: &GaitSample, offset_deg: f64) -> GaitSample {
    GaitSample {
        knee_angle_deg: sample.knee_angle_deg + offset_deg,
        ..*sample
    }
}

/// A gait cycle as the model sees it (see [`as_model_sees`]).
pub fn cycle_as_model_sees(gait: &GaitCycle, offset_deg: f64) -> GaitCycle {
    GaitCycle {
        samples: gait
            .samples
            .iter()
            .map(|s| as_model_sees(s, offset_deg))
            .collect(),
        ..gait.clone()
    }
}

/// Reads the gait file a scenario names (relative to `dir`, the scenario's
/// folder); the built-in copy stands in for [`builtin::GAIT_PATH`] when no
/// such file exists, and is all a scenario without a folder can name.
pub fn load(
    ck: &Checker<'_>,
    gait: &Spanned<String>,
    dir: Option<&Path>,
) -> Result<GaitCycle, InputError> {
    let name = gait.get_ref();
    match dir.map(|d| d.join(name)) {
        Some(path) if path.exists() => {
            let shown = path.display().to_string();
            let text = std::fs::read_to_string(&path).map_err(|e| {
                ck.error(
                    gait.span(),
                    "scenario.gait",
                    format!("cannot read {shown}: {e}"),
                )
            })?;
            GaitCycle::parse(&shown, &text)
        }
        _ if name == builtin::GAIT_PATH => GaitCycle::parse(builtin::GAIT_SOURCE, builtin::GAIT),
        Some(path) => Err(ck.error(
            gait.span(),
            "scenario.gait",
            format!("no gait file at {}", path.display()),
        )),
        None => Err(ck.error(
            gait.span(),
            "scenario.gait",
            format!(
                "only the built-in gait data `{}` can be named here",
                builtin::GAIT_PATH
            ),
        )),
    }
}
