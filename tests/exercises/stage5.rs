//! Stage 5's exercises: answers written another way, which must pass, and mistakes, which
//! must fail.

use super::{Case, same, wrong};

pub const CASES: &[Case] = &[];
