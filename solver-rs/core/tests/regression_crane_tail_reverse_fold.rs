//! The crane's tail, inside-reverse-folded on the narrowed bird base (the
//! gallery crane's first 18 steps), was refused as "cannot lie flat". Two
//! causes: `hinges::reverse_fold_targets` turned over every folded crease
//! of the tip, the narrowing folds within each half of the leg too (only
//! the spine joining the halves turns over: each half turns as one), and
//! `collapses::is_flat_state`'s walks had to agree within 1e-7, while
//! reflections across the eight layers round the leg's point land its
//! corner 1e-5 apart on a hand-folded (spring-settled) model. The plan now
//! drives exactly the creases, to exactly the angles, of the gallery's own
//! collapse for that step.

use glam::DVec2;
use tsuru_core::hinges::{crease_at_cp, line_of, reverse_fold_targets};
use tsuru_core::model::distance_to_segment;
use tsuru_core::operation::{Operation, GRID};
use tsuru_core::recording::{Folding, Gesture};

fn grid(v: &serde_json::Value) -> Vec<i64> {
    v.as_array().unwrap().iter().map(|x| (x.as_f64().unwrap() * GRID).round() as i64).collect()
}

fn segments(v: &serde_json::Value) -> Vec<[i64; 4]> {
    grid(v).chunks(4).map(|c| [c[0], c[1], c[2], c[3]]).collect()
}

fn angles(op: &serde_json::Value) -> Vec<i64> {
    op["angles"].as_array().unwrap().iter().map(|a| a.as_i64().unwrap()).collect()
}

/// A gallery step's operation (JSON as in public/gallery/): creases and collapses.
fn operation(op: &serde_json::Value) -> Operation {
    match op["kind"].as_str().unwrap() {
        "crease" => Operation::Crease { segments: segments(&op["segments"]) },
        "collapse" => {
            let face = grid(&op["face"]);
            Operation::Collapse { face: [face[0], face[1]], segments: segments(&op["segments"]), angles: angles(op) }
        }
        kind => panic!("a gallery step of kind {kind}"),
    }
}

#[test]
fn the_narrowed_legs_tail_reverse_folds_inside_flat_as_the_gallery_collapses_it() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../public/gallery/crane.json")).unwrap();
    let json: serde_json::Value = serde_json::from_str(&text).unwrap();
    let steps = json["steps"].as_array().unwrap();
    assert_eq!(steps[17]["caption"], "Crease the tail");
    assert_eq!(steps[19]["caption"], "Inside-reverse-fold the tail up");
    let mut folding = Folding::default();
    for step in &steps[..18] {
        folding.commit(&Gesture::Recorded(operation(&step["operation"]))).unwrap();
        folding.settle_finish();
    }
    let paper = &folding.sheet.paper;
    // The tail's line (a crease of it at the middle of one of its segments), and a face of the leg's point beyond it.
    let e = crease_at_cp(paper, (DVec2::new(1.0, 0.479_463_577_270_507_8) + DVec2::new(0.909_455_299_377_441_4, 0.455_202_102_661_132_8)) / 2.0).unwrap();
    let line = line_of(paper, e).unwrap();
    let f = paper.face_at_cp(DVec2::new(0.97, 0.02)).unwrap();
    let (_, targets) = reverse_fold_targets(paper, f, &line, false).unwrap_or_else(|e| panic!("planned flat: {e}"));
    // The gallery's collapse of the same step: each crease it drives, to its angle, and no other.
    let gallery = &steps[19]["operation"];
    let driven: Vec<([i64; 4], i64)> = segments(&gallery["segments"]).into_iter().zip(angles(gallery)).collect();
    assert_eq!(targets.len(), driven.len());
    for &(e, angle) in &targets {
        let edge = &paper.edges[e as usize];
        let middle = (paper.cp[edge.a as usize] + paper.cp[edge.b as usize]) / 2.0;
        let (_, expected) = driven
            .iter()
            .find(|(s, _)| distance_to_segment(middle, DVec2::new(s[0] as f64, s[1] as f64) / GRID, DVec2::new(s[2] as f64, s[3] as f64) / GRID) < 1e-6)
            .unwrap_or_else(|| panic!("crease {e} at {middle:?} is not one the gallery drives"));
        assert_eq!((angle.to_degrees() * 100.0).round() as i64, *expected, "crease {e} at {middle:?}");
    }
}
