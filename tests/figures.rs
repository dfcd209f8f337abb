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

/// Where the SVG draws lines in `stroke` (a curve's colour, `#0072B2`):
/// its polylines, each its vertices in SVG pixels.
fn polylines(svg: &str, stroke: &str) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    for line in svg.split("<polyline").skip(1) {
        let tag = &line[..line.find("/>").unwrap_or(line.len())];
        if !tag.contains(&format!("stroke=\"{stroke}\"")) {
            continue;
        }
        let Some(at) = tag.find("points=\"") else {
            continue;
        };
        let points = &tag[at + 8..];
        let points = &points[..points.find('"').unwrap()];
        out.push(
            points
                .split_whitespace()
                .filter_map(|pair| pair.split_once(','))
                .map(|(x, y)| (x.parse().unwrap(), y.parse().unwrap()))
                .collect(),
        );
    }
    out
}

/// How far a point is from a polyline's nearest segment.
fn distance(p: (f64, f64), line: &[(f64, f64)]) -> f64 {
    let to_segment = |a: (f64, f64), b: (f64, f64)| {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let length = dx * dx + dy * dy;
        let t = if length == 0.0 {
            0.0
        } else {
            (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / length).clamp(0.0, 1.0)
        };
        (p.0 - a.0 - t * dx).hypot(p.1 - a.1 - t * dy)
    };
    match line {
        [only] => to_segment(*only, *only),
        _ => line
            .windows(2)
            .map(|w| to_segment(w[0], w[1]))
            .fold(f64::INFINITY, f64::min),
    }
}

/// The share of a curve's vertices (SVG pixels) at which the PNG, drawn at
/// `scale`, has the curve's colour within two SVG pixels: the colour is
/// where its curve is.
fn colour_on_curve(
    pixels: &[u8],
    width: u32,
    scale: f64,
    points: &[(f64, f64)],
    rgb: [u8; 3],
) -> f64 {
    let height = pixels.len() as i64 / 4 / width as i64;
    let at = |x: i64, y: i64| {
        if x < 0 || y < 0 || x >= width as i64 || y >= height {
            return false;
        }
        let i = ((y * width as i64 + x) * 4) as usize;
        (0..3).all(|c| pixels[i + c].abs_diff(rgb[c]) <= 40)
    };
    let reach = (2.0 * scale) as i64;
    let found = points
        .iter()
        .filter(|(x, y)| {
            let (cx, cy) = ((x * scale) as i64, (y * scale) as i64);
            (-reach..=reach).any(|dx| (-reach..=reach).any(|dy| at(cx + dx, cy + dy)))
        })
        .count();
    found as f64 / points.len().max(1) as f64
}

/// Each condition's colour is where the SVG draws its curve, in the PNG
/// drawn from that SVG: the raster follows the vector, curve by curve.
#[test]
fn each_colour_is_where_its_curve_is() {
    let dir = tempfile::tempdir().unwrap();
    for args in [vec![], vec!["--figure", "4"]] {
        let mut svg_args = args.clone();
        svg_args.push("--force");
        let svg = String::from_utf8(plot(dir.path(), "c.svg", &svg_args)).unwrap();
        let png = plot(dir.path(), "c.png", &svg_args);
        let (_, pixels, width, _) = read_png(&png).unwrap();
        // In the order they are drawn: a curve drawn later covers an
        // earlier one where they meet (in swing, all four).
        let curves = [
            ("#0072B2", [0, 114, 178]),
            ("#D55E00", [213, 94, 0]),
            ("#009E73", [0, 158, 115]),
            ("#CC79A7", [204, 121, 167]),
        ];
        let drawn: Vec<Vec<Vec<(f64, f64)>>> =
            curves.iter().map(|(s, _)| polylines(&svg, s)).collect();
        for (k, (stroke, rgb)) in curves.iter().enumerate() {
            // Its vertices that no later curve's line passes within 5 px of
            // (a mark is about 4 px about its point).
            let clear: Vec<(f64, f64)> = drawn[k]
                .iter()
                .flatten()
                .copied()
                .filter(|p| {
                    drawn[k + 1..]
                        .iter()
                        .flatten()
                        .all(|line| distance(*p, line) > 5.0)
                })
                .collect();
            assert!(
                clear.len() > 10,
                "{args:?}: {stroke} drawn clear of the others"
            );
            let share = colour_on_curve(&pixels, width, 2.0, &clear, *rgb);
            assert!(share > 0.9, "{args:?}: {stroke} at {share:.2} of its curve");
        }
    }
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
/// did not solve: a sample's value is drawn only where it solved, every
/// piece of a curve runs over consecutive drawn samples, and every sample
/// that did not solve has its mark. The published figures' curves too.
#[test]
fn no_curve_runs_through_an_unsolved_sample() {
    let keys = [
        "att_mm",
        "hamstring_activation",
        "tf_contact_n",
        "pf_contact_n",
    ];
    let targets = figure::published::paper_targets();
    for b in BUILTINS {
        let scenario = Scenario::from_builtin(b);
        let study = scenario.run_study();
        let all: Vec<usize> = (0..scenario.conditions.len()).collect();
        // Each figure, with the condition of each of its curves.
        let mut figures: Vec<(figure::Figure, Vec<usize>)> = keys
            .iter()
            .map(|key| {
                let output = kneesim::outputs::find(key).unwrap();
                let f = figure::cycle(&scenario, &study, output, &all, None);
                (f, all.clone())
            })
            .collect();
        for f in &figure::published::FIGURES {
            let series = f.series(&scenario, &[], kneesim::outputs::Units::Newtons);
            let mut drawn = figure::series(&scenario, &study, &series, None);
            drawn.published = figure::published::marks(&targets, &scenario, &series, &drawn.curves);
            figures.push((drawn, series.iter().map(|s| s.condition).collect()));
        }
        for (f, conditions) in &figures {
            for (curve, series) in f.curves.iter().zip(0..) {
                let samples = &study.conditions[conditions[series]].samples;
                for (k, s) in samples.iter().enumerate() {
                    let solved = s.status == Status::Solved;
                    assert!(solved || curve.values[k].is_none(), "{} {series}", b.name);
                    assert_eq!(curve.marks[k].is_none(), solved, "{}", b.name);
                }
                for run in curve.runs() {
                    let at: Vec<usize> = run
                        .iter()
                        .map(|(p, _)| curve.x.iter().position(|q| q == p).unwrap())
                        .collect();
                    assert!(at.windows(2).all(|w| w[1] == w[0] + 1), "{}", b.name);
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
    refused(
        &["--figure", "2", "--out", &svg],
        "--figure \"2\": the published figures are 3 activation",
    );
    refused(
        &[
            "--figure",
            "4",
            "--condition",
            "healthy",
            "--condition",
            "acld",
            "--out",
            &svg,
        ],
        "give one --condition",
    );
    refused(
        &["--trade-off", "acld", "--out", &svg],
        "not a compensated condition",
    );
    refused(
        &["--trade-off", "comp50", "--output", "mcl_n", "--out", &svg],
        "with --trade-off: one of hamstring_activation",
    );
    // ATT is not a cost: asked for by name, it is refused, not replaced.
    refused(
        &["--trade-off", "comp50", "--output", "att_mm", "--out", &svg],
        "--output \"att_mm\" with --trade-off",
    );
    refused(
        &[
            "--tornado",
            "acld.att_mm",
            "--output",
            "pf_contact_n",
            "--out",
            &svg,
        ],
        "cannot be used with",
    );
    refused(
        &["--sweep", "plateau.nothing=0:1:1", "--out", &svg],
        "--sweep \"plateau.nothing=0:1:1\"",
    );
    refused(
        &[
            "--figure",
            "5",
            "--targets",
            &out("missing.toml"),
            "--out",
            &svg,
        ],
        "missing.toml",
    );
    refused(
        &[
            "--tornado",
            "acld.nothing",
            "--samples",
            "10",
            "--out",
            &svg,
        ],
        "not a peak the run follows; one of healthy.att_mm",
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

/// Each of the published study's Figures 3–9, redrawn for `paper`: its
/// curves' colours where they are drawn, the published values' labels in
/// the SVG, the targets it marks named in its provenance.
#[test]
fn the_published_figures_are_redrawn_with_the_published_values() {
    let dir = tempfile::tempdir().unwrap();
    // Each figure's curves' colours, and labels its published values have.
    let okabe = [[0, 114, 178], [213, 94, 0], [0, 158, 115], [204, 121, 167]];
    for (figure, curves, labels) in [
        (
            "3",
            3,
            vec![
                "0 MIF from 8 to 73 %",
                "minimum needed (healthy)",
                "chosen (healthy)",
            ],
        ),
        // The ACL bundles' AP forces are negative in the model: their
        // published magnitudes are drawn on that side.
        (
            "4",
            4,
            vec![
                "-450 N",
                "-240 N",
                "48 N",
                "23 N",
                "medial capsule",
                "ligament force of healthy (N)",
            ],
        ),
        ("5", 4, vec!["12 mm", "anterior tibial translation (mm)"]),
        ("6", 4, vec!["hamstring activation (MIF)"]),
        ("7", 4, vec!["4590 N"]),
        ("8", 4, vec!["1410 N"]),
        ("9", 4, vec!["0.71 MIF"]),
    ] {
        let svg = plot(dir.path(), &format!("{figure}.svg"), &["--figure", figure]);
        let svg = String::from_utf8(svg).unwrap();
        for label in labels {
            assert!(
                svg.contains(&format!("\n{label}\n")),
                "Figure {figure}: no {label:?}"
            );
        }
        if figure != "6" {
            assert!(
                svg.contains("\npublished\n</text>"),
                "Figure {figure}'s legend"
            );
        }
        let meta: serde_json::Value = serde_json::from_str(&read_metadata(&svg).unwrap()).unwrap();
        let inputs = meta["inputs"].to_string();
        assert!(inputs.contains("paper-healthy.toml (built in)"), "{inputs}");
        let png = plot(dir.path(), &format!("{figure}.png"), &["--figure", figure]);
        let (_, pixels, ..) = read_png(&png).unwrap();
        for (k, rgb) in okabe.iter().take(curves).enumerate() {
            assert!(
                has_colour(&pixels, *rgb) > 150,
                "Figure {figure}: curve {k}"
            );
        }
    }
    let svg = String::from_utf8(plot(dir.path(), "5-again.svg", &["--figure", "att"])).unwrap();
    let body = svg.split("</metadata>").nth(1).unwrap().to_string();
    insta::with_settings!({ snapshot_path => "../snapshots", prepend_module_to_snapshot => false }, {
        insta::assert_snapshot!("figure-5-att-svg", body);
    });
}

/// `kneesim plot --scenario FILE ARGS` of a scenario's `text` written in
/// `dir`: the run, and the SVG it wrote (empty where none).
fn plot_scenario(dir: &Path, text: &str, args: &[&str]) -> (std::process::Output, String) {
    let file = dir.join("knee.toml");
    std::fs::write(&file, text).unwrap();
    let out = dir.join("knee.svg");
    let mut all = vec!["plot", "--scenario", file.to_str().unwrap()];
    all.extend_from_slice(args);
    all.extend(["--out", out.to_str().unwrap(), "--force"]);
    let o = kneesim(&all);
    let svg = std::fs::read_to_string(&out).unwrap_or_default();
    (o, svg)
}

/// The published values of a condition the scenario does not have are
/// not marked, and the run says so once, where the targets name it.
#[test]
fn targets_of_a_missing_condition_are_said_and_not_marked() {
    let dir = tempfile::tempdir().unwrap();
    let renamed = Scenario::embedded()
        .text
        .replace("name = \"healthy\"", "name = \"intact\"")
        .replace("healthy = \"healthy\"", "healthy = \"intact\"");
    let (o, svg) = plot_scenario(dir.path(), &renamed, &["--figure", "5"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let said = stderr(&o);
    assert_eq!(said.matches("warning:").count(), 1, "{said}");
    assert!(
        said.contains("paper-healthy.toml (built in):31:13: 11 target(s) of condition healthy"),
        "{said}"
    );
    assert!(said.contains("0 published values marked"), "{said}");
    assert!(!svg.contains("\npublished\n"));
}

/// A saved edit (`comp70`, edited from `comp50`) compared with the file it
/// was made from: its curve drawn with `comp50`'s, as the interface pairs
/// them, and no warning that the second knee lacks it.
#[test]
fn a_saved_edit_is_drawn_with_the_condition_it_was_edited_from() {
    let dir = tempfile::tempdir().unwrap();
    let edited = Scenario::embedded()
        .text
        .replace(
            "name = \"comp50\"\n",
            "name = \"comp70\"\nedited-from = \"comp50\"\n",
        )
        .replace("fraction = 0.5,", "fraction = 0.7,");
    assert!(edited.contains("comp70"));
    let (o, svg) = plot_scenario(
        dir.path(),
        &edited,
        &["--compare", "paper", "--condition", "comp70"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stderr(&o).contains("has no condition"), "{}", stderr(&o));
    assert!(
        svg.contains("\ncomp70 (paper)\n"),
        "the edited knee keeps its scenario's name"
    );
    assert!(
        svg.contains("\ncomp50 (paper)\n"),
        "the original, paired with it"
    );
}

/// The trade-off and a sweep as figures: drawn, their axes titled, each
/// point of few marked, and a compared knee's trade-off beside.
#[test]
fn the_trade_off_and_a_sweep_are_figures() {
    let dir = tempfile::tempdir().unwrap();
    let svg = plot(
        dir.path(),
        "t.svg",
        &[
            "--trade-off",
            "comp100",
            "--output",
            "tf_contact_n",
            "--compare",
            "paper-gastrocnemius",
        ],
    );
    let svg = String::from_utf8(svg).unwrap();
    for word in [
        "compensation of comp100 (% of the extra ATT)",
        "peak tibiofemoral contact force (N)",
        "comp100 (paper)",
        "comp100 (paper-gastrocnemius)",
    ] {
        assert!(svg.contains(word), "{word}");
    }
    let png = plot(
        dir.path(),
        "s.png",
        &[
            "--sweep",
            "plateau.slope-deg=4:12:2",
            "--condition",
            "healthy",
            "--condition",
            "acld",
        ],
    );
    let (meta, pixels, ..) = read_png(&png).unwrap();
    assert!(has_colour(&pixels, [0, 114, 178]) > 150);
    assert!(has_colour(&pixels, [213, 94, 0]) > 150);
    assert!(meta.unwrap().contains("--sweep"));
    let svg = String::from_utf8(plot(
        dir.path(),
        "s.svg",
        &[
            "--sweep",
            "plateau.slope-deg=4:12:2",
            "--output",
            "pf_contact_bw",
        ],
    ))
    .unwrap();
    assert!(svg.contains("peak patellofemoral contact force (BW)"));
    assert!(svg.contains("plateau.slope-deg"));
    // Each point's mark under the axis where its peak is over fewer samples
    // (comp50 and comp100 have unreachable ones at every slope here), and
    // the legend says what the marks mean; a drawn curve is not called
    // unsolved.
    assert!(svg.matches("\n!\n").count() >= 2 * 5, "{svg}");
    assert!(svg.contains("\n! × under a point: some samples unreachable, infeasible\n"));
    assert!(!svg.contains("nothing solved"));
    // The trade-off marks each fraction whose window has unreachable
    // targets: as many as the trade-off's CSV counts.
    let trade = String::from_utf8(plot(dir.path(), "t2.svg", &["--trade-off", "comp100"])).unwrap();
    let paper = Scenario::embedded();
    let comp100 = paper.condition_index("comp100").unwrap();
    let points = kneesim::tradeoff::trade_off(&paper, comp100).unwrap();
    let unreachable = points.iter().filter(|p| p.unreachable > 0).count();
    assert!(unreachable > 0);
    assert_eq!(trade.matches("\n!\n").count(), unreachable);
    assert!(trade.contains("\n! some targets of the window unreachable\n"));
}

/// A tornado: the parameters and ρ of `kneesim robustness`'s own tornado
/// chart of that peak, for the same knees, in its order.
#[test]
fn a_tornado_draws_the_sensitivities_robustness_reports() {
    let dir = tempfile::tempdir().unwrap();
    let args = ["--tornado", "acld.att_mm", "--samples", "40", "--seed", "3"];
    let svg = String::from_utf8(plot(dir.path(), "t.svg", &args)).unwrap();
    let report = kneesim(&["robustness", "--samples", "40", "--seed", "3"]);
    assert!(report.status.success(), "{}", stderr(&report));
    let report = String::from_utf8(report.stdout).unwrap();
    let chart: Vec<&str> = report
        .lines()
        .skip_while(|l| !l.starts_with("anterior tibial translation (mm), acld (Spearman"))
        .skip(1)
        .take_while(|l| l.starts_with("  ") && !l.starts_with("  …"))
        .collect();
    assert_eq!(chart.len(), 8, "{report}");
    // Each row's path and ρ in the SVG's text, each row lower than the
    // one before (the y of its text element).
    let y_of = |text: &str| {
        let at = svg
            .find(&format!("\n{text}\n"))
            .unwrap_or_else(|| panic!("{text} not drawn"));
        let open = svg[..at].rfind(" y=\"").unwrap() + 4;
        let close = open + svg[open..].find('"').unwrap();
        svg[open..close].parse::<f64>().unwrap()
    };
    let mut above = f64::NEG_INFINITY;
    for row in chart {
        let words: Vec<&str> = row.split_whitespace().collect();
        let (path, rho) = (words[0], words[words.len() - 1]);
        let y = y_of(path);
        assert!(y > above, "{path} is not under the row before");
        assert!((y_of(rho) - y).abs() < 2.0, "{path}'s ρ {rho} beside it");
        above = y;
    }
    assert!(svg.contains("peak ATT (mm) of acld: 40 knees about paper"));
    let meta = read_metadata(&svg).unwrap();
    assert!(meta.contains("scenarios/claims/paper.toml"), "{meta}");
}

/// The figures shown in docs/figures.md are what the commands it names
/// draw: each is drawn again and its pixels compared.
#[test]
fn the_guide_shows_the_figures_its_commands_draw() {
    let dir = tempfile::tempdir().unwrap();
    let page = std::fs::read_to_string("docs/figures.md").unwrap();
    let figure = |n: &'static str| vec!["--figure", n];
    let drawn = [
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
        ("figure-3.png", figure("3")),
        ("figure-4.png", figure("4")),
        ("figure-5.png", figure("5")),
        ("figure-6.png", figure("6")),
        ("figure-7.png", figure("7")),
        ("figure-8.png", figure("8")),
        ("figure-9.png", figure("9")),
        (
            "tradeoff-comp100.png",
            vec!["--trade-off", "comp100", "--output", "tf_contact_n"],
        ),
        (
            "sweep-slope.png",
            vec!["--sweep", "plateau.slope-deg=4:12:1"],
        ),
        (
            "tornado-acld-att.png",
            vec!["--tornado", "acld.att_mm", "--samples", "200"],
        ),
    ];
    // Every image in docs/figures is one of these: none is left stale.
    for entry in std::fs::read_dir("docs/figures").unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        assert!(
            drawn.iter().any(|(file, _)| *file == name),
            "docs/figures/{name} is drawn by no command the tests know"
        );
    }
    for (file, args) in drawn {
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
