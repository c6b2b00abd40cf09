//! Collapsing by hand: from its precreases, the sheet folds flat along the
//! lines the motion needs — the preliminary (square) base from the two
//! diagonals and the two midlines, the waterbomb base from the diagonals and
//! one midline.

mod common;

use common::top_line;
use glam::{DVec2, DVec3};
use tsuru_core::collapses::collapses;
use tsuru_core::recording::{Folding, Gesture};

/// A sheet precreased from above: the diagonals as `diagonals` (+1 valley, −1 mountain), then each midline given.
fn precreased(diagonals: i8, midlines: &[([f64; 2], [f64; 2], i8)]) -> Folding {
    let mut folding = Folding::default();
    for (a, b) in [([0.0, 0.0], [1.0, 1.0]), ([1.0, 0.0], [0.0, 1.0])] {
        folding.commit(&Gesture::fold_line(top_line(a, b), diagonals)).unwrap();
    }
    for &(a, b, sense) in midlines {
        folding.commit(&Gesture::fold_line(top_line(a, b), sense)).unwrap();
    }
    folding.settle_finish();
    folding
}

fn vertex(folding: &Folding, cp: [f64; 2]) -> usize {
    folding.sheet.paper.cp.iter().position(|p| p.distance(DVec2::from(cp)) < 1e-9).unwrap()
}

#[test]
fn the_preliminary_base_collapses_from_four_precreases() {
    // Valley diagonals and mountain midlines, as seen from the white side.
    let mut folding = precreased(1, &[([0.5, 0.0], [0.5, 1.0], -1), ([0.0, 0.5], [1.0, 0.5], -1)]);
    let press = DVec3::new(0.95, 0.9, 0.0);
    let f = common::face_at(&folding.sheet, [0.95, 0.9]);
    let found = collapses(&folding.sheet.paper, f, press);
    // The press near the corner (1, 1) can land near (0, 0): six creases fold (both midlines and one
    // diagonal), the other diagonal stays unfolded: the square base. (Every other state found moves
    // fewer creases, or is the waterbomb-like state of all four diagonal halves, landing elsewhere.)
    // The press lands near the corner (0, 0) (the pressed face's corner (1, 1) goes there).
    let base = found.iter().find(|c| c.landing.length() < 0.15).expect("a collapse onto (0, 0)");
    assert_eq!(base.targets.len(), 6);
    folding.sheet.fold_creases(base.fixed, &base.targets).unwrap();
    let paper = &folding.sheet.paper;
    // Every corner at (0, 0), the centre where it was, all flat: a square of side ½.
    for corner in [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]] {
        assert!(paper.pos[vertex(&folding, corner)].distance(DVec3::ZERO) < 1e-9, "{corner:?}");
    }
    assert!(paper.pos[vertex(&folding, [0.5, 0.5])].distance(DVec3::new(0.5, 0.5, 0.0)) < 1e-9);
    assert!(folding.sheet.max_spring_error() < 1e-9);
    for p in &paper.pos {
        assert!(p.z.abs() < 1e-9 && p.x > -1e-9 && p.y > -1e-9 && p.x < 0.5 + 1e-9 && p.y < 0.5 + 1e-9, "{p}");
    }
}

#[test]
fn the_waterbomb_base_collapses_from_the_diagonals_and_one_midline() {
    // Mountain diagonals and a valley horizontal midline, seen from above.
    let mut folding = precreased(-1, &[([0.0, 0.5], [1.0, 0.5], 1)]);
    let press = DVec3::new(0.5, 0.95, 0.0);
    let f = common::face_at(&folding.sheet, [0.5, 0.95]);
    let found = collapses(&folding.sheet.paper, f, press);
    let base = found.iter().max_by_key(|c| c.targets.len()).unwrap();
    assert_eq!(base.targets.len(), 6);
    folding.sheet.fold_creases(base.fixed, &base.targets).unwrap();
    let paper = &folding.sheet.paper;
    // A triangle: the corners on the base line, two at each end, the centre at the apex.
    let centre = paper.pos[vertex(&folding, [0.5, 0.5])];
    let ends: Vec<DVec3> = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]].iter().map(|&c| paper.pos[vertex(&folding, c)]).collect();
    for p in &ends {
        assert!((p.y - ends[0].y).abs() < 1e-9, "{ends:?}");
    }
    assert!((centre.y - ends[0].y).abs() > 0.49);
    assert!(folding.sheet.max_spring_error() < 1e-9);
}

#[test]
fn a_sheet_without_precreases_has_nothing_to_collapse() {
    let mut folding = Folding::default();
    folding.commit(&Gesture::Crease(top_line([0.0, 0.0], [1.0, 1.0]))).unwrap();
    let f = common::face_at(&folding.sheet, [0.9, 0.1]);
    assert!(collapses(&folding.sheet.paper, f, DVec3::new(0.9, 0.1, 0.0)).is_empty());
}
