//! Collapses (`Sheet::fold_creases`): several creases driven to their fold
//! angles together, every face put where the angles take it.

mod common;

use std::f64::consts::PI;

use common::*;
use glam::{DVec2, DVec3};
use proptest::prelude::*;
use tsuru_core::kinematics::creases_on_segment;
use tsuru_core::model::Assignment;
use tsuru_core::{Sheet, SheetError};

/// The unit square creased along both diagonals and both centre lines.
fn waterbomb_creases() -> Sheet {
    let mut sheet = Sheet::default();
    for (a, b) in [
        ([0.0, 0.0], [1.0, 1.0]),
        ([1.0, 0.0], [0.0, 1.0]),
        ([0.0, 0.5], [1.0, 0.5]),
        ([0.5, 0.0], [0.5, 1.0]),
    ] {
        sheet.crease(&top_line(a, b)).unwrap();
    }
    sheet
}

fn targets(sheet: &Sheet, lines: &[([f64; 4], f64)]) -> Vec<(u32, f64)> {
    lines
        .iter()
        .flat_map(|&([x0, y0, x1, y1], angle)| {
            creases_on_segment(&sheet.paper, DVec2::new(x0, y0), DVec2::new(x1, y1))
                .into_iter()
                .map(move |e| (e, angle))
        })
        .collect()
}

/// The faces over world point (x, y), top first (by layer along +z).
fn stack(sheet: &Sheet, x: f64, y: f64) -> Vec<DVec2> {
    let paper = &sheet.paper;
    let mut over: Vec<(i32, DVec2)> = (0..paper.faces.len() as u32)
        .filter(|&f| {
            let face = &paper.faces[f as usize];
            let n = face.vertices.len();
            let turns: Vec<f64> = (0..n)
                .map(|k| {
                    let a = paper.pos[face.vertices[k] as usize].truncate();
                    let b = paper.pos[face.vertices[(k + 1) % n] as usize].truncate();
                    (b - a).perp_dot(DVec2::new(x, y) - a)
                })
                .collect();
            turns.iter().all(|&t| t > 1e-9) || turns.iter().all(|&t| t < -1e-9)
        })
        .map(|f| {
            let up = paper.face_normal(f).z.signum() as i32;
            (
                paper.faces[f as usize].layer * up,
                paper.face_cp_centroid(f),
            )
        })
        .collect();
    over.sort_by_key(|o| std::cmp::Reverse(o.0));
    over.into_iter().map(|(_, c)| c).collect()
}

#[test]
fn a_waterbomb_collapse_lands_exactly_flat_in_four_ordered_layers() {
    let mut sheet = waterbomb_creases();
    let fixed = face_at(&sheet, [0.35, 0.15]);
    let before = sheet.paper.clone();
    let lines = [
        ([0.0, 0.0, 1.0, 1.0], -PI),
        ([1.0, 0.0, 0.0, 1.0], -PI),
        ([0.0, 0.5, 1.0, 0.5], PI),
    ];
    let targets = targets(&sheet, &lines);
    assert_eq!(
        targets.len(),
        6,
        "both diagonals and the horizontal centre line, in halves"
    );
    sheet.fold_creases(fixed, &targets).unwrap();
    check_invariants(&sheet.paper);
    // Exact: no spring has to give.
    assert!(
        sheet.max_spring_error() < 1e-12,
        "spring error {}",
        sheet.max_spring_error()
    );
    // The faces of the front triangle (below both diagonals) did not move.
    for (v, (p, q)) in sheet.paper.pos.iter().zip(&before.pos).enumerate() {
        let c = sheet.paper.cp[v];
        if c.y <= c.x.min(1.0 - c.x) + 1e-12 {
            assert!(p.distance(*q) < 1e-12, "vertex at {c} moved");
        }
    }
    // Flat, a right triangle of a quarter of the sheet.
    assert!(sheet.paper.pos.iter().all(|p| p.z.abs() < 1e-12));
    assert!((footprint_area(&sheet.paper, 400) - 0.25).abs() < 0.01);
    let corners: Vec<DVec3> = [[0.0, 1.0], [1.0, 1.0], [0.0, 0.5], [1.0, 0.5]]
        .iter()
        .map(|&[u, v]| {
            sheet.paper.pos[sheet
                .paper
                .cp
                .iter()
                .position(|c| c.distance(DVec2::new(u, v)) < 1e-12)
                .unwrap()]
        })
        .collect();
    for (got, want) in corners
        .iter()
        .zip([[0.0, 0.0], [1.0, 0.0], [0.5, 0.0], [0.5, 0.0]])
    {
        assert!(
            got.truncate().distance(DVec2::from(want)) < 1e-12,
            "{got} should be at {want:?}"
        );
    }
    // The fold angles are the targets, exactly; the vertical line stays flat.
    for &(e, angle) in &targets {
        assert_eq!(sheet.paper.edges[e as usize].fold_angle, angle);
    }
    let vertical = creases_on_segment(&sheet.paper, DVec2::new(0.5, 0.0), DVec2::new(0.5, 1.0));
    assert!(vertical
        .iter()
        .all(|&e| sheet.paper.edges[e as usize].assignment() == Assignment::Flat));
    // Four layers at a point of the left half, in folding order: the front,
    // the left side's lower then upper half, the back.
    let order = stack(&sheet, 0.3, 0.1);
    let expected = [
        [1.0 / 3.0, 1.0 / 6.0],
        [1.0 / 6.0, 1.0 / 3.0],
        [1.0 / 6.0, 2.0 / 3.0],
        [1.0 / 3.0, 5.0 / 6.0],
    ];
    assert_eq!(order.len(), 4);
    for (got, want) in order.iter().zip(expected) {
        assert!(got.distance(DVec2::from(want)) < 1e-9, "stack {order:?}");
    }
}

#[test]
fn a_collapse_replays_bit_identically_and_from_a_snapshot() {
    let run = |mut sheet: Sheet| {
        let lines = [
            ([0.0, 0.0, 1.0, 1.0], PI),
            ([1.0, 0.0, 0.0, 1.0], PI),
            ([0.5, 0.0, 0.5, 1.0], -PI),
        ];
        let targets = targets(&sheet, &lines);
        let fixed = face_at(&sheet, [0.15, 0.35]);
        sheet.fold_creases(fixed, &targets).unwrap();
        sheet
    };
    let live = waterbomb_creases();
    let restored = Sheet::new(
        tsuru_core::snapshot::decode(&tsuru_core::snapshot::encode(&live.paper)).unwrap(),
    );
    let (a, b, c) = (run(live.clone()), run(live), run(restored));
    assert_eq!(a.paper, b.paper);
    assert_eq!(a.paper, c.paper);
}

#[test]
fn angles_that_do_not_close_up_are_refused_and_change_nothing() {
    // Two creases at the centre folded and the other six flat: no rigid
    // state has that (a vertex needs at least three creases folded). Left
    // to the springs, it stayed stretched (issue 12: never committed).
    let mut sheet = waterbomb_creases();
    let before = sheet.paper.clone();
    let targets = targets(
        &sheet,
        &[
            ([0.0, 0.0, 0.5, 0.5], PI / 2.0),
            ([0.0, 0.5, 0.5, 0.5], PI / 2.0),
        ],
    );
    assert_eq!(targets.len(), 2);
    let error = sheet.fold_creases(face_at(&sheet, [0.35, 0.15]), &targets).unwrap_err();
    assert_eq!(error, tsuru_core::sheet::SheetError::Stretches);
    assert_eq!(sheet.paper, before);
}

#[test]
fn bad_collapses_are_refused_and_change_nothing() {
    let mut sheet = waterbomb_creases();
    let before = sheet.paper.clone();
    let fixed = face_at(&sheet, [0.35, 0.15]);
    let crease = targets(&sheet, &[([0.0, 0.0, 1.0, 1.0], PI)])[0].0;
    let boundary = sheet
        .paper
        .edges
        .iter()
        .position(|e| !e.is_crease())
        .unwrap() as u32;
    assert_eq!(
        sheet.fold_creases(999, &[(crease, PI)]),
        Err(SheetError::NoSuchFace)
    );
    assert_eq!(
        sheet.fold_creases(fixed, &[(999, PI)]),
        Err(SheetError::NoSuchEdge)
    );
    assert_eq!(
        sheet.fold_creases(fixed, &[(boundary, PI)]),
        Err(SheetError::NotAnAxis)
    );
    assert_eq!(
        sheet.fold_creases(fixed, &[(crease, f64::NAN)]),
        Err(SheetError::NotFinite)
    );
    assert_eq!(
        sheet.fold_creases(fixed, &[(crease, 4.0)]),
        Err(SheetError::NotFinite)
    );
    assert_eq!(sheet.paper, before);
}

/// Driving the one crease of a sheet cut by a line to any angle turns the
/// far side rigidly about that line by exactly that angle, and nothing
/// else; the crease reads back that angle. (The springs hold to 1e-10 of
/// length: a line passing within 1e-5 of a corner leaves a sliver whose
/// rounding is some 1e-12.)
fn one_crease_turns_its_side(x: f64, tilt: f64, degrees: f64) -> Result<(), TestCaseError> {
    let mut sheet = Sheet::default();
    let (a, b) = ([x - tilt * 0.5, -0.5], [x + tilt * 1.5, 1.5]);
    let creases = sheet.crease(&top_line(a, b)).unwrap();
    prop_assume!(creases.len() == 1);
    let e = creases[0];
    let edge = sheet.paper.edges[e as usize].clone();
    let fixed = edge.faces[0];
    let before = sheet.paper.clone();
    let angle = degrees.to_radians();
    sheet.fold_creases(fixed, &[(e, angle)]).unwrap();
    prop_assert!(sheet.max_spring_error() < 1e-10, "spring error {}", sheet.max_spring_error());
    prop_assert!((sheet.paper.edges[e as usize].fold_angle - angle).abs() < 1e-9);
    let (p, q) = (before.pos[edge.a as usize], before.pos[edge.b as usize]);
    let axis = (q - p).normalize();
    let fixed_vertices = &before.faces[fixed as usize].vertices;
    for v in 0..before.pos.len() {
        let was = before.pos[v];
        let now = sheet.paper.pos[v];
        if fixed_vertices.contains(&(v as u32)) {
            prop_assert!(now.distance(was) < 1e-12);
        } else {
            // Same distance from the axis, turned about it by |angle|.
            let (r0, r1) = ((was - p).reject_from_normalized(axis), (now - p).reject_from_normalized(axis));
            prop_assert!((r0.length() - r1.length()).abs() < 1e-12);
            prop_assert!(((was - p).dot(axis) - (now - p).dot(axis)).abs() < 1e-12);
            let turned = r0.angle_between(r1);
            prop_assert!((turned - angle.abs()).abs() < 1e-6, "turned {turned} for {angle}");
        }
    }
    // A valley lifts the far side towards the front (+z).
    let lifted = sheet.paper.pos.iter().map(|p| p.z).fold(f64::NEG_INFINITY, f64::max);
    let lowered = sheet.paper.pos.iter().map(|p| p.z).fold(f64::INFINITY, f64::min);
    if degrees > 1.0 && degrees < 179.0 {
        prop_assert!(lifted > 1e-6 && lowered > -1e-12);
    } else if degrees < -1.0 && degrees > -179.0 {
        prop_assert!(lowered < -1e-6 && lifted < 1e-12);
    }
    Ok(())
}

proptest! {
    #[test]
    fn one_crease_turns_its_side_rigidly(x in 0.1..0.9f64, tilt in -0.6..0.6f64, degrees in -180.0..180.0f64) {
        one_crease_turns_its_side(x, tilt, degrees)?;
    }
}

/// The case proptest found: the line passes some 1.2e-5 from a corner of the sheet, and the springs read 2.3e-12.
#[test]
fn one_crease_turns_its_side_rigidly_past_a_corner() {
    one_crease_turns_its_side(0.556479942659648, 0.44353304109860675, 54.438805107088065).unwrap();
}

/// The sheet folded in half (right half over the left), then creased
/// through both layers across the top left corner.
fn folded_in_half_with_a_corner_crease() -> Sheet {
    let mut sheet = Sheet::default();
    let half = sheet.crease(&top_line([0.5, -0.1], [0.5, 1.1])).unwrap();
    // A valley: the right half rises and lands on top, face down.
    sheet.fold_creases(face_at(&sheet, [0.25, 0.5]), &[(half[0], PI)]).unwrap();
    assert!(stack(&sheet, 0.25, 0.5)[0].x > 0.5, "the right half is on top");
    sheet.crease(&top_line([-0.1, 0.7], [0.4, 1.2])).unwrap();
    sheet
}

#[test]
fn a_corner_tucked_in_lands_between_the_layers_next_to_its_hinge() {
    let mut sheet = folded_in_half_with_a_corner_crease();
    // The top layer is the right half, face down; its corner (at crease-
    // pattern (0.95, 0.95), over world (0.05, 0.95)) folds towards its front,
    // down into the stack.
    let corner = face_at(&sheet, [0.95, 0.95]);
    let crease = *sheet.paper.faces[corner as usize]
        .edges
        .iter()
        .find(|&&e| sheet.paper.edges[e as usize].is_crease() && sheet.paper.edges[e as usize].fold_angle.abs() < 0.1)
        .unwrap();
    let still = face_at(&sheet, [0.25, 0.25]);
    let before = sheet.paper.clone();
    sheet.fold_creases(still, &[(crease, PI)]).unwrap();
    assert!(sheet.max_spring_error() < 1e-9);
    // Only the corner moved: every other face is exactly where it was.
    for (f, face) in sheet.paper.faces.iter().enumerate() {
        if f as u32 != corner {
            for &v in &face.vertices {
                if !sheet.paper.faces[corner as usize].vertices.contains(&v) {
                    assert_eq!(sheet.paper.pos[v as usize], before.pos[v as usize]);
                }
            }
        }
    }
    // Over a point of the corner's new place: the top layer, the corner,
    // then the bottom layer — not under the bottom layer, as thin paper
    // passing through the stack's plane would put it.
    let order = stack(&sheet, 0.15, 0.85);
    assert_eq!(order.len(), 3, "{order:?}");
    assert!(order[0].x > 0.5 && sheet.paper.face_at_cp(order[0]) != Some(corner), "top: the right half, {order:?}");
    assert_eq!(sheet.paper.face_at_cp(order[1]), Some(corner), "{order:?}");
    assert!(order[2].x < 0.5, "bottom: the left half, {order:?}");
}

#[test]
fn a_collapse_animates_from_where_the_paper_is_to_exactly_where_it_lands() {
    let mut sheet = waterbomb_creases();
    let lines = [
        ([0.0, 0.0, 1.0, 1.0], -PI),
        ([1.0, 0.0, 0.0, 1.0], -PI),
        ([0.0, 0.5, 1.0, 0.5], PI),
    ];
    let targets = targets(&sheet, &lines);
    let fixed = face_at(&sheet, [0.35, 0.15]);
    let before = sheet.paper.pos.clone();
    // t = 0 is the paper as it is; nothing is changed by asking.
    assert_eq!(sheet.collapse_positions(fixed, &targets, 0.0).unwrap(), before);
    let halfway = sheet.collapse_positions(fixed, &targets, 0.5).unwrap();
    assert_eq!(sheet.paper.pos, before);
    // Halfway the paper stands up off the table: some vertex is well out of the plane.
    assert!(halfway.iter().any(|p| p.z.abs() > 0.1), "halfway is not 3D");
    // Each face moves rigidly, and the springs take up where faces disagree:
    // an animation frame is paper, every edge within 1% of its rest length.
    let frame = sheet.collapse_frame(fixed, &targets, 0.5).unwrap();
    assert_eq!(sheet.paper.pos, before);
    for edge in &sheet.paper.edges {
        let (a, b) = (edge.a as usize, edge.b as usize);
        let rest = (sheet.paper.cp[a] - sheet.paper.cp[b]).length();
        assert!(((frame[a] - frame[b]).length() - rest).abs() < 1e-2 * rest, "edge {}-{} stretched", a, b);
    }
    // t = 1 is where the collapse itself puts the vertices.
    let end = sheet.collapse_positions(fixed, &targets, 1.0).unwrap();
    sheet.fold_creases(fixed, &targets).unwrap();
    assert_eq!(end, sheet.paper.pos);
}
