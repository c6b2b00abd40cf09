//! Tsuru's solver: the paper model, the crease splitter and the spring
//! solver of Furuta, Mitani and Fukui's virtual origami system.
//!
//! glam, rstar (the R-tree of `spatial`) and std only: the WebAssembly
//! bindings are the crate `tsuru-wasm`.

pub mod collapses;
pub mod compound_folds;
pub mod contact;
pub mod fast_hash;
pub mod hinges;
pub mod import;
pub mod kinematics;
pub mod layer_order;
pub mod layers;
pub mod model;
pub mod operation;
pub mod petal_lines;
pub mod plain;
pub mod rabbit_ear_lines;
pub mod recording;
pub mod settle;
pub mod sheet;
pub mod snapshot;
pub mod spatial;
pub mod split;
pub mod springs;
pub mod squash_lines;

pub use model::{Assignment, Paper};
pub use sheet::{Sheet, SheetError};
pub use split::Wedge;
pub use springs::{SolveReport, SolverDef, SpringNetwork};
