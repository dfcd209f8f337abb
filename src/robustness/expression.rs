//! The claim language (docs/model.md §11.2): a claim is one or more
//! comparisons joined by `and`, each a chain of terms and operators.
//!
//! ```text
//! claim      = comparison { "and" comparison }
//! comparison = term op term { op term }          a < b < c is a < b and b < c
//! op         = "<" | "<=" | ">" | ">=" | "="
//! term       = NUMBER
//!            | CONDITION "." OUTPUT [ window ]   the peak of OUTPUT over CONDITION's solved samples
//!            | ( "max" | "min" ) "(" CONDITION "." OUTPUT [ window ] ")"
//!                                                its highest or lowest signed value there
//!            | CONDITION ".unreachable" [ window ]   how many of its samples are unreachable
//!            | "scenario." PATH                  a number of the knee's scenario, by dotted path
//! window     = "[" START "," END "]"             % of cycle, inclusive
//! ```
//!
//! A peak is the largest magnitude, sign kept, as in `kneesim study`; OUTPUT
//! is a column of `kneesim solve`. Comparisons are made within a
//! [`Tolerance`]: two values closer than it are *tied*, which satisfies `<=`,
//! `>=` and `=` but neither `<` nor `>`, and a claim that a tie decides is
//! its own outcome ([`ClaimOutcome::Tie`]). A claim is *defined* for a knee
//! when every term is: a peak where a solved sample (in the window) has the
//! output, an unreachable count where a sample (in the window) has a
//! compensation target, and a term of a compensated condition only where
//! that condition has something to compensate (its excess ATT reaches the
//! claims' threshold). Otherwise it is undefined, for the first undefined
//! term's reason.

use serde::{Deserialize, Serialize};

use crate::outputs::{self, Output};

/// Why a claim is undefined for a knee.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Undefined {
    /// A compared condition has no solved sample (in the window), and some of
    /// its samples there are infeasible.
    Infeasible,
    /// A compared condition has no solved sample (in the window): they are
    /// all unreachable.
    Unreachable,
    /// An unreachable count of a condition with no compensation target (in
    /// the window).
    NoTarget,
    /// No solved sample (in the window) has the output.
    NoValue,
    /// A compensated condition whose deficient knee's ATT exceeds the
    /// healthy one's, in its window, by less than the claims' threshold
    /// (`min-excess-att-mm`): there is too little to compensate.
    LittleExcess,
}

impl Undefined {
    pub const ALL: [Undefined; 5] = [
        Self::Infeasible,
        Self::Unreachable,
        Self::NoTarget,
        Self::NoValue,
        Self::LittleExcess,
    ];

    /// What a report says.
    pub fn describe(self) -> &'static str {
        match self {
            Self::Infeasible => "infeasible samples",
            Self::Unreachable => "unreachable targets",
            Self::NoTarget => "no compensation target",
            Self::NoValue => "output undefined",
            Self::LittleExcess => "too little excess ATT",
        }
    }
}

/// How a claim fares on one knee.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ClaimOutcome {
    Holds,
    Fails,
    /// Neither holds nor fails: a `<` or `>` between values tied within the
    /// tolerance decides it (no comparison of the claim fails outright).
    Tie,
    Undefined(Undefined),
}

impl ClaimOutcome {
    pub fn describe(self) -> String {
        match self {
            Self::Holds => "holds".to_string(),
            Self::Fails => "fails".to_string(),
            Self::Tie => "tie".to_string(),
            Self::Undefined(why) => format!("undefined ({})", why.describe()),
        }
    }
}

/// One term of a comparison.
#[derive(Debug, Clone, PartialEq)]
pub enum Term {
    Number(f64),
    /// The peak of an output (a catalogue key) over a condition's solved
    /// samples, in a window of the cycle where one is given: the value of
    /// largest magnitude (sign kept), or the highest or lowest signed value
    /// (`max(…)`, `min(…)`).
    Peak {
        condition: String,
        output: String,
        window: Option<(f64, f64)>,
        extreme: Extreme,
    },
    /// How many of a condition's samples (in the window) are unreachable.
    Unreachable {
        condition: String,
        window: Option<(f64, f64)>,
    },
    /// A number of the knee's scenario, by its dotted path.
    Scenario(String),
}

impl Term {
    /// The condition it names, if any.
    pub fn condition(&self) -> Option<&str> {
        match self {
            Self::Peak { condition, .. } | Self::Unreachable { condition, .. } => Some(condition),
            Self::Number(_) | Self::Scenario(_) => None,
        }
    }
}

/// Which value of an output over the samples a peak term reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Extreme {
    /// `CONDITION.OUTPUT`: the value of largest magnitude, its sign kept, as
    /// `kneesim study` reports a peak (the most posterior ATT where it is
    /// larger than the most anterior).
    #[default]
    Magnitude,
    /// `max(CONDITION.OUTPUT)`: the highest signed value (the most anterior
    /// ATT).
    Highest,
    /// `min(CONDITION.OUTPUT)`: the lowest signed value.
    Lowest,
}

/// A term and the byte offset in the claim's text where it starts.
#[derive(Debug, Clone, PartialEq)]
pub struct Located {
    pub term: Term,
    pub offset: usize,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Op {
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
}

/// How far apart two compared values may be and still be the same value:
/// `a` and `b` are tied when |a − b| ≤ max(absolute, relative · max(|a|, |b|)).
/// `absolute` is in the unit of the values compared (mm, N, MIF or a count).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Tolerance {
    pub relative: f64,
    pub absolute: f64,
}

impl Tolerance {
    /// Exact comparison: only equal values are tied.
    pub const EXACT: Tolerance = Tolerance {
        relative: 0.0,
        absolute: 0.0,
    };

    /// The default where a claims file sets none: 1e-6, relative and absolute.
    /// The solver places every pose to 1e-11 mm (`solver::patella::S_TOLERANCE`),
    /// and one knee's peak solved along two paths (the healthy and the
    /// ACL-deficient knee where the ACL is slack, a compensated condition
    /// where it keeps the normal activation) differs by up to about 1e-10 of
    /// its value in the sampled knees (docs/model.md §11.2); 1e-6 leaves that
    /// four orders of magnitude and is still far below anything measured (a
    /// micrometre, a micronewton).
    pub const DEFAULT: Tolerance = Tolerance {
        relative: 1e-6,
        absolute: 1e-6,
    };

    /// Whether `a` and `b` are the same value within the tolerance.
    pub fn tied(self, a: f64, b: f64) -> bool {
        (a - b).abs() <= self.absolute.max(self.relative * a.abs().max(b.abs()))
    }
}

impl Default for Tolerance {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// One comparison's verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Verdict {
    Holds,
    Fails,
    /// A `<` or `>` between tied values.
    Tie,
}

impl Op {
    fn compare(self, a: f64, b: f64, tolerance: Tolerance) -> Verdict {
        let tied = tolerance.tied(a, b);
        let holds = match self {
            Self::Lt | Self::Gt if tied => return Verdict::Tie,
            Self::Le | Self::Ge | Self::Eq if tied => true,
            Self::Lt | Self::Le => a < b,
            Self::Gt | Self::Ge => a > b,
            Self::Eq => false,
        };
        if holds {
            Verdict::Holds
        } else {
            Verdict::Fails
        }
    }
}

impl Op {
    /// How far `a op b` is from changing: the difference that holds,
    /// relative to the larger magnitude; 0 where the two are tied within
    /// `tolerance` (so an `=` that holds, or a tie, has no margin) or both
    /// are 0. An `=` between values told apart has a negative margin.
    fn margin(self, a: f64, b: f64, tolerance: Tolerance) -> f64 {
        if tolerance.tied(a, b) {
            return 0.0;
        }
        let gap = match self {
            Self::Gt | Self::Ge => a - b,
            Self::Lt | Self::Le => b - a,
            Self::Eq => -(a - b).abs(),
        };
        let scale = a.abs().max(b.abs());
        if scale == 0.0 { 0.0 } else { gap / scale }
    }
}

/// A chain `t0 op0 t1 op1 t2 …`.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    pub terms: Vec<Located>,
    pub ops: Vec<Op>,
}

/// A parsed claim: comparisons that must all hold.
#[derive(Debug, Clone, PartialEq)]
pub struct Expression {
    pub comparisons: Vec<Comparison>,
}

/// A claim's text that does not parse: where, and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseError {
    pub offset: usize,
    pub message: String,
}

/// What a claim's terms are evaluated against: one knee's study.
pub trait Facts {
    fn peak(
        &self,
        condition: &str,
        output: &Output,
        window: Option<(f64, f64)>,
        extreme: Extreme,
    ) -> Result<f64, Undefined>;
    fn unreachable(&self, condition: &str, window: Option<(f64, f64)>) -> Result<f64, Undefined>;
    /// A number of the scenario (its path was checked against the scenario).
    fn scenario(&mut self, path: &str) -> f64;
    /// Whether a condition the claim names can be compared: an uncompensated
    /// one always, a compensated one where it has enough to compensate
    /// (otherwise [`Undefined::LittleExcess`]).
    fn to_compensate(&self, condition: &str) -> Result<(), Undefined>;
}

impl Expression {
    /// Every term, in the order written.
    pub fn terms(&self) -> impl Iterator<Item = &Located> {
        self.comparisons.iter().flat_map(|c| &c.terms)
    }

    /// Holds where every comparison does and fails where one does (within
    /// `tolerance`); a tie where none fails and a tie between `<` or `>`
    /// decides; undefined where a term is, for the first undefined term's
    /// reason.
    pub fn evaluate(&self, facts: &mut dyn Facts, tolerance: Tolerance) -> ClaimOutcome {
        self.evaluate_with_margin(facts, tolerance).0
    }

    /// [`Expression::evaluate`], with the claim's margin where it is defined:
    /// the smallest over its comparisons of the difference that holds
    /// (`a − b` for `>` and `>=`, `b − a` for `<` and `<=`, `−|a − b|` for
    /// `=`) relative to the larger magnitude of the two, 0 where the two are
    /// tied within the tolerance: how far the claim is from changing its
    /// outcome, as a fraction.
    pub fn evaluate_with_margin(
        &self,
        facts: &mut dyn Facts,
        tolerance: Tolerance,
    ) -> (ClaimOutcome, Option<f64>) {
        let mut verdicts = Vec::new();
        let mut margin = f64::INFINITY;
        for c in &self.comparisons {
            let mut values = Vec::with_capacity(c.terms.len());
            for t in &c.terms {
                if let Some(condition) = t.term.condition()
                    && let Err(why) = facts.to_compensate(condition)
                {
                    return (ClaimOutcome::Undefined(why), None);
                }
                let value = match &t.term {
                    Term::Number(v) => Ok(*v),
                    Term::Peak {
                        condition,
                        output,
                        window,
                        extreme,
                    } => {
                        let output = outputs::find(output).expect("checked when parsed");
                        facts.peak(condition, output, *window, *extreme)
                    }
                    Term::Unreachable { condition, window } => {
                        facts.unreachable(condition, *window)
                    }
                    Term::Scenario(path) => Ok(facts.scenario(path)),
                };
                match value {
                    Ok(v) => values.push(v),
                    Err(why) => return (ClaimOutcome::Undefined(why), None),
                }
            }
            for (op, pair) in c.ops.iter().zip(values.windows(2)) {
                margin = margin.min(op.margin(pair[0], pair[1], tolerance));
            }
            verdicts.extend(
                c.ops
                    .iter()
                    .zip(values.windows(2))
                    .map(|(op, pair)| op.compare(pair[0], pair[1], tolerance)),
            );
        }
        let outcome = if verdicts.contains(&Verdict::Fails) {
            ClaimOutcome::Fails
        } else if verdicts.contains(&Verdict::Tie) {
            ClaimOutcome::Tie
        } else {
            ClaimOutcome::Holds
        };
        (outcome, margin.is_finite().then_some(margin))
    }
}

/// Parses a claim's text.
pub fn parse(text: &str) -> Result<Expression, ParseError> {
    let mut p = Parser { text, at: 0 };
    let mut comparisons = vec![p.comparison()?];
    loop {
        p.skip_space();
        if p.at == text.len() {
            return Ok(Expression { comparisons });
        }
        let start = p.at;
        if p.word() == "and" {
            comparisons.push(p.comparison()?);
        } else {
            return Err(p.error_at(start, "expected `and` or the end of the claim"));
        }
    }
}

struct Parser<'t> {
    text: &'t str,
    at: usize,
}

/// Characters of a condition's name, an output's key or a word.
fn name_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_' || c == '-'
}

/// Characters of a dotted path (`condyle.centre-mm[0]`).
fn path_char(c: char) -> bool {
    name_char(c) || matches!(c, '.' | '[' | ']')
}

/// `nan`, `inf` or `infinity`, as a number is never written in a claim.
fn is_not_finite(word: &str) -> bool {
    let word = word.trim_start_matches(['-', '+']).to_ascii_lowercase();
    matches!(word.as_str(), "nan" | "inf" | "infinity")
}

/// The message for `found` where a number was expected.
fn not_a_number(found: &str) -> String {
    if is_not_finite(found) {
        format!("expected a finite number, found {found} (not a number a claim can compare)")
    } else if found.is_empty() {
        "expected a number, found the end of the claim".to_string()
    } else {
        format!("expected a number, found {found:?}")
    }
}

impl Parser<'_> {
    fn rest(&self) -> &str {
        &self.text[self.at..]
    }

    fn peek(&self) -> Option<char> {
        self.rest().chars().next()
    }

    fn skip_space(&mut self) {
        let rest = self.rest();
        self.at += rest.len() - rest.trim_start().len();
    }

    fn error_at(&self, offset: usize, message: impl Into<String>) -> ParseError {
        ParseError {
            offset,
            message: message.into(),
        }
    }

    fn error(&self, message: impl Into<String>) -> ParseError {
        self.error_at(self.at, message)
    }

    /// The longest run of characters that `accept` takes.
    fn take(&mut self, accept: impl Fn(char) -> bool) -> &str {
        let rest = &self.text[self.at..];
        let len = rest.find(|c: char| !accept(c)).unwrap_or(rest.len());
        self.at += len;
        &rest[..len]
    }

    fn word(&mut self) -> &str {
        self.take(name_char)
    }

    fn eat(&mut self, c: char) -> bool {
        self.skip_space();
        if self.peek() == Some(c) {
            self.at += c.len_utf8();
            true
        } else {
            false
        }
    }

    fn comparison(&mut self) -> Result<Comparison, ParseError> {
        let mut terms = vec![self.term()?];
        let mut ops = Vec::new();
        while let Some(op) = self.op() {
            ops.push(op);
            terms.push(self.term()?);
        }
        if ops.is_empty() {
            self.skip_space();
            return Err(self.error("expected a comparison: <, <=, >, >= or ="));
        }
        Ok(Comparison { terms, ops })
    }

    fn op(&mut self) -> Option<Op> {
        self.skip_space();
        let rest = self.rest();
        let (op, len) = if rest.starts_with("<=") {
            (Op::Le, 2)
        } else if rest.starts_with(">=") {
            (Op::Ge, 2)
        } else if rest.starts_with("==") {
            (Op::Eq, 2)
        } else if rest.starts_with('<') {
            (Op::Lt, 1)
        } else if rest.starts_with('>') {
            (Op::Gt, 1)
        } else if rest.starts_with('=') {
            (Op::Eq, 1)
        } else {
            return None;
        };
        self.at += len;
        Some(op)
    }

    fn number(&mut self) -> Result<f64, ParseError> {
        self.skip_space();
        let start = self.at;
        let text = self
            .take(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E'))
            .to_string();
        if text.is_empty() {
            let found = match self.rest().split(|c: char| !name_char(c)).next() {
                Some(word) if !word.is_empty() => word.to_string(),
                _ => self.peek().map(String::from).unwrap_or_default(),
            };
            return Err(self.error_at(start, not_a_number(&found)));
        }
        let sign = text.trim_start_matches(['-', '+']);
        match text.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            Ok(_) => Err(self.error_at(
                start,
                format!("{text} is too large a number (a claim's numbers lie within ±1.8e308)"),
            )),
            Err(_) if sign.len() == text.len() || !sign.is_empty() => {
                Err(self.error_at(start, format!("expected a number, found {text:?}")))
            }
            Err(_) => {
                // A sign, then what is not a number: say what follows.
                let word = self
                    .rest()
                    .split(|c: char| !name_char(c))
                    .next()
                    .unwrap_or("");
                Err(self.error_at(start, not_a_number(&format!("{text}{word}"))))
            }
        }
    }

    fn term(&mut self) -> Result<Located, ParseError> {
        self.skip_space();
        let offset = self.at;
        let term = match self.peek() {
            Some(c) if c.is_ascii_digit() || matches!(c, '-' | '+' | '.') => {
                Term::Number(self.number()?)
            }
            Some(c) if c.is_ascii_alphabetic() || c == '_' => self.named()?,
            _ => {
                return Err(self.error(
                    "expected a term: a number, CONDITION.OUTPUT, max(CONDITION.OUTPUT), min(CONDITION.OUTPUT), CONDITION.unreachable or scenario.PATH",
                ));
            }
        };
        Ok(Located { term, offset })
    }

    /// `scenario.PATH`, `CONDITION.unreachable[…]`, `CONDITION.OUTPUT[…]`,
    /// or `max(CONDITION.OUTPUT[…])` or `min(…)`.
    fn named(&mut self) -> Result<Term, ParseError> {
        let start = self.at;
        let word = self.word().to_string();
        let after_word = self.at;
        self.skip_space();
        if matches!(word.as_str(), "max" | "min") && self.peek() == Some('(') {
            self.at += 1;
            self.skip_space();
            let inner = self.at;
            let term = match self.peek() {
                Some(c) if c.is_ascii_alphabetic() || c == '_' => self.named()?,
                _ => return Err(self.error(format!("expected CONDITION.OUTPUT inside {word}(…)"))),
            };
            let Term::Peak {
                condition,
                output,
                window,
                extreme: Extreme::Magnitude,
            } = term
            else {
                return Err(self.error_at(
                    inner,
                    format!("{word}(…) takes an output's values, CONDITION.OUTPUT (with a window if any): not a count, a number of the scenario or another max(…) or min(…)"),
                ));
            };
            if !self.eat(')') {
                return Err(self.error(format!("expected `)` to close {word}(")));
            }
            let closed = self.at;
            if self.eat('[') {
                return Err(self.error_at(
                    closed,
                    format!(
                        "a window goes inside the parentheses: {word}(CONDITION.OUTPUT[START, END])"
                    ),
                ));
            }
            self.at = closed;
            let extreme = if word == "max" {
                Extreme::Highest
            } else {
                Extreme::Lowest
            };
            return Ok(Term::Peak {
                condition,
                output,
                window,
                extreme,
            });
        }
        self.at = after_word;
        let condition = word;
        if is_not_finite(&condition) && self.peek() != Some('.') {
            return Err(self.error_at(start, not_a_number(&condition)));
        }
        if self.peek() != Some('.') {
            return Err(self.error(format!(
                "expected `.` after {condition:?}: CONDITION.OUTPUT or scenario.PATH"
            )));
        }
        self.at += 1;
        if condition == "scenario" {
            let start = self.at;
            let path = self.take(path_char).to_string();
            if path.is_empty() {
                return Err(self.error_at(start, "expected a dotted path after `scenario.`"));
            }
            return Ok(Term::Scenario(path));
        }
        let start = self.at;
        let key = self
            .take(|c| c.is_ascii_alphanumeric() || c == '_')
            .to_string();
        let window = self.window()?;
        if key == "unreachable" {
            return Ok(Term::Unreachable { condition, window });
        }
        if outputs::find(&key).is_none() {
            let keys: Vec<&str> = outputs::catalogue()
                .iter()
                .map(|o| o.key.as_str())
                .collect();
            return Err(self.error_at(
                start,
                format!(
                    "unknown output {key:?}: expected `unreachable` or a column of `kneesim solve`, one of {}",
                    keys.join(", ")
                ),
            ));
        }
        Ok(Term::Peak {
            condition,
            output: key,
            window,
            extreme: Extreme::Magnitude,
        })
    }

    /// An optional `[START, END]`.
    fn window(&mut self) -> Result<Option<(f64, f64)>, ParseError> {
        let before = self.at;
        if !self.eat('[') {
            self.at = before;
            return Ok(None);
        }
        let start = before + self.text[before..].find('[').unwrap_or(0);
        let a = self.number()?;
        if !self.eat(',') {
            return Err(self.error("expected `,` between the window's start and end"));
        }
        let b = self.number()?;
        if !self.eat(']') {
            return Err(self.error("expected `]` after the window's end"));
        }
        if !(0.0 <= a && a <= b && b <= 100.0) {
            return Err(self.error_at(
                start,
                format!(
                    "expected a window [start, end] with 0 ≤ start ≤ end ≤ 100, found [{a}, {b}]"
                ),
            ));
        }
        Ok(Some((a, b)))
    }
}

#[cfg(test)]
mod tests;
