//! Precreases: a fold line made as paper is folded and unfolded, each crease
//! keeping the sense it was given (valley or mountain, as the viewer saw it).

mod common;

use common::{top_line, turn_flap};
use glam::DVec3;
use tsuru_core::hinges::Layers;
use tsuru_core::model::Assignment;
use tsuru_core::operation::{decode_log, encode_log, Operation};
use tsuru_core::recording::{apply, Folding, Gesture};
use tsuru_core::sheet::Sheet;
use tsuru_core::snapshot;

fn senses(folding: &Folding) -> Vec<i8> {
    folding.sheet.paper.edges.iter().filter(|e| e.is_crease()).map(|e| e.sense).collect()
}

#[test]
fn a_valley_precrease_is_flat_and_keeps_its_sense() {
    let mut folding = Folding::default();
    let commit = folding.commit(&Gesture::fold_line(top_line([0.0, 0.0], [1.0, 1.0]), 1)).unwrap();
    let Some(Operation::Precrease { segments, valley: true }) = &commit.recorded else { panic!("{:?}", commit.recorded) };
    assert_eq!(segments.len(), 1);
    assert_eq!(senses(&folding), vec![1]);
    let crease = folding.sheet.paper.edges.iter().find(|e| e.is_crease()).unwrap();
    assert_eq!(crease.assignment(), Assignment::Flat);
    // A mountain precrease crossing it: both of its halves are mountains, the diagonal's halves stay valleys.
    folding.commit(&Gesture::fold_line(top_line([1.0, 0.0], [0.0, 1.0]), -1)).unwrap();
    let mut all = senses(&folding);
    all.sort_unstable();
    assert_eq!(all, vec![-1, -1, 1, 1]);
}

#[test]
fn through_a_book_fold_the_turned_layer_gets_the_other_paper_sense() {
    let mut folding = Folding::default();
    folding.commit(&Gesture::Crease(top_line([0.0, 0.5], [1.0, 0.5]))).unwrap();
    folding.settle_finish();
    let f = (0..2).find(|&g| folding.sheet.paper.face_centroid(g).y > 0.5).unwrap();
    let press = DVec3::new(0.5, 0.9, 0.0);
    let edge = folding.hinges(f, press, false).0[0].edge;
    turn_flap(&mut folding, f, edge, Layers::Lifted, press, std::f64::consts::PI);
    // A valley precrease, seen from above, through both layers.
    folding.commit(&Gesture::fold_line(top_line([0.5, 0.0], [0.5, 0.5]), 1)).unwrap();
    let paper = &folding.sheet.paper;
    // The new creases, along x = 0.5 (the book fold's own crease remembers its fold too).
    let new: Vec<_> = paper
        .edges
        .iter()
        .filter(|e| e.is_crease() && (paper.cp[e.a as usize].x - 0.5).abs() < 1e-9 && (paper.cp[e.b as usize].x - 0.5).abs() < 1e-9)
        .collect();
    assert_eq!(new.len(), 2);
    for e in new {
        let upper = paper.cp[e.a as usize].y + paper.cp[e.b as usize].y > 1.0;
        // The upper half of the sheet lies turned over on the lower: its front faces away.
        assert_eq!(e.sense, if upper { -1 } else { 1 });
    }
}

#[test]
fn a_crease_folded_and_unfolded_remembers_the_fold() {
    let mut folding = Folding::default();
    folding.commit(&Gesture::Crease(top_line([0.0, 0.5], [1.0, 0.5]))).unwrap();
    folding.settle_finish();
    let f = (0..2).find(|&g| folding.sheet.paper.face_centroid(g).y > 0.5).unwrap();
    let press = DVec3::new(0.5, 0.9, 0.0);
    let edge = folding.hinges(f, press, false).0[0].edge;
    let sign = tsuru_core::hinges::towards_viewer_sign(&folding.sheet.paper, edge, press);
    // Valley-folded, then turned back (the rotation's sign read once, before the fold).
    for angle in [std::f64::consts::PI, -std::f64::consts::PI] {
        folding.begin_hinge_rotation(f, edge, Layers::Lifted, true).unwrap();
        folding.set_rotation(sign * angle).unwrap();
        folding.end_rotation().unwrap();
        folding.settle_finish();
    }
    // Valley-folded and unfolded: flat, a valley precrease now.
    let crease = folding.sheet.paper.edges.iter().find(|e| e.is_crease()).unwrap();
    assert_eq!(crease.assignment(), Assignment::Flat);
    assert_eq!(crease.sense, 1);
}

#[test]
fn senses_survive_snapshots_replays_and_the_codec_and_old_snapshots_still_open() {
    let mut folding = Folding::default();
    let op = folding.commit(&Gesture::fold_line(top_line([0.0, 0.5], [1.0, 0.5]), -1)).unwrap().recorded.unwrap();
    let bytes = snapshot::encode(&folding.sheet.paper);
    assert_eq!(snapshot::decode(&bytes).unwrap(), folding.sheet.paper);
    assert_eq!(decode_log(&encode_log(std::slice::from_ref(&op))).unwrap(), vec![op.clone()]);
    let mut replayed = Sheet::default();
    apply(&mut replayed, &op).unwrap();
    assert_eq!(replayed.paper.edges.iter().filter(|e| e.sense == -1).count(), 1);
    // A version 1 snapshot: no sense byte per edge.
    let mut old = b"TSRU".to_vec();
    old.extend_from_slice(&1u32.to_le_bytes());
    let fresh = snapshot::encode(&Sheet::default().paper);
    let body = &fresh[8..];
    let (counts, rest) = body.split_at(12);
    old.extend_from_slice(counts);
    // Four vertices of 40 bytes, then four edges of 24 bytes and one sense byte each.
    let (vertices, rest) = rest.split_at(4 * 40);
    old.extend_from_slice(vertices);
    let mut rest = rest;
    for _ in 0..4 {
        let (edge, after) = rest.split_at(24);
        old.extend_from_slice(edge);
        rest = &after[1..];
    }
    old.extend_from_slice(rest);
    assert_eq!(snapshot::decode(&old).unwrap(), Sheet::default().paper);
}
