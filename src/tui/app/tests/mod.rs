use super::*;

mod quitting;
mod writing;
use crate::ligament::Ligament;

fn app() -> App {
    App::new(Scenario::embedded())
}

/// Applies an action and does the work it asks for, as headless use does;
/// returns whether it quits.
fn act(app: &mut App, action: Action) -> bool {
    let effects = app.update(action);
    run(app, effects)
}

/// Does the work effects ask for at once (no file is written); returns
/// whether they quit.
fn run(app: &mut App, effects: Vec<Effect>) -> bool {
    let mut quit = false;
    let mut queue = effects;
    while !queue.is_empty() {
        for effect in std::mem::take(&mut queue) {
            match effect {
                Effect::Run(job) => queue.extend(app.receive(job.run())),
                Effect::Write(kind, _) => queue.extend(app.receive(Finished::Wrote {
                    kind,
                    result: Written::NotHere,
                })),
                Effect::Quit => quit = true,
            }
        }
    }
    quit
}

/// Applies an action; its effects' work is not done.
fn press(app: &mut App, action: Action) -> Vec<Effect> {
    app.update(action)
}

/// The jobs among effects.
fn jobs(effects: Vec<Effect>) -> Vec<Job> {
    effects
        .into_iter()
        .filter_map(|e| match e {
            Effect::Run(job) => Some(job),
            _ => None,
        })
        .collect()
}

fn quits(effects: &[Effect]) -> bool {
    effects.iter().any(|e| matches!(e, Effect::Quit))
}

#[test]
fn adjusting_a_control_re_solves() {
    let mut app = app();
    let att = |a: &App| a.study().conditions[1].samples[10].equilibrium.unwrap().att;
    let before = att(&app);
    app.view.focus = Focus::Controls;
    app.select_control(Control::Slope);
    act(&mut app, Action::IncreaseMore);
    assert_eq!(app.control_value(Control::Slope), "10.0°");
    assert_ne!(att(&app), before);
    act(&mut app, Action::Reset);
    assert_ne!(att(&app), before, "a reset asks first");
    act(&mut app, Action::Reset);
    assert_eq!(att(&app), before);
}

#[test]
fn compensation_steps_and_limits() {
    let mut app = app();
    act(&mut app, Action::SelectCondition(2));
    app.view.focus = Focus::Controls;
    app.select_control(Control::Compensation);
    act(&mut app, Action::Increase);
    assert_eq!(app.control_value(Control::Compensation), "55 %");
    assert_eq!(
        app.condition_label(2),
        "comp50 [55%]",
        "an edited name says its value"
    );
    for _ in 0..20 {
        act(&mut app, Action::Increase);
    }
    assert_eq!(app.control_value(Control::Compensation), "100 %");
    let m = app.message().unwrap_or_default().to_string();
    assert!(m.contains("largest") && !m.contains("not applied"), "{m}");
    // The steps past the limit changed nothing and left no undo entry: ten
    // undos go back to 50 %, and an eleventh finds nothing.
    for _ in 0..10 {
        act(&mut app, Action::Undo);
    }
    assert_eq!(app.control_value(Control::Compensation), "50 %");
    act(&mut app, Action::Undo);
    assert_eq!(app.message(), Some("nothing to undo"));
}

#[test]
fn cutting_a_ligament_applies_to_every_condition() {
    let mut app = app();
    app.view.focus = Focus::Controls;
    app.select_control(Control::Ligament(Ligament::Mcl));
    act(&mut app, Action::Increase);
    assert_eq!(app.control_value(Control::Ligament(Ligament::Mcl)), "cut");
    for c in &app.study().conditions {
        assert!(c.cut.contains(Ligament::Mcl));
        assert!(
            c.samples
                .iter()
                .filter_map(|s| s.equilibrium)
                .all(|e| e.ligament_tensions[Ligament::Mcl.index()] == 0.0)
        );
    }
}

#[test]
fn a_deficient_knee_shows_its_own_cuts() {
    let mut app = app();
    act(&mut app, Action::SelectCondition(1));
    assert_eq!(
        app.control_value(Control::Ligament(Ligament::Aacl)),
        "cut (knee)"
    );
    act(&mut app, Action::SelectCondition(0));
    assert_eq!(app.control_value(Control::Ligament(Ligament::Aacl)), "on");
}

#[test]
fn edits_ask_for_a_study_and_stale_results_are_dropped() {
    let mut app = app();
    app.view.focus = Focus::Controls;
    app.select_control(Control::Slope);
    let mut asked = jobs(press(&mut app, Action::Increase));
    asked.extend(jobs(press(&mut app, Action::Increase)));
    assert_eq!(
        app.control_value(Control::Slope),
        "9.0°",
        "the controls show it at once"
    );
    assert!(app.solving());
    assert_eq!(asked.len(), 2);
    let mut results: Vec<Finished> = asked.into_iter().map(Job::run).collect();
    let newest = results.pop().unwrap();
    let older = results.pop().unwrap();
    assert!(app.receive(newest).is_empty());
    let shown = app.study().clone();
    assert!(app.receive(older).is_empty());
    assert_eq!(
        *app.study(),
        shown,
        "an older study does not replace a newer one"
    );
    assert!(!app.solving());
}

#[test]
fn escape_never_loses_edits() {
    let mut a = app();
    a.view.focus = Focus::Controls;
    a.select_control(Control::Slope);
    act(&mut a, Action::Increase);
    for _ in 0..5 {
        assert!(
            !act(&mut a, Action::Escape),
            "Esc warns, or closes the warning"
        );
    }
    act(&mut a, Action::Quit);
    assert!(act(&mut a, Action::Quit), "q twice quits");
}

#[test]
fn in_the_trade_off_left_and_right_change_the_compensation() {
    let mut a = app();
    act(&mut a, Action::SelectCondition(2));
    act(&mut a, Action::ToggleTradeOff);
    act(&mut a, Action::Increase);
    assert_eq!(a.control_value(Control::Compensation), "55 %");
    match &a.tradeoff() {
        TradeOffState::Ready { condition, .. } => assert_eq!(*condition, 2),
        other => panic!("{other:?}"),
    }
    act(&mut a, Action::NextPlot);
    assert!(a.message().is_some_and(|m| m.contains("t closes")));
}

#[test]
fn escape_closes_what_is_open_before_it_quits() {
    let mut a = app();
    act(&mut a, Action::ToggleHelp);
    assert!(a.help());
    assert!(
        !act(&mut a, Action::Escape) && !a.help(),
        "Esc closes the help"
    );
    act(&mut a, Action::SelectCondition(8));
    assert!(a.message.is_some(), "no ninth condition: said so");
    // With nothing open, Esc says the next one quits (the message shown
    // goes, as with any key), and the next does; any other key between
    // them disarms it.
    assert!(!act(&mut a, Action::Escape));
    assert!(
        a.message
            .as_deref()
            .is_some_and(|m| m.contains("Esc again quits"))
    );
    act(&mut a, Action::NextPlot);
    assert!(!act(&mut a, Action::Escape), "a key between disarms it");
    assert!(act(&mut a, Action::Escape), "a second Esc in a row quits");
}

#[test]
fn escape_takes_the_focus_back_and_q_closes_the_help_and_the_picker() {
    let mut a = app();
    act(&mut a, Action::FocusNext);
    assert_ne!(a.focus(), Focus::Plot);
    assert!(!act(&mut a, Action::Escape));
    assert_eq!(
        a.focus(),
        Focus::Plot,
        "Esc gives the keys back to the plot"
    );
    act(&mut a, Action::ToggleHelp);
    assert!(!act(&mut a, Action::Quit) && !a.help(), "q closes the help");
    act(&mut a, Action::OpenPicker);
    assert!(a.picker().is_some());
    assert!(
        !act(&mut a, Action::Quit) && a.picker().is_none(),
        "q closes the picker"
    );
    assert!(act(&mut a, Action::Quit), "then q quits");
}

#[test]
fn the_cursor_moves_whatever_has_focus() {
    let mut app = app();
    assert_eq!(app.focus(), Focus::Plot, "the plot has the keys at first");
    assert_eq!(
        app.cursor(),
        5,
        "it opens where the torn ACL matters most (7% of the cycle)"
    );
    app.view.cursor = 0;
    act(&mut app, Action::Increase);
    assert_eq!(app.cursor(), 1, "the first → moves the cursor");
    app.view.focus = Focus::Controls;
    act(&mut app, Action::CursorOn);
    assert_eq!(app.cursor(), 2);
    act(&mut app, Action::CursorOnMore);
    assert_eq!(app.cursor(), 12);
    app.view.focus = Focus::Plot;
    act(&mut app, Action::Decrease);
    for _ in 0..3 {
        act(&mut app, Action::DecreaseMore);
    }
    assert_eq!(app.cursor(), 0);
    for _ in 0..10 {
        act(&mut app, Action::IncreaseMore);
    }
    assert_eq!(app.cursor(), 69);
}

#[test]
fn conditions_are_shown_and_hidden() {
    let mut app = app();
    assert_eq!(app.shown_conditions(), [0, 1, 2, 3]);
    act(&mut app, Action::ShowOnly);
    assert_eq!(app.shown_conditions(), [0]);
    act(&mut app, Action::ToggleShown);
    assert_eq!(app.shown_conditions(), [0], "at least one stays");
    act(&mut app, Action::SelectCondition(2));
    assert_eq!(app.shown_conditions(), [0, 2], "selecting shows");
    act(&mut app, Action::ToggleShown);
    assert_eq!(app.shown_conditions(), [0]);
    act(&mut app, Action::ShowAll);
    assert_eq!(app.shown_conditions(), [0, 1, 2, 3]);
}

#[test]
fn the_trade_off_is_computed_for_the_compensated_condition() {
    let mut app = app();
    let effects = app.update(Action::ToggleTradeOff);
    assert!(app.tradeoff_open());
    assert_eq!(*app.tradeoff(), TradeOffState::Computing { condition: 2 });
    run(&mut app, effects);
    match &app.tradeoff() {
        TradeOffState::Ready {
            condition, points, ..
        } => {
            assert_eq!(*condition, 2);
            assert_eq!(points.len(), 21);
        }
        other => panic!("{other:?}"),
    }
}

/// The built-in choice named `name`, as the picker offers it.
fn choice(app: &App, name: &str) -> usize {
    app.choices()
        .iter()
        .position(|c| c.name() == name)
        .unwrap_or_else(|| panic!("no choice {name}"))
}

/// Moves the open picker to `name`.
fn pick(app: &mut App, name: &str) {
    let target = choice(app, name);
    while app.picker() != Some(target) {
        act(app, Action::Down);
    }
}

fn edited_slope(app: &mut App) {
    app.view.focus = Focus::Controls;
    app.select_control(Control::Slope);
    act(app, Action::Increase);
    assert!(app.unsaved());
}

#[test]
fn the_picker_opens_moves_and_closes() {
    let mut a = app();
    assert_eq!(a.picker(), None);
    act(&mut a, Action::OpenPicker);
    assert_eq!(a.picker(), Some(choice(&a, "paper")), "on the one shown");
    act(&mut a, Action::Down);
    assert_eq!(a.picker(), Some(1));
    act(&mut a, Action::Up);
    act(&mut a, Action::Up);
    assert_eq!(a.picker(), Some(a.choices().len() - 1), "it wraps round");
    act(&mut a, Action::NextPlot);
    assert_eq!(
        a.plot(),
        PlotKind::Att,
        "other keys do nothing in the picker"
    );
    assert!(a.message().is_some_and(|m| m.contains("Enter opens")));
    assert!(
        !act(&mut a, Action::Escape),
        "Esc closes it, and does not quit"
    );
    assert_eq!(a.picker(), None);
    assert_eq!(a.scenario().name, "paper", "nothing was opened");
}

#[test]
fn picking_opens_the_scenario_on_the_worker() {
    let mut a = app();
    act(&mut a, Action::OpenPicker);
    pick(&mut a, "paper-gastrocnemius");
    let effects = a.update(Action::Choose);
    assert_eq!(a.picker(), None, "the picker closes");
    assert_eq!(a.scenario().name, "paper", "shown when it arrives");
    assert!(a.solving());
    let asked = jobs(effects);
    assert!(
        matches!(
            &asked[..],
            [Job::Open {
                knee: Knee::Edited,
                choice: Choice::Builtin(b),
                ..
            }] if b.name == "paper-gastrocnemius"
        ),
        "{asked:?}"
    );
    for job in asked {
        let more = a.receive(job.run());
        run(&mut a, more);
    }
    assert_eq!(a.scenario().name, "paper-gastrocnemius");
    assert_eq!(a.original().name, "paper-gastrocnemius");
    assert_eq!(a.study().conditions.len(), a.scenario().conditions.len());
    assert!(!a.solving() && !a.edited() && !a.unsaved());
    assert_eq!(
        a.choice_shown(Knee::Edited),
        Some(choice(&a, "paper-gastrocnemius"))
    );
    act(&mut a, Action::Undo);
    assert_eq!(a.message(), Some("nothing to undo"), "a new history");
}

#[test]
fn picking_asks_before_it_drops_unsaved_edits() {
    let mut a = app();
    edited_slope(&mut a);
    act(&mut a, Action::OpenPicker);
    pick(&mut a, "substitute");
    assert!(jobs(a.update(Action::Choose)).is_empty(), "asks first");
    assert!(a.message().is_some_and(|m| m.contains("unsaved edits")));
    assert!(a.picker().is_some(), "still picking");
    act(&mut a, Action::Down);
    assert!(
        jobs(a.update(Action::Choose)).is_empty(),
        "another pick asks again"
    );
    act(&mut a, Action::Escape);
    assert_eq!(a.picker(), None);
    assert!(a.unsaved(), "Esc keeps the edits");
    act(&mut a, Action::OpenPicker);
    pick(&mut a, "substitute");
    act(&mut a, Action::Choose);
    assert_eq!(a.scenario().name, "paper", "asked again");
    act(&mut a, Action::Choose);
    assert_eq!(a.scenario().name, "substitute", "a second Enter opens");
    assert!(!a.unsaved());
}

#[test]
fn edits_wait_while_a_scenario_opens() {
    let mut a = app();
    act(&mut a, Action::OpenPicker);
    pick(&mut a, "substitute");
    let opening = jobs(a.update(Action::Choose));
    a.view.focus = Focus::Controls;
    a.select_control(Control::Slope);
    assert!(jobs(a.update(Action::Increase)).is_empty());
    assert!(a.message().is_some_and(|m| m.contains("is opening")));
    assert!(jobs(a.update(Action::Undo)).is_empty());
    for job in opening {
        let more = a.receive(job.run());
        run(&mut a, more);
    }
    assert_eq!(a.scenario().name, "substitute");
    assert!(!jobs(a.update(Action::Increase)).is_empty(), "edits again");
}

fn comparing() -> App {
    let other = Scenario::open("paper-gastrocnemius").unwrap();
    app().with_comparison(other)
}

#[test]
fn the_picker_sets_the_comparison_and_keeps_the_edits() {
    let mut a = app();
    edited_slope(&mut a);
    act(&mut a, Action::OpenPicker);
    pick(&mut a, "paper-gastrocnemius");
    let effects = a.update(Action::Compare);
    assert!(matches!(
        &jobs(effects.clone())[..],
        [Job::Open {
            knee: Knee::Compared,
            ..
        }]
    ));
    assert!(a.comparison_pending() && !a.solving());
    run(&mut a, effects);
    let c = a.comparison().expect("comparing");
    assert_eq!(c.name(), "paper-gastrocnemius");
    assert_eq!(
        a.comparison_title().as_deref(),
        Some("comparing paper, edited, with paper-gastrocnemius"),
        "the edited knee is said to be edited"
    );
    assert_eq!(a.scenario().name, "paper");
    assert!(a.unsaved(), "comparing drops no edit");
    assert_eq!(a.compared_condition(), Some(0));
    assert_eq!(c.summaries().len(), c.study().conditions.len());
}

#[test]
fn edits_apply_to_the_edited_knee_only() {
    let mut a = comparing();
    let theirs = a.comparison().unwrap().study().clone();
    a.view.focus = Focus::Controls;
    a.select_control(Control::Slope);
    let asked = jobs(a.update(Action::Increase));
    assert!(
        asked.iter().all(|j| matches!(
            j,
            Job::Solve {
                knee: Knee::Edited,
                ..
            }
        )),
        "{asked:?}"
    );
    for job in asked {
        let more = a.receive(job.run());
        run(&mut a, more);
    }
    assert_eq!(a.comparison().unwrap().study(), &theirs);
    assert_eq!(a.control_value(Control::Slope), "8.5°");
}

/// Results name their knee and request: one for the other knee, or older
/// than the newest asked for, is never shown.
#[test]
fn results_go_to_their_own_knee_and_stale_ones_are_dropped() {
    let mut a = comparing();
    let ours = a.study().clone();
    let theirs = a.comparison().unwrap().study().clone();
    assert_ne!(ours, theirs);
    // An edit: generation 1 of the edited knee's studies.
    a.view.focus = Focus::Controls;
    a.select_control(Control::Slope);
    let solve = jobs(a.update(Action::IncreaseMore)).remove(0);
    let Finished::Solved {
        study: edited,
        time,
        ..
    } = solve.clone().run()
    else {
        panic!("a study")
    };
    // The same study, claiming to be the compared knee's: dropped.
    let wrong_knee = Finished::Solved {
        knee: Knee::Compared,
        generation: 1,
        study: edited.clone(),
        time,
    };
    assert!(a.receive(wrong_knee).is_empty());
    assert_eq!(a.study(), &ours);
    assert_eq!(a.comparison().unwrap().study(), &theirs);
    assert!(a.solving());
    // The right one is shown.
    let _ = a.receive(solve.run());
    assert_eq!(a.study(), &edited);
    assert!(!a.solving());
    // A comparison asked for, then another: the first, arriving last, is
    // dropped.
    act(&mut a, Action::OpenPicker);
    pick(&mut a, "substitute");
    let first = jobs(a.update(Action::Compare)).remove(0);
    act(&mut a, Action::OpenPicker);
    pick(&mut a, "physiological");
    let second = jobs(a.update(Action::Compare)).remove(0);
    let _ = a.receive(second.run());
    assert_eq!(a.comparison().unwrap().name(), "physiological");
    let _ = a.receive(first.run());
    assert_eq!(a.comparison().unwrap().name(), "physiological");
    assert_eq!(a.study(), &edited, "the edited knee untouched");
    // One arriving after comparing stopped is dropped too.
    act(&mut a, Action::OpenPicker);
    pick(&mut a, "substitute");
    let late = jobs(a.update(Action::Compare)).remove(0);
    act(&mut a, Action::Compare);
    assert!(a.comparison().is_none(), "C stops comparing");
    let _ = a.receive(late.run());
    assert!(a.comparison().is_none());
    assert!(!a.comparison_pending());
}

#[test]
fn the_trade_off_runs_for_both_knees_and_each_gets_its_own() {
    let mut a = comparing();
    let asked = jobs(a.update(Action::ToggleTradeOff));
    let knees: Vec<Knee> = asked
        .iter()
        .map(|j| match j {
            Job::TradeOff { knee, .. } => *knee,
            other => panic!("{other:?}"),
        })
        .collect();
    assert_eq!(knees, [Knee::Edited, Knee::Compared]);
    // Delivered in the other order, each lands on its knee.
    let results: Vec<Finished> = asked.into_iter().map(Job::run).collect();
    for r in results.into_iter().rev() {
        let _ = a.receive(r);
    }
    let (TradeOffState::Ready { points: ours, .. }, TradeOffState::Ready { points: theirs, .. }) =
        (a.tradeoff(), a.comparison().unwrap().tradeoff())
    else {
        panic!("{:?}", a.tradeoff())
    };
    assert_eq!(ours.len(), 21);
    assert_ne!(ours, theirs, "two knees, two trade-offs");
    // A step of the compensation re-sweeps the edited knee only.
    let again = jobs(a.update(Action::Increase));
    assert!(
        again.iter().all(|j| !matches!(
            j,
            Job::TradeOff {
                knee: Knee::Compared,
                ..
            }
        )),
        "{again:?}"
    );
}

#[test]
fn escape_leaves_compare_mode_before_it_quits() {
    let mut a = comparing();
    act(&mut a, Action::TogglePresentation);
    act(&mut a, Action::ToggleTradeOff);
    act(&mut a, Action::SelectCondition(9));
    assert!(a.message().is_some(), "no tenth condition: said so");
    // The message goes with the first Esc, which closes the trade-off too.
    for open in ["trade-off", "presentation", "comparison"] {
        assert!(!act(&mut a, Action::Escape), "Esc closed the {open}");
    }
    assert!(!a.tradeoff_open() && !a.presentation() && a.comparison().is_none());
    assert!(a.message().is_some_and(|m| m.contains("stopped comparing")));
    assert!(!act(&mut a, Action::Escape), "Esc says the next one quits");
    assert!(
        act(&mut a, Action::Escape),
        "with nothing open and nothing to lose, a second Esc quits"
    );
}

#[test]
fn update_returns_the_effects_it_wants() {
    let mut a = app();
    assert!(
        a.update(Action::CursorOn).is_empty(),
        "a move asks for nothing"
    );
    // e asks for the name first, a free one offered; Enter takes it.
    assert!(a.update(Action::Export).is_empty());
    assert_eq!(
        a.prompt().map(|p| p.text.as_str()),
        Some("kneesim-results.csv")
    );
    let effects = a.update(Action::Choose);
    assert!(
        matches!(&effects[..], [Effect::Write(FileKind::Results, name)] if name == "kneesim-results.csv"),
        "{effects:?}"
    );
    let path = std::path::PathBuf::from("/somewhere/kneesim-results.csv");
    let _ = a.receive(Finished::Wrote {
        kind: FileKind::Results,
        result: Written::To(path),
    });
    assert!(
        a.message()
            .is_some_and(|m| m.contains("results written to"))
    );
    assert!(
        a.update(Action::Export).is_empty(),
        "written once per change"
    );
    assert!(a.message().is_some_and(|m| m.contains("already written")));
    assert!(a.update(Action::Save).is_empty());
    for c in "mine".chars() {
        let _ = a.update(Action::Type(c));
    }
    assert!(matches!(
        &a.update(Action::Choose)[..],
        [Effect::Write(FileKind::Scenario, name)] if name == "mine.toml"
    ));
    assert!(quits(&a.update(Action::ForceQuit)));
}

#[test]
fn a_cut_is_written_into_the_document() {
    let mut a = app();
    a.view.focus = Focus::Controls;
    a.select_control(Control::Ligament(Ligament::Mcl));
    act(&mut a, Action::Increase);
    assert!(a.extra_cuts().contains(Ligament::Mcl));
    let text = a.document().to_string();
    assert!(text.contains(r#""mcl""#), "{text}");
    let reread = Scenario::from_document(&a.document(), None).unwrap();
    assert!(
        reread
            .conditions
            .iter()
            .all(|c| c.cut.contains(Ligament::Mcl))
    );
    assert!(a.unsaved());
    act(&mut a, Action::Increase);
    assert!(!a.extra_cuts().contains(Ligament::Mcl));
    assert!(
        !a.unsaved() && !a.edited(),
        "restored, the knees are as written"
    );
    assert!(
        a.document()
            .to_string()
            .contains(r#"knee = "acl-deficient""#)
    );
}

#[test]
fn a_document_that_does_not_load_is_said() {
    let mut a = app();
    a.edited
        .doc
        .set_number("activation.normal.width-pct", -5.0, None)
        .unwrap();
    assert!(!a.reload());
    assert!(
        a.message().is_some_and(|m| m.starts_with("not applied")),
        "{:?}",
        a.message()
    );
}
