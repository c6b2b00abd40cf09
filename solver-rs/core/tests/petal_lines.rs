//! A petal fold pressed on a flap with no creases of its own: the kite
//! lines and the line across their ends are found from the flap (the
//! crane's step 4 without its three folds and unfolds), creased through
//! every layer as one step, and the petal fold is made on them.

mod common;

use common::{layers_valid, petal_press, top_face_at};
use glam::{DVec2, DVec3};
use tsuru_core::model::Paper;
use tsuru_core::operation::{CompoundKind, Operation};
use tsuru_core::recording::{Folding, Gesture};

/// Where the kite lines of the preliminary base meet its sides (world units).
const K: f64 = 0.207_106_781_186_547_5; // tan(π/8) / 2

/// Whether some crease of the paper lies along the world segment p–q, covering it.
fn creased_along(paper: &Paper, p: DVec2, q: DVec2) -> bool {
    let d = (q - p).normalize();
    let on = |x: DVec2| (x - p).perp_dot(d).abs() < 1e-6;
    let covered: f64 = paper
        .edges
        .iter()
        .filter(|e| e.is_crease())
        .map(|e| (paper.pos[e.a as usize].truncate(), paper.pos[e.b as usize].truncate()))
        .filter(|&(a, b)| on(a) && on(b))
        .map(|(a, b)| {
            let (s, t) = ((a - p).dot(d), (b - p).dot(d));
            (s.max(t).min(p.distance(q)) - s.min(t).max(0.0)).max(0.0)
        })
        .sum();
    // Every layer under the line has its crease: at least the length once.
    covered > p.distance(q) - 1e-6
}

#[test]
fn a_petal_fold_pressed_on_the_bare_preliminary_base_creases_the_kite_lines_and_the_top_line_first() {
    let mut folding = common::preliminary_base();
    let press = DVec2::new(0.1, 0.12);
    let f = top_face_at(&folding.sheet.paper, press);
    let gesture = folding.petal_lines(f, press.extend(0.0)).expect("the flap has no lines of its own: the petal's lines are found");
    let commit = folding.commit(&gesture).unwrap();
    // One step: a crease of every layer under the three lines.
    let Some(Operation::Crease { segments }) = commit.recorded else { panic!("a crease recorded: {:?}", commit.recorded) };
    assert!(segments.len() >= 6, "{} segments", segments.len());
    folding.settle_finish();
    let paper = &folding.sheet.paper;
    // The lines as the diagram has them: from the bottom corner (the origin) halving the angles between the
    // centre line and the edges, to the sides at K from the corner; and the line between their ends.
    for (p, q) in [([0.0, 0.0], [K, 0.5]), ([0.0, 0.0], [0.5, K]), ([K, 0.5], [0.5, K])] {
        assert!(creased_along(paper, DVec2::from(p), DVec2::from(q)), "creased from {p:?} to {q:?}");
    }
    // Nothing moved.
    assert!(paper.pos.iter().all(|p| p.z.abs() < 1e-9));
    // Now the flap has its lines: none are found again.
    let f = top_face_at(paper, press);
    assert!(folding.petal_lines(f, press.extend(0.0)).is_none());
    // And the petal fold is made on them as on lines drawn by hand: the bottom corner up to the diamond's tip.
    let (pressed, hinge) = petal_press(paper, press, |p: DVec3| (p.x + p.y - 0.5 - K).abs() < 1e-4);
    let op = folding.plan_compound_fold(CompoundKind::Petal, pressed, hinge).expect("a petal fold");
    folding.commit(&Gesture::Recorded(op)).unwrap();
    folding.settle_finish();
    let paper = &folding.sheet.paper;
    let corners = paper.cp.iter().enumerate().filter(|(_, c)| (c.x == 0.0 || c.x == 1.0) && (c.y == 0.0 || c.y == 1.0));
    let up: Vec<DVec3> = corners.map(|(v, _)| paper.pos[v]).filter(|p| p.distance(DVec3::new(0.5 + K, 0.5 + K, 0.0)) < 1e-5).collect();
    assert_eq!(up.len(), 1, "one corner of the sheet at the diamond's tip");
    layers_valid(paper).unwrap();
}

#[test]
fn a_flap_with_lines_of_its_own_or_a_model_in_3d_gets_none() {
    // The sheet with its diagonal and a line across creased, all flat: the flap (the whole sheet) has a
    // crease off the centre line through the corner nearest the press, a line the person drew.
    let mut folding = Folding::default();
    folding.commit(&Gesture::Crease(common::top_line([0.0, 0.0], [1.0, 1.0]))).unwrap();
    folding.commit(&Gesture::Crease(common::top_line([0.0, 0.6], [1.0, 0.6]))).unwrap();
    folding.settle_finish();
    let f = top_face_at(&folding.sheet.paper, DVec2::new(0.1, 0.05));
    assert!(folding.petal_lines(f, DVec3::new(0.1, 0.05, 0.0)).is_none(), "a crease off the centre line: the person's own");
    // A bare sheet: no centre line to fold the sides to.
    let bare = Folding::default();
    assert!(bare.petal_lines(0, DVec3::new(0.1, 0.05, 0.0)).is_none());
}

