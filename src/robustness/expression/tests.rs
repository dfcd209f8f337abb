//! The claim language's tests: parsing, errors located in the claim, and
//! outcomes within a tolerance.

use super::*;

fn peak(condition: &str, output: &str, window: Option<(f64, f64)>) -> Term {
    Term::Peak {
        condition: condition.into(),
        output: output.into(),
        window,
        extreme: Extreme::Magnitude,
    }
}

#[test]
fn chains_windows_and_conjunctions_parse() {
    let e = parse("comp100.tf_contact_n > comp50.tf_contact_n >healthy.tf_contact_n").unwrap();
    assert_eq!(e.comparisons.len(), 1);
    assert_eq!(e.comparisons[0].ops, [Op::Gt, Op::Gt]);
    assert_eq!(
        e.comparisons[0].terms[2].term,
        peak("healthy", "tf_contact_n", None)
    );
    assert_eq!(e.comparisons[0].terms[2].offset, 44);
    let e = parse(
        "comp50.hamstring_activation[7, 60] < scenario.activation.normal.peak and comp100.unreachable = 0",
    )
    .unwrap();
    let terms: Vec<&Term> = e.terms().map(|t| &t.term).collect();
    assert_eq!(
        terms,
        [
            &peak("comp50", "hamstring_activation", Some((7.0, 60.0))),
            &Term::Scenario("activation.normal.peak".into()),
            &Term::Unreachable {
                condition: "comp100".into(),
                window: None
            },
            &Term::Number(0.0),
        ]
    );
    assert_eq!(
        parse("scenario.condyle.centre-mm[0] <= -1.5e1")
            .unwrap()
            .comparisons[0]
            .terms[1]
            .term,
        Term::Number(-15.0)
    );
}

#[test]
fn errors_point_at_the_problem() {
    let at = |text: &str| parse(text).unwrap_err();
    let e = at("acld.att_mm > healthy.att");
    assert_eq!(e.offset, 22);
    assert!(
        e.message.contains("unknown output \"att\""),
        "{}",
        e.message
    );
    let e = at("acld.att_mm");
    assert_eq!(e.offset, 11);
    assert!(e.message.contains("expected a comparison"), "{}", e.message);
    let e = at("acld.att_mm > 1 or acld.att_mm < 2");
    assert_eq!(e.offset, 16);
    assert!(e.message.contains("`and`"), "{}", e.message);
    let e = at("acld.att_mm[60, 7] > 1");
    assert_eq!(e.offset, 11);
    assert!(e.message.contains("0 ≤ start ≤ end ≤ 100"), "{}", e.message);
    assert!(at("acld > 1").message.contains("expected `.`"));
    assert!(at("> 1").message.contains("expected a term"));
    assert!(at("acld.att_mm > 1e").message.contains("expected a number"));
    assert!(at("acld.att_mm[7 60] > 1").message.contains("expected `,`"));
}

#[test]
fn numbers_that_are_not_finite_are_named() {
    let at = |text: &str| parse(text).unwrap_err();
    for (text, offset, found) in [
        ("healthy.att_mm[nan, 60] > 1", 15, "found nan"),
        ("healthy.att_mm[0, inf] > 1", 18, "found inf"),
        ("healthy.att_mm > -inf", 17, "found -inf"),
        ("healthy.att_mm > NaN", 17, "found NaN"),
    ] {
        let e = at(text);
        assert_eq!(e.offset, offset, "{text}: {}", e.message);
        assert!(
            e.message.starts_with("expected a finite number") && e.message.contains(found),
            "{text}: {}",
            e.message
        );
    }
    let e = at("healthy.att_mm > 1e999");
    assert!(
        e.message.contains("1e999 is too large a number"),
        "{}",
        e.message
    );
    let e = at("healthy.att_mm[, 60] > 1");
    assert_eq!(e.message, "expected a number, found \",\"");
    let e = at("healthy.att_mm[0,");
    assert_eq!(e.message, "expected a number, found the end of the claim");
    assert!(parse("healthy.att_mm > 99999999999999999999999").is_ok());
}

struct Known;

impl Facts for Known {
    fn peak(
        &self,
        c: &str,
        o: &Output,
        _: Option<(f64, f64)>,
        _: Extreme,
    ) -> Result<f64, Undefined> {
        match (c, o.key.as_str()) {
            ("a", "att_mm") => Ok(2.0),
            ("b", "att_mm") => Ok(1.0),
            _ => Err(Undefined::Infeasible),
        }
    }
    fn unreachable(&self, _: &str, _: Option<(f64, f64)>) -> Result<f64, Undefined> {
        Err(Undefined::NoTarget)
    }
    fn scenario(&mut self, _: &str) -> f64 {
        1.5
    }
    fn to_compensate(&self, c: &str) -> Result<(), Undefined> {
        match c {
            "small" => Err(Undefined::LittleExcess),
            _ => Ok(()),
        }
    }
}

#[test]
fn claims_hold_fail_or_are_undefined() {
    let eval = |text: &str| {
        parse(text)
            .unwrap()
            .evaluate(&mut Known, Tolerance::DEFAULT)
    };
    assert_eq!(eval("a.att_mm > b.att_mm"), ClaimOutcome::Holds);
    assert_eq!(
        eval("a.att_mm > scenario.x > b.att_mm"),
        ClaimOutcome::Holds
    );
    assert_eq!(eval("a.att_mm > 3 > b.att_mm"), ClaimOutcome::Fails);
    assert_eq!(eval("a.att_mm >= 2 and a.att_mm = 2"), ClaimOutcome::Holds);
    assert_eq!(eval("a.att_mm > 1 and b.att_mm > 1.5"), ClaimOutcome::Fails);
    assert_eq!(
        eval("a.att_mm > 1 and b.att_mm > 1"),
        ClaimOutcome::Tie,
        "b.att_mm is 1: a tie decides the claim"
    );
    assert_eq!(
        eval("b.att_mm > 5 and c.att_mm > 1"),
        ClaimOutcome::Undefined(Undefined::Infeasible),
        "a claim with an undefined term is undefined, even where it would fail"
    );
    assert_eq!(
        eval("a.unreachable = 0"),
        ClaimOutcome::Undefined(Undefined::NoTarget)
    );
    assert_eq!(
        eval("small.att_mm > 1"),
        ClaimOutcome::Undefined(Undefined::LittleExcess),
        "a condition with too little to compensate is not compared"
    );
}

#[test]
fn values_within_the_tolerance_are_tied() {
    let t = Tolerance {
        relative: 1e-6,
        absolute: 1e-3,
    };
    // Relative above the absolute: 1e-6 of 2000 is 2e-3.
    assert!(t.tied(2000.0, 2000.002));
    assert!(!t.tied(2000.0, 2000.0021));
    // Absolute near zero.
    assert!(t.tied(0.0, 1e-3) && t.tied(-5e-4, 5e-4));
    assert!(!t.tied(0.0, 1.001e-3));
    assert!(Tolerance::EXACT.tied(1.0, 1.0) && !Tolerance::EXACT.tied(1.0, 1.0 + 1e-15));
}

/// Two peaks that are one value computed along two paths: `a` and `b`
/// differ by `gap`.
struct Pair(f64);

impl Facts for Pair {
    fn peak(
        &self,
        c: &str,
        _: &Output,
        _: Option<(f64, f64)>,
        _: Extreme,
    ) -> Result<f64, Undefined> {
        Ok(if c == "a" { 0.1 * 3.0 + self.0 } else { 0.3 })
    }
    fn unreachable(&self, _: &str, _: Option<(f64, f64)>) -> Result<f64, Undefined> {
        Ok(0.0)
    }
    fn scenario(&mut self, _: &str) -> f64 {
        0.0
    }
    fn to_compensate(&self, _: &str) -> Result<(), Undefined> {
        Ok(())
    }
}

#[test]
fn a_tie_decides_neither_lt_nor_gt_and_satisfies_le_ge_and_eq() {
    use ClaimOutcome::{Fails, Holds, Tie};
    let eval = |text: &str, gap: f64| {
        parse(text)
            .unwrap()
            .evaluate(&mut Pair(gap), Tolerance::DEFAULT)
    };
    // 0.1 * 3.0 is 0.30000000000000004: exactly, `a > b` would hold.
    assert!(std::hint::black_box(0.1) * 3.0 > 0.3);
    for (text, tied) in [
        ("a.att_mm > b.att_mm", Tie),
        ("a.att_mm < b.att_mm", Tie),
        ("a.att_mm >= b.att_mm", Holds),
        ("a.att_mm <= b.att_mm", Holds),
        ("a.att_mm = b.att_mm", Holds),
        ("a.att_mm > b.att_mm > -1", Tie),
        ("a.att_mm > b.att_mm and a.att_mm < 0", Fails),
        ("a.att_mm > b.att_mm > 1", Fails),
    ] {
        assert_eq!(eval(text, 0.0), tied, "{text}, tied");
    }
    // 1e-12 apart, tied; just beyond the tolerance (1e-6), decided.
    assert_eq!(eval("a.att_mm > b.att_mm", 1e-12), Tie);
    assert_eq!(eval("a.att_mm > b.att_mm", 1.01e-6), Holds);
    assert_eq!(eval("a.att_mm < b.att_mm", 1.01e-6), Fails);
    assert_eq!(eval("a.att_mm = b.att_mm", 1.01e-6), Fails);
    assert_eq!(eval("a.att_mm < b.att_mm", -1.01e-6), Holds);
    // Exact comparison lets the round-off decide.
    let exact = parse("a.att_mm > b.att_mm")
        .unwrap()
        .evaluate(&mut Pair(0.0), Tolerance::EXACT);
    assert_eq!(exact, Holds);
}

#[test]
fn max_and_min_read_the_highest_and_lowest_signed_value() {
    let e =
        parse("max(acld.att_mm) > max(healthy.att_mm[0, 60]) and min(acld.att_mm) < 0").unwrap();
    let terms: Vec<&Term> = e.terms().map(|t| &t.term).collect();
    let extreme = |t: &Term| match t {
        Term::Peak { extreme, .. } => Some(*extreme),
        _ => None,
    };
    assert_eq!(extreme(terms[0]), Some(Extreme::Highest));
    assert_eq!(extreme(terms[1]), Some(Extreme::Highest));
    assert_eq!(
        terms[1],
        &Term::Peak {
            condition: "healthy".into(),
            output: "att_mm".into(),
            window: Some((0.0, 60.0)),
            extreme: Extreme::Highest,
        }
    );
    assert_eq!(extreme(terms[2]), Some(Extreme::Lowest));
    assert_eq!(e.comparisons[0].terms[1].offset, 19);
    // What max(…) cannot take, and an unclosed one, are located.
    for (claim, offset, says) in [
        ("max(comp100.unreachable) = 0", 4, "not a count"),
        ("max(scenario.plateau.slope-deg) > 1", 4, "not a count"),
        ("max(min(a.att_mm)) > 1", 4, "another max(…) or min(…)"),
        ("max(a.att_mm)[0, 50] > 1", 13, "inside the parentheses"),
        ("max(a.att_mm > 1", 13, "expected `)`"),
        ("max(1) > 1", 4, "expected CONDITION.OUTPUT"),
    ] {
        let e = parse(claim).unwrap_err();
        assert_eq!(e.offset, offset, "{claim}: {}", e.message);
        assert!(e.message.contains(says), "{claim}: {}", e.message);
    }
    // `max` without a parenthesis is a condition's name, as before; a space
    // may come before the parenthesis.
    assert!(parse("max.att_mm > 1").is_ok());
    assert_eq!(
        parse("max (a.att_mm) > 1").unwrap().comparisons[0].terms[0].term,
        parse("max(a.att_mm) > 1").unwrap().comparisons[0].terms[0].term
    );
}

#[test]
fn a_margin_is_the_room_a_comparison_has_and_none_within_the_tolerance() {
    let margin = |text: &str| {
        parse(text)
            .unwrap()
            .evaluate_with_margin(&mut Known, Tolerance::DEFAULT)
    };
    // a = 2, b = 1 (`Known`): a > b by half of a.
    assert_eq!(
        margin("a.att_mm > b.att_mm"),
        (ClaimOutcome::Holds, Some(0.5))
    );
    assert_eq!(
        margin("a.att_mm < b.att_mm"),
        (ClaimOutcome::Fails, Some(-0.5))
    );
    // The least of a claim's comparisons.
    let (outcome, least) = margin("a.att_mm > b.att_mm and a.att_mm > 1.9");
    assert_eq!(outcome, ClaimOutcome::Holds);
    assert!(
        (least.unwrap() - 0.05).abs() < 1e-12,
        "{least:?}: (2 − 1.9) / 2"
    );
    // Tied within the tolerance: no margin either way.
    assert_eq!(
        margin("a.att_mm = 2.0000000001"),
        (ClaimOutcome::Holds, Some(0.0))
    );
    assert_eq!(margin("0.0000005 <= 0"), (ClaimOutcome::Holds, Some(0.0)));
    assert_eq!(
        margin("a.att_mm > 2.0000000001"),
        (ClaimOutcome::Tie, Some(0.0))
    );
    // An `=` between values told apart fails by their difference.
    assert_eq!(
        margin("a.att_mm = b.att_mm"),
        (ClaimOutcome::Fails, Some(-0.5))
    );
    // Undefined: no margin.
    assert_eq!(margin("c.att_mm > 1").1, None);
}
