//! Tsuru's solver: the paper model, the crease splitter and the spring
//! solver of Furuta, Mitani and Fukui's virtual origami system.
//!
//! The core modules use glam and std only; `bindings` alone knows
//! wasm-bindgen.

pub mod hinges;
pub mod import;
pub mod kinematics;
pub mod layers;
pub mod model;
pub mod sheet;
pub mod snapshot;
pub mod split;
pub mod springs;

mod bindings;

pub use model::{Assignment, Paper};
pub use sheet::{Sheet, SheetError};
pub use split::Wedge;
pub use springs::{SolveReport, SolverDef, SpringNetwork};
