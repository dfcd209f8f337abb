//! `kneesim plot`: figures for papers (SVG) and slides (PNG). The SVG's text
//! is pinned in a snapshot; the PNG is rasterised with the embedded font and
//! read back (not blank, each condition's colour where its curve is, the
//! provenance in its text chunk); no curve of any built-in scenario's figure
//! joins samples across one that did not solve; bad input is refused with
//! exit 2 and leaves no file.

mod common;

use std::path::Path;

use common::{kneesim, stderr};
use kneesim::figure::{self, read_metadata, read_png};
use kneesim::scenario::{BUILTINS, Scenario};
use kneesim::solver::Status;

/// `kneesim plot ARGS --out DIR/NAME`, checked to succeed; the file's bytes.
fn plot(dir: &Path, name: &str, args: &[&str]) -> Vec<u8> {
    let out = dir.join(name);
    let mut all: Vec<&str> = vec!["plot"];
    all.extend_from_slice(args);
    let path = out.to_str().unwrap();
    all.extend(["--out", path]);
    let o = kneesim(&all);
    assert!(o.status.success(), "{}", stderr(&o));
    std::fs::read(&out).unwrap()
}

#[test]
fn the_svg_is_stable_text_with_its_provenance() {
    let dir = tempfile::tempdir().unwrap();
    let args = ["--condition", "healthy", "--condition", "acld"];
    let svg = String::from_utf8(plot(dir.path(), "att.svg", &args)).unwrap();
    // The same command gives the same bytes.
    let forced = ["--condition", "healthy", "--condition", "acld", "--force"];
    let again = String::from_utf8(plot(dir.path(), "att.svg", &forced)).unwrap();
    let body = |s: &str| s.split("</metadata>").nth(1).unwrap().to_string();
    assert_eq!(body(&svg), body(&again));
    let meta: serde_json::Value = serde_json::from_str(&read_metadata(&svg).unwrap()).unwrap();
    assert_eq!(meta["scenario_name"], "paper");
    assert!(
        meta["command"]
            .as_str()
            .unwrap()
            .starts_with("kneesim plot")
    );
    assert!(svg.contains("font-family=\"Noto Sans, sans-serif\""));
    for word in [
        "anterior tibial translation (mm)",
        "gait cycle (%)",
        "healthy",
        "acld",
    ] {
        assert!(svg.contains(word), "{word}");
    }
    insta::with_settings!({ snapshot_path => "../snapshots", prepend_module_to_snapshot => false }, {
        insta::assert_snapshot!("figure-att-healthy-acld-svg", body(&svg));
    });
}

/// Where a pixel of this colour is (a curve's colour, straight RGB).
fn has_colour(pixels: &[u8], rgb: [u8; 3]) -> usize {
    pixels
        .chunks(4)
        .filter(|p| p[3] == 255 && (0..3).all(|i| p[i].abs_diff(rgb[i]) <= 3))
        .count()
}

#[test]
fn the_png_is_drawn_with_every_condition_and_its_provenance() {
    let dir = tempfile::tempdir().unwrap();
    let png = plot(dir.path(), "att.png", &[]);
    let (text, pixels, width, height) = read_png(&png).unwrap();
    assert_eq!((width, height), (1000, 680), "500×340 at scale 2");
    let meta: serde_json::Value = serde_json::from_str(&text.unwrap()).unwrap();
    assert_eq!(
        meta["gait"]["source"],
        "scenarios/gait/winter-normal.csv (built in)"
    );
    // Not blank: most of it white ground, and ink besides.
    let white = has_colour(&pixels, [255, 255, 255]);
    assert!(white > pixels.len() / 4 / 3, "{white}");
    // Each condition's colour where its curve is (Okabe–Ito: blue,
    // vermillion, bluish green, reddish purple).
    for (name, rgb) in [
        ("healthy", [0, 114, 178]),
        ("acld", [213, 94, 0]),
        ("comp50", [0, 158, 115]),
        ("comp100", [204, 121, 167]),
    ] {
        assert!(has_colour(&pixels, rgb) > 200, "{name}'s colour is missing");
    }
    // Drawn again, the same pixels (the provenance differs only by the
    // command, which says --force); a dark slide differs.
    let again = plot(dir.path(), "att.png", &["--force"]);
    let (_, again_pixels, ..) = read_png(&again).unwrap();
    assert!(again_pixels == pixels, "the pixels differ from run to run");
    let dark = plot(dir.path(), "dark.png", &["--style", "dark"]);
    let (_, dark_pixels, ..) = read_png(&dark).unwrap();
    assert!(has_colour(&dark_pixels, [255, 255, 255]) < white / 10);
}

/// A `…_bw` column is drawn in body weights, --unit bw or not.
#[test]
fn a_body_weight_column_is_in_body_weights() {
    let dir = tempfile::tempdir().unwrap();
    let body = |s: Vec<u8>| {
        let s = String::from_utf8(s).unwrap();
        s.split("</metadata>").nth(1).unwrap().to_string()
    };
    let bw = body(plot(dir.path(), "a.svg", &["--output", "tf_contact_bw"]));
    let unit = body(plot(
        dir.path(),
        "b.svg",
        &["--output", "tf_contact_n", "--unit", "bw"],
    ));
    assert_eq!(bw, unit);
    assert!(bw.contains("tibiofemoral contact force (BW)"));
}

/// No figure of any built-in scenario draws a curve through a sample that
/// did not solve: every piece of every curve runs over consecutive solved
/// samples.
#[test]
fn no_curve_runs_through_an_unsolved_sample() {
    let keys = [
        "att_mm",
        "hamstring_activation",
        "tf_contact_n",
        "pf_contact_n",
    ];
    for b in BUILTINS {
        let scenario = Scenario::from_builtin(b);
        let study = scenario.run_study();
        let all: Vec<usize> = (0..scenario.conditions.len()).collect();
        for key in keys {
            let output = kneesim::outputs::find(key).unwrap();
            let f = figure::cycle(&scenario, &study, output, &all, None);
            for curve in &f.curves {
                for run in curve.runs() {
                    let at: Vec<usize> = run
                        .iter()
                        .map(|(p, _)| curve.pct.iter().position(|q| q == p).unwrap())
                        .collect();
                    assert!(at.windows(2).all(|w| w[1] == w[0] + 1), "{}", b.name);
                    assert!(at.iter().all(|&k| curve.status[k] == Status::Solved));
                }
            }
        }
    }
}

#[test]
fn bad_input_is_refused_and_leaves_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = |name: &str| dir.path().join(name).to_str().unwrap().to_string();
    let refused = |args: &[&str], says: &str| {
        let mut all = vec!["plot"];
        all.extend_from_slice(args);
        let o = kneesim(&all);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(says), "{args:?}: {}", stderr(&o));
    };
    let svg = out("x.svg");
    refused(
        &["--output", "nothing", "--out", &svg],
        "--output \"nothing\": no such output",
    );
    refused(
        &["--size", "0x340", "--out", &svg],
        "expected a width and height",
    );
    refused(&["--condition", "comp75", "--out", &svg], "comp75");
    refused(&["--out", &out("x.txt")], "name a .svg file");
    refused(&["--out", "/no/such/folder/x.svg"], "/no/such/folder");
    refused(
        &["--size", "100x100", "--font-size", "100", "--out", &svg],
        "too small for its text",
    );
    let png = out("x.png");
    refused(
        &["--size", "10000x10000", "--scale", "8", "--out", &png],
        "at most 64 million",
    );
    refused(
        &[
            "--output",
            "att_target_mm",
            "--condition",
            "acld",
            "--out",
            &svg,
        ],
        "nothing to draw",
    );
    // Nothing was left behind.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    // An existing file is kept unless --force.
    std::fs::write(&svg, "mine").unwrap();
    refused(&["--out", &svg], "exists");
    assert_eq!(std::fs::read_to_string(&svg).unwrap(), "mine");
    let o = kneesim(&["plot", "--out", &svg, "--force"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// The figures shown in docs/figures.md are what the commands it names
/// draw: each is drawn again and its pixels compared.
#[test]
fn the_guide_shows_the_figures_its_commands_draw() {
    let dir = tempfile::tempdir().unwrap();
    let page = std::fs::read_to_string("docs/figures.md").unwrap();
    for (file, args) in [
        ("att-paper.png", vec![]),
        (
            "tf-compare.png",
            vec![
                "--output",
                "tf_contact_n",
                "--compare",
                "paper-gastrocnemius",
                "--condition",
                "healthy",
                "--condition",
                "comp100",
            ],
        ),
    ] {
        assert!(
            page.contains(&format!("figures/{file}")),
            "{file} not shown"
        );
        let shown = std::fs::read(Path::new("docs/figures").join(file)).unwrap();
        let drawn = plot(dir.path(), file, &args);
        let (meta, shown_pixels, ..) = read_png(&shown).unwrap();
        let (_, drawn_pixels, ..) = read_png(&drawn).unwrap();
        assert!(
            shown_pixels == drawn_pixels,
            "docs/figures/{file} is not what its command draws now: run `kneesim plot {} --out docs/figures/{file} --force`",
            args.join(" ")
        );
        let meta: serde_json::Value = serde_json::from_str(&meta.unwrap()).unwrap();
        assert!(meta["command"].as_str().unwrap().contains(file));
    }
}
