//! Folding scenarios on the whole sheet: creases through every layer, the
//! axis rule, flat folds with their layer order, squash, snapshots.

mod common;

use std::f64::consts::PI;

use common::*;
use glam::{DVec2, DVec3};
use tsuru_core::model::Assignment;
use tsuru_core::springs::{reference_relax, relax, NewtonScratch, ReferenceDef, SolverDef};
use tsuru_core::{snapshot, Sheet};

fn diagonal_folded() -> Sheet {
    let mut sheet = Sheet::default();
    assert_eq!(sheet.crease(&top_line([0.0, 0.0], [1.0, 1.0])).unwrap().len(), 1);
    let flap = face_at(&sheet, [0.1, 0.9]);
    let axis = sheet.axis_for(flap, DVec3::new(0.1, 0.9, 0.0)).expect("an axis");
    // Fold the upper-left triangle over, towards the viewer (+z) and down.
    let edge = &sheet.paper.edges[axis as usize];
    let direction = sheet.paper.pos[edge.b as usize] - sheet.paper.pos[edge.a as usize];
    // Right-handed about the axis: positive lifts the face on the axis's left.
    let angle = if direction.dot(DVec3::new(1.0, 1.0, 0.0)) > 0.0 { PI } else { -PI };
    let report = sheet.rotate_face(flap, axis, angle, 5f64.to_radians()).unwrap();
    assert!(report.settled, "{report:?}");
    sheet
}

#[test]
fn the_square_is_one_face_four_vertices() {
    let sheet = Sheet::default();
    assert_eq!((sheet.paper.faces.len(), sheet.paper.vertex_count(), sheet.paper.crease_count()), (1, 4, 0));
    assert_eq!(sheet.network().len(), 6, "all pairs of the four corners");
    check_invariants(&sheet.paper);
}

#[test]
fn a_diagonal_reuses_the_corners() {
    let mut sheet = Sheet::default();
    let creases = sheet.crease(&top_line([0.0, 0.0], [1.0, 1.0])).unwrap();
    assert_eq!(creases.len(), 1);
    assert_eq!((sheet.paper.faces.len(), sheet.paper.vertex_count(), sheet.paper.crease_count()), (2, 4, 1));
    check_invariants(&sheet.paper);
}

#[test]
fn a_perspective_wedge_cuts_like_the_orthographic_one() {
    let mut sheet = Sheet::default();
    let eye = DVec3::new(0.3, 0.7, 2.5);
    assert_eq!(sheet.crease(&perspective_line(eye, [0.0, 0.5], [1.0, 0.5])).unwrap().len(), 1);
    check_invariants(&sheet.paper);
    let new: Vec<DVec2> = sheet.paper.cp[4..].to_vec();
    assert_eq!(new.len(), 2);
    for p in new {
        assert!((p.y - 0.5).abs() < 1e-12, "{p}");
    }
}

#[test]
fn a_line_along_an_edge_or_through_a_corner_changes_nothing() {
    let mut sheet = Sheet::default();
    let before = sheet.paper.clone();
    for (a, b) in [([0.0, 0.0], [1.0, 0.0]), ([-0.5, 0.5], [0.0, 1.0]), ([0.2, 0.0], [0.8, 0.0])] {
        assert!(sheet.crease(&top_line(a, b)).unwrap().is_empty(), "{a:?}-{b:?}");
        assert_eq!(sheet.paper, before);
    }
}

#[test]
fn a_line_that_ends_inside_a_face_does_not_cut_it() {
    let mut sheet = Sheet::default();
    assert!(sheet.crease(&top_line([0.0, 0.5], [0.6, 0.5])).unwrap().is_empty());
    assert_eq!(sheet.paper.faces.len(), 1);
}

#[test]
fn a_line_end_snapped_onto_an_edge_reaches_it() {
    let mut sheet = Sheet::default();
    // From the midpoint of the bottom edge to the midpoint of the top edge,
    // both ends exactly on the edges, as snapping puts them.
    assert_eq!(sheet.crease(&top_line([0.5, 0.0], [0.5, 1.0])).unwrap().len(), 1);
    check_invariants(&sheet.paper);
    // And a second line that stops exactly on that crease cuts one half only.
    assert_eq!(sheet.crease(&top_line([0.0, 0.25], [0.5, 0.25])).unwrap().len(), 1);
    check_invariants(&sheet.paper);
    assert_eq!(sheet.paper.faces.len(), 3);
}

#[test]
fn a_shared_edge_is_split_once() {
    let mut sheet = Sheet::default();
    sheet.crease(&top_line([0.5, 0.0], [0.5, 1.0])).unwrap();
    let vertices = sheet.paper.vertex_count();
    sheet.crease(&top_line([0.0, 0.3], [1.0, 0.3])).unwrap();
    // Two new border points and one on the shared crease: three, not four.
    assert_eq!(sheet.paper.vertex_count(), vertices + 3);
    assert_eq!(sheet.paper.faces.len(), 4);
    check_invariants(&sheet.paper);
}

#[test]
fn the_axis_is_the_crease_opposite_the_press() {
    let mut sheet = Sheet::default();
    sheet.crease(&top_line([0.5, 0.0], [0.5, 1.0])).unwrap();
    sheet.crease(&top_line([0.0, 0.5], [1.0, 0.5])).unwrap();
    let f = face_at(&sheet, [0.9, 0.9]);
    // Pressed near the right edge: the axis is the vertical crease x = 0.5.
    let e = sheet.axis_for_cp(f, DVec2::new(0.95, 0.75)).unwrap();
    let edge = &sheet.paper.edges[e as usize];
    assert_eq!((sheet.paper.cp[edge.a as usize].x, sheet.paper.cp[edge.b as usize].x), (0.5, 0.5));
    // Pressed near the top edge: the horizontal crease y = 0.5.
    let e = sheet.axis_for_cp(f, DVec2::new(0.75, 0.95)).unwrap();
    let edge = &sheet.paper.edges[e as usize];
    assert_eq!((sheet.paper.cp[edge.a as usize].y, sheet.paper.cp[edge.b as usize].y), (0.5, 0.5));
    // The same through a world point.
    assert_eq!(sheet.axis_for(f, DVec3::new(0.75, 0.95, 0.0)), Some(e));
    // A face with no crease has no axis.
    assert_eq!(Sheet::default().axis_for_cp(0, DVec2::new(0.5, 0.5)), None);
}

#[test]
fn folding_the_diagonal_lands_the_flap_flat_on_top() {
    let sheet = diagonal_folded();
    let paper = &sheet.paper;
    check_invariants(paper);
    assert!(sheet.max_spring_error() <= 1e-4);
    // Every vertex in the plane z = 0, the corner (0,1) on the corner (1,0).
    assert!(paper.pos.iter().all(|p| p.z.abs() < 1e-3), "{:?}", paper.pos);
    let corner = paper.cp.iter().position(|c| *c == DVec2::new(0.0, 1.0)).unwrap();
    assert!(paper.pos[corner].distance(DVec3::new(1.0, 0.0, 0.0)) < 1e-3, "{}", paper.pos[corner]);
    assert!((footprint_area(paper, 200) - 0.5).abs() < 0.02);
    // Folded towards the viewer: a valley seen from the front; the flap
    // (turned over, back up) is on top of the still face.
    let crease = paper.edges.iter().find(|e| e.is_crease()).unwrap();
    assert_eq!(crease.assignment(), Assignment::Valley);
    assert!((crease.fold_angle - PI).abs() < 1e-2, "{}", crease.fold_angle);
    let flap = face_at(&sheet, [0.1, 0.9]);
    let still = face_at(&sheet, [0.9, 0.1]);
    let world_offset = |f: u32| paper.faces[f as usize].layer as f64 * paper.face_normal(f).z;
    assert!(world_offset(flap) > world_offset(still), "flap on top");
    assert_eq!(tsuru_core::layers::face_orders(paper).len(), 1);
}

#[test]
fn folding_the_triangle_in_half_through_both_layers() {
    let mut sheet = diagonal_folded();
    // The right-angle corner (1,0) to the midpoint of the long edge.
    let creases = sheet.crease(&top_line([1.0, 0.0], [0.5, 0.5])).unwrap();
    assert_eq!(creases.len(), 2, "both layers");
    check_invariants(&sheet.paper);
    assert_eq!(sheet.paper.faces.len(), 4);
    // Press the top layer near the corner (1,1) of the folded triangle and
    // fold it over the line.
    let top = {
        let paper = &sheet.paper;
        (0..paper.faces.len() as u32)
            .filter(|&f| paper.faces[f as usize].vertices.iter().any(|&v| paper.pos[v as usize].distance(DVec3::new(1.0, 1.0, 0.0)) < 1e-3))
            .max_by_key(|&f| paper.faces[f as usize].layer * paper.face_normal(f).z.signum() as i32)
            .unwrap()
    };
    let press = DVec3::new(0.95, 0.9, 0.0);
    let axis = sheet.axis_for(top, press).unwrap();
    let edge = &sheet.paper.edges[axis as usize];
    let (a, b) = (sheet.paper.pos[edge.a as usize], sheet.paper.pos[edge.b as usize]);
    // Choose the sign that lifts the flap towards +z first.
    let lift = (b - a).cross(press - a).z;
    let angle = if lift > 0.0 { PI } else { -PI };
    let report = sheet.rotate_face(top, axis, angle, 5f64.to_radians()).unwrap();
    assert!(report.settled, "{report:?}");
    check_invariants(&sheet.paper);
    assert!(sheet.paper.pos.iter().all(|p| p.z.abs() < 2e-3), "flat");
    assert!((footprint_area(&sheet.paper, 200) - 0.25).abs() < 0.02, "{}", footprint_area(&sheet.paper, 200));
    // Four layers, all stacked, each pair ordered.
    assert_eq!(tsuru_core::layers::face_orders(&sheet.paper).len(), 6);
    let mut offsets: Vec<i32> = (0..4u32)
        .map(|f| sheet.paper.faces[f as usize].layer * sheet.paper.face_normal(f).z.round() as i32)
        .collect();
    offsets.sort();
    offsets.dedup();
    assert_eq!(offsets.len(), 4, "four distinct layers");
}

#[test]
fn a_crease_replays_from_its_crease_pattern_segments_through_every_layer() {
    let mut live = diagonal_folded();
    let mut replay = live.clone();
    let creases = live.crease(&top_line([1.0, 0.0], [0.5, 0.5])).unwrap();
    assert_eq!(creases.len(), 2);
    let again = replay.crease_along(&segments_of(&live.paper, &creases)).unwrap();
    assert_eq!(again.len(), 2);
    assert_eq!(structure(&replay.paper), structure(&live.paper));
    check_invariants(&replay.paper);
    // A segment along an existing edge, or outside the sheet, does nothing.
    let before = replay.paper.clone();
    let edge = &replay.paper.edges[again[0] as usize];
    let along = [replay.paper.cp[edge.a as usize], replay.paper.cp[edge.b as usize]];
    assert!(replay.crease_along(&[along, [DVec2::new(2.0, 2.0), DVec2::new(3.0, 3.0)]]).unwrap().is_empty());
    assert_eq!(replay.paper, before);
}

#[test]
fn a_fold_finds_its_axis_again_from_a_crease_pattern_point() {
    let mut sheet = Sheet::default();
    sheet.crease(&top_line([0.5, 0.0], [0.5, 1.0])).unwrap();
    let f = face_at(&sheet, [0.9, 0.5]);
    let e = sheet.paper.edge_of_face_at_cp(f, DVec2::new(0.5, 0.3)).unwrap();
    assert!(sheet.paper.edges[e as usize].is_crease());
    assert_eq!(Some(e), sheet.axis_for_cp(f, DVec2::new(0.9, 0.5)));
    assert_eq!(sheet.paper.edge_of_face_at_cp(f, DVec2::new(0.7, 0.5)), None);
    // A point a quantisation step off the crease still finds it.
    assert_eq!(sheet.paper.edge_of_face_at_cp(f, DVec2::new(0.5 + 1e-6, 0.3)), Some(e));
}

#[test]
fn squash_flattens_step_by_step() {
    let mut sheet = Sheet::default();
    sheet.crease(&top_line([0.5, 0.0], [0.5, 1.0])).unwrap();
    let f = face_at(&sheet, [0.9, 0.5]);
    let e = sheet.axis_for_cp(f, DVec2::new(0.9, 0.5)).unwrap();
    sheet.rotate_face(f, e, 60f64.to_radians(), 5f64.to_radians()).unwrap();
    let height = |s: &Sheet| s.paper.pos.iter().map(|p| p.z.abs()).fold(0.0, f64::max);
    let h0 = height(&sheet);
    assert!(h0 > 0.3);
    sheet.squash(DVec3::NEG_Z, DVec3::ZERO, 0.5).unwrap();
    sheet.relax(10_000, 1e-6);
    let h1 = height(&sheet);
    assert!(h1 < h0 && h1 > 0.0, "{h0} → {h1}");
    sheet.squash(DVec3::NEG_Z, DVec3::ZERO, 1.0).unwrap();
    sheet.relax(10_000, 1e-6);
    assert!(height(&sheet) < h1);
    assert!(sheet.max_spring_error() <= 1e-6);
}

#[test]
fn snapshots_restore_bit_identical_positions() {
    let sheet = diagonal_folded();
    let bytes = snapshot::encode(&sheet.paper);
    let restored = snapshot::decode(&bytes).unwrap();
    assert_eq!(restored, sheet.paper);
    for bad in [&bytes[..bytes.len() - 1], &bytes[..3], b"TSRU\x02\0\0\0".as_slice(), &[]] {
        assert!(snapshot::decode(bad).is_err());
    }
    let mut corrupt = bytes.clone();
    corrupt[20] ^= 0x7f; // inside the first position
    let _ = snapshot::decode(&corrupt); // any answer but a panic
    let mut lying = bytes.clone();
    lying[8..12].copy_from_slice(&u32::MAX.to_le_bytes()); // vertex count
    assert!(snapshot::decode(&lying).is_err());
}

#[test]
fn bad_arguments_are_refused_and_change_nothing() {
    let mut sheet = Sheet::default();
    sheet.crease(&top_line([0.0, 0.0], [1.0, 1.0])).unwrap();
    let before = sheet.paper.clone();
    assert!(sheet.crease(&top_line([0.3, 0.3], [0.3, 0.3])).unwrap().is_empty(), "zero length");
    assert!(sheet.crease(&top_line([f64::NAN, 0.0], [1.0, 1.0])).unwrap().is_empty(), "NaN");
    assert!(sheet.squash(DVec3::new(f64::NAN, 0.0, 1.0), DVec3::ZERO, 1.0).is_err());
    assert!(sheet.begin_rotation(7, 0).is_err());
    assert!(sheet.begin_rotation(0, 0).is_err(), "boundary edge is no axis");
    assert!(sheet.set_rotation(1.0).is_err(), "no rotation begun");
    assert_eq!(sheet.paper, before);
    let crease = sheet.paper.edges.iter().position(|e| e.is_crease()).unwrap() as u32;
    sheet.begin_rotation(0, crease).unwrap();
    assert!(sheet.set_rotation(f64::INFINITY).is_err());
    // A wild angle is just an angle: the solver stays finite.
    sheet.set_rotation(1e9).unwrap();
    sheet.relax(1000, 1e-4);
    assert!(sheet.paper.pos.iter().all(|p| p.is_finite()));
    sheet.end_rotation().unwrap();
}

#[test]
fn the_reference_and_production_integrators_agree() {
    let mut sheet = Sheet::default();
    sheet.crease(&top_line([0.5, 0.0], [0.5, 1.0])).unwrap();
    sheet.crease(&top_line([0.0, 0.5], [1.0, 0.5])).unwrap();
    let network = sheet.network().clone();
    // Perturb every vertex but one corner, kinematic, then relax both ways.
    let start: Vec<DVec3> = sheet
        .paper
        .pos
        .iter()
        .enumerate()
        .map(|(i, p)| *p + DVec3::new(0.0, 0.0, 0.05 * ((i * 7 % 5) as f64 - 2.0)))
        .collect();
    let mut mass = vec![1.0; start.len()];
    mass[0] = 0.0;
    let mut by_reference = start.clone();
    let r = reference_relax(&network, &mut by_reference, &mass, &ReferenceDef { tolerance: 1e-4, ..Default::default() });
    assert!(r.settled, "{r:?}");
    let mut by_production = start.clone();
    let p = relax(&network, &mut by_production, &mass, &SolverDef { tolerance: 1e-4, ..Default::default() }, &mut NewtonScratch::default());
    assert!(p.settled, "{p:?}");
    assert!(p.iterations < r.iterations, "{} vs {}", p.iterations, r.iterations);
    assert_eq!(by_production[0], start[0], "kinematic vertex untouched");
    assert_eq!(by_reference[0], start[0]);
}

#[test]
fn the_literal_reading_of_the_papers_equations_diverges() {
    // Explicit Euler with d scaling the force only (the literal reading) on a
    // stretched triangle: the energy grows. This is why `reference_relax`
    // attenuates the whole velocity.
    let mut sheet = Sheet::default();
    sheet.crease(&top_line([0.0, 0.0], [1.0, 1.0])).unwrap();
    let network = sheet.network().clone();
    let mut pos: Vec<DVec3> = sheet.paper.pos.iter().map(|p| *p * 1.3).collect();
    let mut vel = vec![DVec3::ZERO; pos.len()];
    for _ in 0..200 {
        let mut force = vec![DVec3::ZERO; pos.len()];
        for (&[i, j], &rest) in network.ends.iter().zip(&network.rest) {
            let r = pos[i as usize] - pos[j as usize];
            let f = r * (rest / r.length() - 1.0);
            force[i as usize] += f;
            force[j as usize] -= f;
        }
        for k in 0..pos.len() {
            let v_old = vel[k];
            vel[k] += force[k] * 0.2;
            pos[k] += v_old;
        }
    }
    let error = network.max_relative_error(&pos);
    assert!(!error.is_finite() || error > 1.0, "{error}");
}

/// The solver's innermost loop as the bench times it
/// (`springs::spring_products_probe`) computes JᵀJ p: its result is the
/// sum worked out here spring by spring, and the ceiling loop does as many
/// springs' worth of the same arithmetic.
#[test]
fn the_spring_loop_the_bench_times_computes_the_springs_products() {
    let mut folding = common::book_fold();
    for (a, b) in [([0.1, -1.0], [0.4, 2.0]), ([-1.0, 0.3], [2.0, 0.7])] {
        folding.commit(&tsuru_core::recording::Gesture::Crease(common::top_line(a, b))).unwrap();
    }
    folding.settle_finish();
    let (network, pos) = (folding.sheet.network(), &folding.sheet.paper.pos);
    assert!(network.len() > 20);
    let p = |v: usize| DVec3::new(1.0, 0.5, 0.25) / (v as f64 + 1.0);
    let mut ap = vec![DVec3::ZERO; pos.len()];
    for &[i, j] in &network.ends {
        let (i, j) = (i as usize, j as usize);
        let a = (pos[i] - pos[j]).normalize();
        let w = a.dot(p(i) - p(j));
        ap[i] += 2.0 * a * w;
        ap[j] -= 2.0 * a * w;
    }
    let expected: f64 = ap.iter().enumerate().map(|(v, a)| (v as f64 + 1.0) * (a.x + 2.0 * a.y + 3.0 * a.z)).sum();
    let timed = tsuru_core::springs::spring_products_probe(network, pos, 2, false);
    assert!(expected.abs() > 1e-3 && (timed - expected).abs() <= 1e-9 * expected.abs(), "{timed} against {expected}");
    assert!(tsuru_core::springs::spring_products_probe(network, pos, 2, true).is_finite());
}

#[test]
fn a_flap_turned_rigidly_keeps_every_crease_at_the_angle_its_faces_make() {
    // Folded in half, creased through both layers twice, the lifted flap
    // beyond one of the lines turned in frames: during the turn only the
    // hinges' angles are measured again, and every crease must still read
    // what its two faces make.
    let mut folding = book_fold();
    for (a, b) in [([0.3, -0.01], [0.3, 1.01]), ([-0.01, 0.35], [1.01, 0.45])] {
        folding.commit(&tsuru_core::recording::Gesture::Crease(top_line(a, b))).unwrap();
        folding.settle_finish();
    }
    let at = DVec3::new(0.15, 0.7, 0.0);
    let f = top_face_at(&folding.sheet.paper, at.truncate());
    let (hinges, _) = folding.hinges(f, at, false);
    let hinge = hinges.iter().find(|h| h.line.distance(DVec3::new(0.3, 0.5, 0.0)) < 1e-4).expect("the line x = 0.3");
    folding.begin_hinge_rotation(f, hinge.edge, tsuru_core::hinges::Layers::Lifted, true).unwrap();
    let sign = tsuru_core::hinges::towards_viewer_sign(&folding.sheet.paper, hinge.edge, at);
    let mut changed = 0;
    let start: Vec<f64> = folding.sheet.paper.edges.iter().map(|e| e.fold_angle).collect();
    for degrees in (15..=165).step_by(15) {
        folding.set_rotation(sign * f64::from(degrees).to_radians()).unwrap();
        folding.settle_step();
        let mut measured = folding.sheet.paper.clone();
        measured.update_fold_angles();
        for (e, (live, all)) in folding.sheet.paper.edges.iter().zip(&measured.edges).enumerate() {
            assert!((live.fold_angle - all.fold_angle).abs() < 1e-9, "crease {e} at {degrees}°: {} against {}", live.fold_angle, all.fold_angle);
            assert_eq!(live.sense, all.sense, "crease {e} at {degrees}°");
        }
        changed = folding.sheet.paper.edges.iter().zip(&start).filter(|(e, &a)| (e.fold_angle - a).abs() > 0.1).count();
    }
    // The hinge's creases (one per layer) turned with the flap; the rest did not.
    assert!(changed >= 2, "{changed} creases turned");
    assert!(changed < folding.sheet.paper.crease_count(), "{changed} creases turned");
}
