//! What the user can ask of the interface, as the model takes it: the
//! keymap turns key presses into these, and nothing here knows of keys or
//! terminals.

/// Everything a key can ask for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    /// Quit, asking once first if there are unsaved edits.
    Quit,
    /// Close the scenario picker, the help, a message, the trade-off, the
    /// presentation layout or the comparison; with none open, quit.
    Escape,
    /// Quit at once.
    ForceQuit,
    ToggleHelp,
    FocusNext,
    FocusPrevious,
    /// Up/down: the previous/next control, plot or peaks row, by focus.
    Up,
    Down,
    /// Left/right: adjust the focused control, or move the cursor.
    Decrease,
    Increase,
    DecreaseMore,
    IncreaseMore,
    /// Move the cursor whatever has focus.
    CursorBack,
    CursorOn,
    CursorBackMore,
    CursorOnMore,
    /// Pick the n-th condition (0-based).
    SelectCondition(usize),
    /// Show or hide the selected condition on the plot.
    ToggleShown,
    ShowAll,
    ShowOnly,
    NextPlot,
    PreviousPlot,
    /// Overlay, strips, difference from healthy.
    NextMode,
    ToggleTradeOff,
    NextPanel,
    TogglePresentation,
    TogglePlay,
    Slower,
    Faster,
    Reset,
    /// Yes to a question (a reset).
    Confirm,
    Undo,
    Redo,
    Export,
    Save,
    /// Write the plot on screen as a figure (SVG and PNG).
    WriteFigure,
    /// Open the scenario picker.
    OpenPicker,
    /// In the picker: open the scenario picked, to explore and edit.
    Choose,
    /// In the picker: compare the scenario picked with the edited one;
    /// elsewhere, stop comparing, or open the picker to pick one.
    Compare,
    /// While a line is typed: a character, and Backspace.
    Type(char),
    Erase,
    /// While comparing: the compared knee's curves for the selected
    /// condition only, or for every shown condition.
    CompareScope,
}
