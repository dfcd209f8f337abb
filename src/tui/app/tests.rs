use super::*;
use crate::ligament::Ligament;

fn app() -> App {
    App::new(Scenario::embedded(), None)
}

/// Applies an action and does the work it asks for, as headless use does.
fn act(app: &mut App, action: Action) {
    app.update(action);
    app.run_jobs_now();
}

#[test]
fn adjusting_a_control_re_solves() {
    let mut app = app();
    let att = |a: &App| a.study.conditions[1].samples[10].equilibrium.unwrap().att;
    let before = att(&app);
    app.focus = Focus::Controls;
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
    app.focus = Focus::Controls;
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
    let m = app.message.clone().unwrap_or_default();
    assert!(m.contains("largest") && !m.contains("not applied"), "{m}");
}

#[test]
fn cutting_a_ligament_applies_to_every_condition() {
    let mut app = app();
    app.focus = Focus::Controls;
    app.select_control(Control::Ligament(Ligament::Mcl));
    act(&mut app, Action::Increase);
    assert_eq!(app.control_value(Control::Ligament(Ligament::Mcl)), "cut");
    for c in &app.study.conditions {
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
    app.focus = Focus::Controls;
    app.select_control(Control::Slope);
    app.update(Action::Increase);
    app.update(Action::Increase);
    assert_eq!(
        app.control_value(Control::Slope),
        "9.0°",
        "the controls show it at once"
    );
    assert!(app.solving());
    let jobs = app.take_jobs();
    assert_eq!(jobs.len(), 2);
    let mut results: Vec<Finished> = jobs.into_iter().map(Job::run).collect();
    let newest = results.pop().unwrap();
    let older = results.pop().unwrap();
    app.receive(newest);
    let shown = app.study.clone();
    app.receive(older);
    assert_eq!(
        app.study, shown,
        "an older study does not replace a newer one"
    );
    assert!(!app.solving());
}

#[test]
fn quitting() {
    let mut a = app();
    a.update(Action::Quit);
    assert!(a.quit, "nothing to lose: quits at once");
    let mut a = app();
    a.focus = Focus::Controls;
    a.select_control(Control::Slope);
    act(&mut a, Action::Increase);
    a.update(Action::Quit);
    assert!(!a.quit && a.message.as_deref().is_some_and(|m| m.contains("unsaved")));
    a.update(Action::Quit);
    assert!(a.quit);
    let mut a = app();
    a.focus = Focus::Controls;
    a.select_control(Control::Slope);
    act(&mut a, Action::Increase);
    a.update(Action::ForceQuit);
    assert!(a.quit, "Ctrl-C quits at once, unsaved edits or not");
}

#[test]
fn escape_never_loses_edits() {
    let mut a = app();
    a.focus = Focus::Controls;
    a.select_control(Control::Slope);
    act(&mut a, Action::Increase);
    for _ in 0..5 {
        a.update(Action::Escape);
        assert!(!a.quit, "Esc warns, or closes the warning");
    }
    a.update(Action::Quit);
    a.update(Action::Quit);
    assert!(a.quit, "q twice quits");
}

#[test]
fn in_the_trade_off_left_and_right_change_the_compensation() {
    let mut a = app();
    act(&mut a, Action::SelectCondition(2));
    act(&mut a, Action::ToggleTradeOff);
    act(&mut a, Action::Increase);
    assert_eq!(a.control_value(Control::Compensation), "55 %");
    match &a.tradeoff {
        TradeOffState::Ready { condition, .. } => assert_eq!(*condition, 2),
        other => panic!("{other:?}"),
    }
    a.update(Action::NextPlot);
    assert!(a.message.as_deref().is_some_and(|m| m.contains("t closes")));
}

#[test]
fn escape_closes_what_is_open_before_it_quits() {
    let mut a = app();
    a.update(Action::ToggleHelp);
    assert!(a.help);
    a.update(Action::Escape);
    assert!(!a.help && !a.quit, "Esc closes the help");
    a.update(Action::SelectCondition(8));
    assert!(a.message.is_some(), "no ninth condition: said so");
    a.update(Action::Escape);
    assert!(a.message.is_none() && !a.quit, "Esc closes the message");
    a.update(Action::Escape);
    assert!(a.quit, "with nothing open, Esc quits");
}

#[test]
fn the_cursor_moves_whatever_has_focus() {
    let mut app = app();
    assert_eq!(app.focus, Focus::Plot, "the plot has the keys at first");
    assert_eq!(
        app.cursor, 5,
        "it opens where the torn ACL matters most (7% of the cycle)"
    );
    app.cursor = 0;
    app.update(Action::Increase);
    assert_eq!(app.cursor, 1, "the first → moves the cursor");
    app.focus = Focus::Controls;
    app.update(Action::CursorOn);
    assert_eq!(app.cursor, 2);
    app.update(Action::CursorOnMore);
    assert_eq!(app.cursor, 12);
    app.focus = Focus::Plot;
    app.update(Action::Decrease);
    for _ in 0..3 {
        app.update(Action::DecreaseMore);
    }
    assert_eq!(app.cursor, 0);
    for _ in 0..10 {
        app.update(Action::IncreaseMore);
    }
    assert_eq!(app.cursor, 69);
}

#[test]
fn conditions_are_shown_and_hidden() {
    let mut app = app();
    assert_eq!(app.shown_conditions(), [0, 1, 2, 3]);
    app.update(Action::ShowOnly);
    assert_eq!(app.shown_conditions(), [0]);
    app.update(Action::ToggleShown);
    assert_eq!(app.shown_conditions(), [0], "at least one stays");
    app.update(Action::SelectCondition(2));
    assert_eq!(app.shown_conditions(), [0, 2], "selecting shows");
    app.update(Action::ToggleShown);
    assert_eq!(app.shown_conditions(), [0]);
    app.update(Action::ShowAll);
    assert_eq!(app.shown_conditions(), [0, 1, 2, 3]);
}

#[test]
fn the_trade_off_is_computed_for_the_compensated_condition() {
    let mut app = app();
    app.update(Action::ToggleTradeOff);
    assert!(app.tradeoff_open);
    assert_eq!(app.tradeoff, TradeOffState::Computing { condition: 2 });
    app.run_jobs_now();
    match &app.tradeoff {
        TradeOffState::Ready {
            condition, points, ..
        } => {
            assert_eq!(*condition, 2);
            assert_eq!(points.len(), 21);
        }
        other => panic!("{other:?}"),
    }
}
