//! Files the interface writes: none of results an edit has not reached.

use super::*;

/// While an edit's study is on its way, `e` and `w` write nothing (the
/// results on screen are not yet the edit's) and say so; once it arrives
/// they ask for the file's name.
#[test]
fn no_file_is_written_of_results_an_edit_has_not_reached() {
    let mut app = app();
    app.view.focus = Focus::Controls;
    app.select_control(Control::Slope);
    let asked = jobs(press(&mut app, Action::Increase));
    assert!(app.solving());
    for (action, key) in [(Action::Export, "e"), (Action::WriteFigure, "w")] {
        assert!(app.update(action).is_empty());
        assert!(app.prompt().is_none(), "no name asked while solving");
        assert!(
            app.message()
                .is_some_and(|m| m.contains("still solving") && m.contains(key)),
            "{:?}",
            app.message()
        );
    }
    for finished in asked.into_iter().map(Job::run) {
        let _ = app.receive(finished);
    }
    assert!(!app.solving());
    assert!(app.update(Action::Export).is_empty());
    assert!(app.prompt().is_some(), "solved: the name is asked");
}
