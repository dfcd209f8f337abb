//! Which gait data a scenario names: a file beside it, or the built-in copy
//! of the default data when no such file exists.

use std::path::Path;

use toml::Spanned;

use super::builtin;
use super::checks::Checker;
use crate::error::InputError;
use crate::gait::GaitCycle;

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
