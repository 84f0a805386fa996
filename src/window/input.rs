//! The window's keys, named as [`crate::controls`] names them.

use winit::keyboard::{Key, NamedKey};

use crate::controls::{self, Action};

/// The action of a key in [`controls::KEYS`], if it has one (the depth keys only with a stack,
/// L only with a sky).
pub fn action(key: Key<&str>, has_stack: bool, has_sky: bool) -> Option<Action> {
    let name = match key {
        Key::Named(NamedKey::Escape) => "Escape",
        Key::Named(NamedKey::ArrowLeft) => "ArrowLeft",
        Key::Named(NamedKey::ArrowRight) => "ArrowRight",
        Key::Named(NamedKey::ArrowUp) => "ArrowUp",
        Key::Named(NamedKey::ArrowDown) => "ArrowDown",
        Key::Character(c) => c,
        _ => return None,
    };
    controls::action(name, has_stack, has_sky)
}
