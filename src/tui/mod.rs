//! The terminal interface (Elm-style): a model of what is being explored
//! (`app`), the keys and the actions they ask for (`keymap`), and a pure view
//! that draws the model (`view`).

pub mod app;
pub mod keymap;
