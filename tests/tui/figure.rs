//! `w`: the plot on screen written as a figure, its SVG and its PNG, under
//! a name asked (a default free as both), with the edits in its curves'
//! names and its provenance, the compared knee's curves beside, the
//! trade-off's sweep while it shows, and the ligament plot's forces.

use super::*;
use kneesim::figure::{read_metadata, read_png};

/// `w` and Enter on the name offered: the SVG's text (the PNG checked
/// beside it).
fn figure(app: &mut App, dir: &std::path::Path) -> (String, String) {
    assert!(!write_file(app, Action::WriteFigure, dir));
    let said = app.message().unwrap_or_default().to_string();
    let svg_name = said
        .split_whitespace()
        .find(|w| w.ends_with(".svg"))
        .unwrap_or_else(|| panic!("no figure written: {said}"));
    let svg = std::fs::read_to_string(dir.join(svg_name)).unwrap();
    let png = std::fs::read(dir.join(svg_name).with_extension("png")).unwrap();
    let (text, pixels, width, _) = read_png(&png).unwrap();
    assert_eq!(width, 1000);
    // A curve drawn, in one of the conditions' colours.
    let colours: [[u8; 3]; 4] = [[0, 114, 178], [213, 94, 0], [0, 158, 115], [204, 121, 167]];
    assert!(
        pixels
            .chunks(4)
            .any(|p| colours.iter().any(|c| p[..3] == *c))
    );
    assert_eq!(text.as_deref(), read_metadata(&svg).as_deref());
    (svg, said)
}

#[test]
fn w_writes_the_plot_with_its_edits_as_svg_and_png() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app().with_focus(Focus::Controls);
    a.select_control(Control::Compensation);
    keys(&mut a, "<Right>");
    let (svg, said) = figure(&mut a, dir.path());
    assert!(
        said.contains("figure written to") && said.contains("kneesim-att.svg and"),
        "{said}"
    );
    assert!(said.contains("kneesim-att.png"), "{said}");
    // The edited condition is named for what it is now, as files name it.
    for word in [
        "healthy",
        "acld",
        "comp55",
        "comp100",
        "anterior tibial translation (mm)",
    ] {
        assert!(svg.contains(&format!("\n{word}\n")), "{word}");
    }
    let meta: serde_json::Value = serde_json::from_str(&read_metadata(&svg).unwrap()).unwrap();
    assert!(
        meta["edits"].to_string().contains("compensate.fraction"),
        "{}",
        meta["edits"]
    );
    assert!(
        meta["command"]
            .as_str()
            .unwrap()
            .contains("(the interface)")
    );
    // The next name offered is free as an SVG and as a PNG.
    std::fs::write(dir.path().join("kneesim-att-2.png"), "mine").unwrap();
    press(&mut a, Action::WriteFigure, Some(dir.path()));
    assert_eq!(a.prompt().unwrap().text, "kneesim-att-3.svg");
    // A name whose PNG exists is refused, the line kept open.
    for c in "kneesim-att-2".chars() {
        press(&mut a, Action::Type(c), Some(dir.path()));
    }
    press(&mut a, Action::Choose, Some(dir.path()));
    assert!(a.prompt().is_some());
    assert!(
        a.message().unwrap().contains("kneesim-att-2.png exists"),
        "{:?}",
        a.message()
    );
    press(&mut a, Action::Escape, Some(dir.path()));
    assert_eq!(
        std::fs::read_to_string(dir.path().join("kneesim-att-2.png")).unwrap(),
        "mine"
    );
}

#[test]
fn a_compared_knee_and_the_hidden_conditions_are_as_shown() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app().with_comparison(Scenario::open("paper-gastrocnemius").unwrap());
    // The plot shows the compared knee's curve of the selected condition
    // only (b shows every one).
    let (svg, _) = figure(&mut a, dir.path());
    assert!(svg.contains("\nhealthy (paper-gastrocnemius)\n"));
    assert!(!svg.contains("\nacld (paper-gastrocnemius)\n"));
    keys(&mut a, "b");
    let (svg, _) = figure(&mut a, dir.path());
    assert!(svg.contains("\nacld (paper-gastrocnemius)\n"));
    let meta = read_metadata(&svg).unwrap();
    assert!(meta.contains("compared scenario"), "{meta}");
    // An edited condition drawn with its original: each named as it is
    // (the edited knee's comp55, the compared knee's own comp50).
    let mut e = app()
        .with_comparison(Scenario::open("paper").unwrap())
        .with_focus(Focus::Controls);
    e.select_control(Control::Compensation);
    keys(&mut e, "<Right>");
    keys(&mut e, "<Tab>b");
    let (svg, _) = figure(&mut e, dir.path());
    assert!(svg.contains("\ncomp55 (paper)\n"), "the edited one");
    assert!(
        svg.contains("\ncomp50 (paper)\n"),
        "its original, by its own name"
    );
    // A condition hidden from the plot is not in the figure.
    let mut b = app();
    keys(&mut b, "2c");
    let shown = b.shown_conditions();
    assert_eq!(shown.len(), 3, "acld hidden");
    let (svg, _) = figure(&mut b, dir.path());
    for (i, c) in b.scenario().conditions.iter().enumerate() {
        assert_eq!(
            svg.contains(&format!("\n{}\n", c.name)),
            shown.contains(&i),
            "{}",
            c.name
        );
    }
}

#[test]
fn the_trade_off_and_the_ligaments_are_figures_too() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app();
    keys(&mut a, "t");
    let (svg, said) = figure(&mut a, dir.path());
    assert!(said.contains("kneesim-tradeoff-att.svg"), "{said}");
    assert!(svg.contains("peak hamstring activation (MIF)"));
    assert!(
        svg.contains("compensation of comp50"),
        "the selected compensated condition"
    );
    // In comp50's colour, as it is in the cycle's figures (bluish green).
    assert!(svg.contains("#009E73"), "comp50's colour");
    let mut b = app().with_plot(PlotKind::Ligaments);
    let (svg, _) = figure(&mut b, dir.path());
    assert!(svg.contains("ligament AP force of healthy (N)"));
    assert!(svg.contains("\naACL AP\n"));
    // Compared, fourteen curves: the figure is drawn taller for its legend
    // rather than refused.
    let mut c = app()
        .with_plot(PlotKind::Ligaments)
        .with_comparison(Scenario::open("paper-gastrocnemius").unwrap());
    let (svg, _) = figure(&mut c, dir.path());
    assert!(svg.contains("\naACL AP (paper-gastrocnemius)\n"), "{svg}");
    assert!(
        !svg.contains("height=\"340\""),
        "taller than the journal figure"
    );
}
