//! The paper's reproduction, apart from the engine: the figures and their table
//! ([`figures`], [`table`]), the compare harness behind the error-against-time plots
//! ([`compare`]), the gallery page that shows them ([`gallery`]) and the floor's
//! sensitivity to each figure's detail per texel, behind the paper-scale variants
//! ([`sensitivity`]).
//!
//! The engine (scene, bake, output, command line) knows nothing of the paper; this
//! wing uses it the way any caller would. `PAPER-MAP.md` maps each section of the
//! paper to the code here.

pub mod compare;
pub mod figures;
pub mod gallery;
pub mod sensitivity;
pub mod table;
