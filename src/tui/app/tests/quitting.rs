//! q, Esc and Ctrl-C: what closes, what asks, what quits (docs/interface.md).

use super::*;

#[test]
fn quitting() {
    let mut a = app();
    assert!(
        quits(&a.update(Action::Quit)),
        "nothing to lose: quits at once"
    );
    let mut a = app();
    a.view.focus = Focus::Controls;
    a.select_control(Control::Slope);
    act(&mut a, Action::Increase);
    // q closes the innermost of what is open: the controls' focus first.
    assert!(!quits(&a.update(Action::Quit)));
    assert_eq!(a.focus(), Focus::Plot);
    assert!(a.message().is_none());
    assert!(!quits(&a.update(Action::Quit)));
    assert!(a.message().is_some_and(|m| m.contains("unsaved")));
    assert!(quits(&a.update(Action::Quit)));
    // From the trade-off or presentation, q closes it (and the message
    // shown, as any key does); nothing unsaved, the next q quits.
    for open in [Action::ToggleTradeOff, Action::TogglePresentation] {
        let mut a = app();
        act(&mut a, open);
        a.message = Some("a message".into());
        assert!(!quits(&a.update(Action::Quit)), "{open:?}: the view");
        assert!(!a.tradeoff_open() && !a.presentation(), "{open:?}");
        assert!(a.message().is_none());
        assert!(quits(&a.update(Action::Quit)), "{open:?}");
    }
    // After Esc's "Esc again quits", q quits too.
    let mut a = app();
    assert!(!quits(&a.update(Action::Escape)));
    assert!(a.message().is_some_and(|m| m.contains("Esc again quits")));
    assert!(quits(&a.update(Action::Quit)));
    let mut a = app();
    a.view.focus = Focus::Controls;
    a.select_control(Control::Slope);
    act(&mut a, Action::Increase);
    assert!(
        quits(&a.update(Action::ForceQuit)),
        "Ctrl-C quits at once, unsaved edits or not"
    );
}
