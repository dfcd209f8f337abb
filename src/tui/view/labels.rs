//! The one rule by which a title, a header or a legend entry shortens: its
//! forms, longest first (the full label, the output catalogue's short label,
//! an abbreviation), and the first that fits is shown whole. A label is
//! never cut in the middle of a word; every caller's last form fits the
//! smallest frame.

use crate::outputs::Output;

/// Characters of a text as the terminal shows them (one cell each here).
pub fn width(text: &str) -> usize {
    text.chars().count()
}

/// The first of `forms` (longest first) that fits in `room` columns, else
/// the last (the shortest).
pub fn fit<S: AsRef<str>>(forms: &[S], room: usize) -> String {
    forms
        .iter()
        .find(|f| width(f.as_ref()) <= room)
        .or(forms.last())
        .map_or(String::new(), |f| f.as_ref().to_string())
}

/// An output's forms: `anterior tibial translation (mm)`, `ATT (mm)`, `ATT`.
pub fn output(o: &Output) -> [String; 3] {
    [o.label_with_unit(), o.short_with_unit(), o.short.clone()]
}

/// A condition's forms: `▲ comp100 [50%]`, then its glyph alone (the plot's
/// legend names every glyph).
pub fn condition(glyph: char, label: &str) -> [String; 2] {
    [format!("{glyph} {label}"), glyph.to_string()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_form_that_fits_whole() {
        let forms = ["anterior tibial translation (mm)", "ATT (mm)", "ATT"];
        assert_eq!(fit(&forms, 40), forms[0]);
        assert_eq!(fit(&forms, 10), "ATT (mm)");
        assert_eq!(fit(&forms, 5), "ATT");
        // Nothing fits: the shortest, whole, never a cut word.
        assert_eq!(fit(&forms, 2), "ATT");
    }
}
