//! Reverse folds: the tip of a point of two layers beyond a line of creases
//! mirrored across it, in between its layers (inside) or round them
//! (outside), its spine turning over.

mod common;

use common::{face_at, top_line};
use glam::{DVec2, DVec3};
use tsuru_core::operation::{decode_log, encode_log, Operation};
use tsuru_core::recording::{Folding, Gesture};

fn corner(folding: &Folding, cp: [f64; 2]) -> DVec3 {
    let paper = &folding.sheet.paper;
    paper.pos[paper.cp.iter().position(|p| p.distance(DVec2::from(cp)) < 1e-12).unwrap()]
}

/// Plans and commits a reverse fold of the tip pressed near (0.95, 0.97); the signs of the line's two creases after.
fn reverse(folding: &mut Folding, outside: bool) -> Vec<f64> {
    let press = DVec3::new(0.95, 0.97, 0.0);
    let paper = &folding.sheet.paper;
    let f = (0..paper.faces.len() as u32).find(|&g| paper.face_contains_cp(g, paper.cp_of_world(g, press), 1e-9)).unwrap();
    let (hinges, _) = folding.hinges(f, press, false);
    let hinge = hinges.iter().find(|h| h.line.direction.dot(DVec3::new(-1.0, 1.0, 0.0).normalize()).abs() > 1.0 - 1e-9).unwrap();
    let op = folding.plan_reverse_fold(f, hinge.edge, outside).unwrap();
    assert!(matches!(op, Operation::ReverseFold { outside: o, .. } if o == outside));
    assert_eq!(decode_log(&encode_log(std::slice::from_ref(&op))).unwrap(), vec![op.clone()]);
    // Frames on the way, and the paper untouched by them.
    let before = folding.sheet.paper.pos.clone();
    let half = folding.collapse_frame(&op, 0.5).unwrap();
    assert_ne!(half, before);
    assert_eq!(folding.sheet.paper.pos, before);
    folding.commit(&Gesture::Recorded(op)).unwrap();
    folding.settle_finish();
    let paper = &folding.sheet.paper;
    hinge.line.creases.iter().map(|&e| paper.edges[e as usize].fold_angle.signum()).collect()
}

#[test]
fn an_inside_reverse_fold_turns_the_tip_in_between_the_layers_and_its_spine_over() {
    let mut folding = common::point_with_line();
    let spine_before: Vec<f64> = spine_angles(&folding);
    let senses = reverse(&mut folding, false);
    // The tip's corner (1, 1) is mirrored across x + y = 1.6, onto (0.6, 0.6), and the model is flat.
    assert!(corner(&folding, [1.0, 1.0]).distance(DVec3::new(0.6, 0.6, 0.0)) < 1e-6);
    assert!(folding.sheet.max_spring_error() < 1e-9);
    for p in &folding.sheet.paper.pos {
        assert!(p.z.abs() < 1e-9);
    }
    // Both layers fold the same way about the line, seen from their own fronts (they face opposite
    // ways), so that at the spine's vertex Maekawa holds: three of one sense, one of the other.
    assert_eq!(senses.len(), 2);
    assert_eq!(senses[0], senses[1]);
    // The spine, split where the line meets it: the part in the tip turned over, the rest as it was.
    let spine_after = spine_angles(&folding);
    assert_eq!(spine_before.len(), 2);
    let flipped = spine_before.iter().zip(&spine_after).filter(|(b, a)| (*a + *b).abs() < 1e-6 && b.abs() > 3.0).count();
    let kept = spine_before.iter().zip(&spine_after).filter(|(b, a)| (*a - *b).abs() < 1e-6).count();
    assert_eq!((flipped, kept), (1, 1), "{spine_before:?} {spine_after:?}");
}

#[test]
fn an_outside_reverse_fold_lands_on_the_same_place_with_the_line_folded_the_other_way() {
    let mut inside = common::point_with_line();
    let mut outside = common::point_with_line();
    let senses_inside = reverse(&mut inside, false);
    let senses_outside = reverse(&mut outside, true);
    assert!(corner(&outside, [1.0, 1.0]).distance(DVec3::new(0.6, 0.6, 0.0)) < 1e-6);
    assert_eq!(senses_outside, senses_inside.iter().map(|s| -s).collect::<Vec<_>>());
}

/// Heights in the stack (along +z) of: the layer that was on top, the tip's two layers, the layer below.
fn stack(folding: &Folding) -> (i32, [i32; 2], i32) {
    let paper = &folding.sheet.paper;
    let height = |g: u32| paper.faces[g as usize].layer * paper.face_normal(g).z.signum() as i32;
    let faces: Vec<u32> = (0..paper.faces.len() as u32).collect();
    let centre = |g: u32| paper.face_cp_centroid(g);
    let tip: Vec<i32> = faces.iter().filter(|&&g| centre(g).x + centre(g).y > 1.6).map(|&g| height(g)).collect();
    let top = faces.iter().find(|&&g| centre(g).x + centre(g).y < 1.6 && centre(g).y < centre(g).x).map(|&g| height(g)).unwrap();
    let below = faces.iter().find(|&&g| centre(g).x + centre(g).y < 1.6 && centre(g).y > centre(g).x).map(|&g| height(g)).unwrap();
    (top, [tip[0], tip[1]], below)
}

#[test]
fn the_tip_goes_in_between_the_layers_inside_and_round_them_outside() {
    let mut inside = common::point_with_line();
    reverse(&mut inside, false);
    let (top, tip, below) = stack(&inside);
    assert!(top > below);
    assert!(tip.iter().all(|&h| h < top && h > below), "inside: {top} {tip:?} {below}");
    let mut outside = common::point_with_line();
    reverse(&mut outside, true);
    let (top, tip, below) = stack(&outside);
    assert!(tip.iter().any(|&h| h > top) && tip.iter().any(|&h| h < below), "outside: {top} {tip:?} {below}");
}

#[test]
fn a_flap_of_one_layer_cannot_be_reverse_folded() {
    let mut folding = Folding::default();
    folding.commit(&Gesture::Crease(top_line([0.0, 0.5], [1.0, 0.5]))).unwrap();
    let f = face_at(&folding.sheet, [0.5, 0.9]);
    let edge = folding.hinges(f, DVec3::new(0.5, 0.9, 0.0), false).0[0].edge;
    let error = folding.plan_reverse_fold(f, edge, false).unwrap_err();
    assert_eq!(error.reason, "one-layer");
}

/// The fold angles of the folded creases along the diagonal (the spine).
fn spine_angles(folding: &Folding) -> Vec<f64> {
    let paper = &folding.sheet.paper;
    paper
        .edges
        .iter()
        .filter(|e| e.is_crease() && (paper.cp[e.a as usize].x - paper.cp[e.a as usize].y).abs() < 1e-9 && (paper.cp[e.b as usize].x - paper.cp[e.b as usize].y).abs() < 1e-9)
        .map(|e| e.fold_angle)
        .collect()
}
