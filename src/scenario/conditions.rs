//! The study's conditions, checked: unique names, known ligaments, rules in
//! range, and compensation references that name uncompensated conditions
//! (docs/model.md §6).

use super::schema::{RawCondition, RawKnee, RawRule};
use crate::checks::{Checker, Rule};
use crate::error::{InputError, Location};
use crate::ligament::{Ligament, LigamentSet};
use crate::study::{ActivationRule, Compensation, Condition, DEFAULT_CAP, UnknownCondition};

pub fn conditions(ck: &Checker<'_>, raw: &[RawCondition]) -> Result<Vec<Condition>, InputError> {
    if raw.is_empty() {
        return Err(InputError::new(
            Location::file(ck.file),
            Some("conditions"),
            "a scenario needs at least one [[conditions]] entry",
        ));
    }
    let mut out: Vec<Condition> = Vec::new();
    for (i, c) in raw.iter().enumerate() {
        let field = |key: &str| format!("conditions[{i}].{key}");
        let name = c.name.get_ref().trim().to_string();
        if name.is_empty()
            || !name
                .chars()
                .all(|ch| ch.is_ascii_alphanumeric() || ch == '-' || ch == '_')
        {
            return Err(ck.error(
                c.name.span(),
                &field("name"),
                format!(
                    "expected a name of letters, digits, `-` and `_`, found {:?}",
                    c.name.get_ref()
                ),
            ));
        }
        if out.iter().any(|o| o.name == name) {
            return Err(ck.error(
                c.name.span(),
                &field("name"),
                format!("a condition named `{name}` comes earlier"),
            ));
        }
        let cut = match c.knee.get_ref() {
            RawKnee::Healthy => LigamentSet::EMPTY,
            RawKnee::AclDeficient => LigamentSet::ACL,
            RawKnee::Cut(keys) => keys
                .iter()
                .map(|k| {
                    Ligament::from_key(k.get_ref()).ok_or_else(|| {
                        let known: Vec<&str> = Ligament::ALL.iter().map(|l| l.key()).collect();
                        ck.error(
                            k.span(),
                            &field("knee.cut"),
                            format!(
                                "unknown ligament {:?}: expected one of {}",
                                k.get_ref(),
                                known.join(", ")
                            ),
                        )
                    })
                })
                .collect::<Result<LigamentSet, _>>()?,
        };
        let rule = match c.activation.get_ref() {
            RawRule::Normal => ActivationRule::Normal,
            RawRule::Minimum => ActivationRule::Minimum,
            RawRule::Floor(a) => ActivationRule::Floor(ck.num(
                a,
                &field("activation.floor"),
                Rule::Within(0.0, 3.0),
            )?),
            RawRule::Constant(a) => ActivationRule::Constant(ck.num(
                a,
                &field("activation.constant"),
                Rule::Within(0.0, 10.0),
            )?),
            RawRule::Compensate(comp) => {
                let f = |key: &str| field(&format!("activation.compensate.{key}"));
                let [start, end] = comp.window_pct.get_ref().get();
                let window_ok =
                    [start, end].iter().all(|v| (0.0..=100.0).contains(v)) && start <= end;
                if !window_ok {
                    return Err(ck.error(
                        comp.window_pct.span(),
                        &f("window-pct"),
                        format!("expected [start, end] with 0 ≤ start ≤ end ≤ 100 (% of cycle), found [{start}, {end}]"),
                    ));
                }
                ActivationRule::Compensate(Compensation {
                    fraction: ck.num(&comp.fraction, &f("fraction"), Rule::Within(0.0, 1.0))?,
                    window_pct: (start, end),
                    healthy: comp.healthy.get_ref().clone(),
                    deficient: comp.deficient.get_ref().clone(),
                    cap: comp
                        .cap
                        .as_ref()
                        .map(|cap| ck.num(cap, &f("cap"), Rule::Within(0.0, 10.0)))
                        .transpose()?
                        .unwrap_or(DEFAULT_CAP),
                })
            }
        };
        let edited_from = c
            .edited_from
            .as_ref()
            .map(|from| from.get_ref().trim().to_string());
        out.push(Condition {
            name,
            cut,
            rule,
            edited_from,
        });
    }
    // References name conditions that exist and are not compensated themselves.
    for (i, c) in raw.iter().enumerate() {
        if let RawRule::Compensate(comp) = c.activation.get_ref() {
            for (key, reference) in [("healthy", &comp.healthy), ("deficient", &comp.deficient)] {
                let target = out.iter().find(|o| o.name == *reference.get_ref());
                let field = format!("conditions[{i}].activation.compensate.{key}");
                match target {
                    None => {
                        let unknown = UnknownCondition::new(
                            reference.get_ref(),
                            out.iter().map(|o| o.name.as_str()),
                        );
                        return Err(ck.error(reference.span(), &field, unknown.to_string()));
                    }
                    Some(t) if matches!(t.rule, ActivationRule::Compensate(_)) => {
                        return Err(ck.error(
                            reference.span(),
                            &field,
                            format!("`{}` is itself compensated: a reference must be solved with its own rule", t.name),
                        ));
                    }
                    Some(_) => {}
                }
            }
        }
    }
    Ok(out)
}
