//! The same operations give bit-identical positions: a fixed sequence is
//! folded twice and its positions hashed, and the hash is pinned.

mod common;

use std::f64::consts::PI;

use common::*;
use glam::{DVec2, DVec3};
use tsuru_core::Sheet;

fn first_half() -> Sheet {
    let mut sheet = Sheet::default();
    sheet.crease(&top_line([0.0, 0.0], [1.0, 1.0])).unwrap();
    let f = face_at(&sheet, [0.1, 0.9]);
    let e = sheet.axis_for_cp(f, DVec2::new(0.1, 0.9)).unwrap();
    sheet.rotate_face(f, e, PI, 5f64.to_radians()).unwrap();
    sheet
}

fn fixed_sequence() -> Sheet {
    second_half(first_half())
}

fn second_half(mut sheet: Sheet) -> Sheet {
    sheet.crease(&top_line([1.0, 0.0], [0.5, 0.5])).unwrap();
    sheet.crease(&top_line([0.0, 0.3], [1.0, 0.35])).unwrap();
    let f = sheet.paper.face_at_cp(DVec2::new(0.9, 0.05)).unwrap();
    let e = sheet.axis_for_cp(f, DVec2::new(0.95, 0.02)).unwrap();
    sheet.rotate_face(f, e, 2.0, 5f64.to_radians()).unwrap();
    sheet.squash(DVec3::new(0.1, 0.2, -1.0), DVec3::ZERO, 0.5).unwrap();
    sheet.relax(1000, 1e-6);
    sheet
}

/// FNV-1a over the bits of every coordinate.
fn hash(sheet: &Sheet) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for p in &sheet.paper.pos {
        for x in [p.x, p.y, p.z] {
            for byte in x.to_bits().to_le_bytes() {
                h ^= u64::from(byte);
                h = h.wrapping_mul(0x100000001b3);
            }
        }
    }
    h
}

#[test]
fn the_same_operations_give_the_same_bits() {
    let (a, b) = (fixed_sequence(), fixed_sequence());
    assert_eq!(a.paper, b.paper);
    check_invariants(&a.paper);
    // Pinned on x86_64; a change here means the solver's output changed:
    // replays and share links of earlier builds would no longer agree.
    assert_eq!(hash(&a), PINNED, "hash {:#018x}", hash(&a));
}

#[test]
fn a_model_restored_from_its_snapshot_continues_bit_identically() {
    let live = first_half();
    let restored = Sheet::new(tsuru_core::snapshot::decode(&tsuru_core::snapshot::encode(&live.paper)).unwrap());
    assert_eq!(second_half(live).paper, second_half(restored).paper);
}

const PINNED: u64 = 0xe103c11f80464eb9;

/// A snapshot decodes to the paper it was taken of, every field, bit for
/// bit (a commit goes back to the paper before its gesture without decoding
/// its snapshot: `Folding::decoded`), at every state of the page's bird
/// base and of the sequence above.
#[test]
fn every_state_decodes_from_its_snapshot_to_itself() {
    use tsuru_core::recording::{Folding, Gesture};
    let bytes = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/bird-base-e2e.bin")).unwrap();
    let mut folding = Folding::default();
    let mut states = vec![folding.sheet.paper.clone()];
    for op in tsuru_core::operation::decode_log(&bytes).unwrap() {
        folding.commit(&Gesture::Recorded(op)).unwrap();
        states.push(folding.sheet.paper.clone());
        folding.settle_finish();
        states.push(folding.sheet.paper.clone());
    }
    states.push(fixed_sequence().paper);
    for (k, paper) in states.iter().enumerate() {
        let decoded = tsuru_core::snapshot::decode(&tsuru_core::snapshot::encode(paper)).unwrap();
        assert_eq!(&decoded, paper, "state {k}");
        // Bit for bit: the signs of zeros too.
        let bits = |p: &tsuru_core::Paper| p.pos.iter().flat_map(|v| [v.x, v.y, v.z]).chain(p.edges.iter().map(|e| e.fold_angle)).map(f64::to_bits).collect::<Vec<_>>();
        assert_eq!(bits(&decoded), bits(paper), "state {k}");
    }
}
