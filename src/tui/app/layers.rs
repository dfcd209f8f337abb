//! What is open over the plain view, as one stack: the trade-off, the
//! presentation layout, the help, the scenario picker, a line being typed,
//! the reset's question. The newest is innermost: it has the keys, and q
//! and Esc close it first.

use super::changes::FileKind;
use super::choices::Picker;
use super::controls::Control;

/// One thing open over the plain view.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Layer {
    /// The compensation trade-off in place of the cycle plot.
    TradeOff,
    /// The plot with the screen, for a room.
    Presentation,
    /// The help, scrolled this far.
    Help {
        scroll: u16,
    },
    Picker(Picker),
    /// A value or a file name being typed.
    Prompt(Prompt),
    /// `r` asked whether to reset; the next key answers.
    ResetQuestion,
}

/// What a typed line is for, and the line so far.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Prompt {
    pub purpose: Purpose,
    pub text: String,
    /// Whether the line is still the default offered: the first character
    /// typed replaces it (Backspace edits it instead).
    pub offered: bool,
}

/// What a typed line becomes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Purpose {
    /// A control's value, in the unit it shows.
    Value(Control),
    /// The name of a file to write.
    FileName(FileKind),
}

/// The open layers, innermost last.
#[derive(Debug, Clone, Default)]
pub(super) struct Layers(Vec<Layer>);

impl Layers {
    pub fn top(&self) -> Option<&Layer> {
        self.0.last()
    }

    pub fn top_mut(&mut self) -> Option<&mut Layer> {
        self.0.last_mut()
    }

    /// Whether a layer of `layer`'s kind is open.
    pub fn has(&self, layer: &Layer) -> bool {
        self.0.iter().any(|l| same_kind(l, layer))
    }

    /// Opens `layer` innermost (moving it there if one of its kind is open).
    pub fn open(&mut self, layer: Layer) {
        self.close(&layer);
        self.0.push(layer);
    }

    /// Closes the layer of `layer`'s kind; says whether one was open.
    pub fn close(&mut self, layer: &Layer) -> bool {
        let before = self.0.len();
        self.0.retain(|l| !same_kind(l, layer));
        self.0.len() != before
    }

    /// Closes the innermost layer, if any.
    pub fn pop(&mut self) -> Option<Layer> {
        self.0.pop()
    }

    pub fn iter(&self) -> impl Iterator<Item = &Layer> {
        self.0.iter()
    }

    pub fn iter_mut(&mut self) -> impl Iterator<Item = &mut Layer> {
        self.0.iter_mut()
    }
}

fn same_kind(a: &Layer, b: &Layer) -> bool {
    std::mem::discriminant(a) == std::mem::discriminant(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_newest_layer_is_innermost() {
        let mut layers = Layers::default();
        layers.open(Layer::TradeOff);
        layers.open(Layer::Presentation);
        layers.open(Layer::Help { scroll: 3 });
        assert_eq!(layers.top(), Some(&Layer::Help { scroll: 3 }));
        // Opening one of a kind already open moves it inward, once.
        layers.open(Layer::TradeOff);
        assert_eq!(layers.iter().count(), 3);
        assert_eq!(layers.pop(), Some(Layer::TradeOff));
        assert!(layers.has(&Layer::Help { scroll: 0 }));
        assert!(layers.close(&Layer::Help { scroll: 0 }));
        assert!(!layers.close(&Layer::Help { scroll: 0 }));
        assert_eq!(layers.top(), Some(&Layer::Presentation));
    }
}
