//! The bird base as the page recorded it (tests/fixtures/bird-base-e2e.bin:
//! four precreases, the square-base collapse, the kite lines and the top
//! line drawn with snapping, the petal fold, a turn over), replayed: its
//! creases end on the 2⁻²⁰ grid, so each vertex shared by several layers
//! lies a little apart in each, and the layer solver must see through it.

mod common;

use common::{layers_valid, petal_fold_back};
use glam::{DVec2, DVec3};
use tsuru_core::layer_order::{count_orders, flat_state_of};
use tsuru_core::model::Paper;
use tsuru_core::operation::{decode_log, Operation};
use tsuru_core::recording::{Folding, Gesture};

fn log() -> Vec<Operation> {
    let bytes = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/bird-base-e2e.bin")).unwrap();
    decode_log(&bytes).unwrap()
}

/// The number of valid layer orders of the flat paper (up to 100).
fn orders(paper: &Paper) -> u64 {
    count_orders(&flat_state_of(paper).expect("flat"), 100).unwrap()
}



fn replayed() -> (Folding, Vec<u64>) {
    let mut folding = Folding::default();
    let mut counts = Vec::new();
    for op in log() {
        folding.commit(&Gesture::Recorded(op)).unwrap();
        folding.settle_finish();
        counts.push(orders(&folding.sheet.paper));
    }
    (folding, counts)
}

#[test]
fn the_page_s_bird_base_has_a_layer_order_after_every_operation() {
    let (folding, counts) = replayed();
    assert_eq!(counts.len(), 10);
    assert!(counts.iter().all(|&c| c >= 1), "orders after each operation: {counts:?}");
    layers_valid(&folding.sheet.paper).unwrap();
}

#[test]
fn turned_over_the_page_s_bird_base_petal_folds_its_back_flap() {
    let (mut folding, _) = replayed();
    petal_fold_back(&mut folding);
    let paper = &folding.sheet.paper;
    let extent = paper.pos.iter().fold(0.0f64, |m, p| m.max(p.x));
    assert!(orders(paper) >= 1);
    layers_valid(paper).unwrap();
    // The bird base: two corners of the sheet at each end of its long diagonal
    // (the legs' tips at the bottom corner, the petals' at the top).
    let corners = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    let at = |target: DVec3| {
        corners
            .iter()
            .filter(|&&c| {
                let v = paper.cp.iter().position(|p| p.distance(DVec2::from(c)) < 1e-6).unwrap();
                paper.pos[v].distance(target) < 1e-4
            })
            .count()
    };
    assert_eq!((at(DVec3::new(extent, 0.0, 0.0)), at(DVec3::new(0.0, extent, 0.0))), (2, 2));
}
