//! Crane steps 7–9 on the bird base the page folded by mouse
//! (tests/fixtures/bird-base-e2e.bin and the back's petal fold): the legs
//! narrowed by hinge folds on lines creased through every layer, as the
//! page makes them, then the tail's inside reverse fold.

mod common;

use common::{layers_valid, petal_fold_back, top_face_at, top_line, turn_flap};
use glam::{DVec2, DVec3};
use tsuru_core::hinges::Layers;
use tsuru_core::layer_order::{count_orders, flat_state_of};
use tsuru_core::model::Paper;
use tsuru_core::operation::decode_log;
use tsuru_core::recording::{Folding, Gesture};

fn bird_base() -> Folding {
    let bytes = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/bird-base-e2e.bin")).unwrap();
    let mut folding = Folding::default();
    for op in decode_log(&bytes).unwrap() {
        folding.commit(&Gesture::Recorded(op)).unwrap();
        folding.settle_finish();
    }
    petal_fold_back(&mut folding);
    folding
}

fn corner_at(paper: &Paper, c: [f64; 2]) -> DVec3 {
    let v = paper.cp.iter().position(|p| p.distance(DVec2::from(c)) < 1e-9).unwrap();
    paper.pos[v]
}

/// Maekawa at every interior vertex with flat-folded creases: the vertices (cp) where it fails.
fn maekawa_failures(paper: &Paper) -> Vec<(DVec2, i32, i32)> {
    let mut counts = vec![(0i32, 0i32); paper.cp.len()];
    for edge in &paper.edges {
        if !edge.is_crease() || edge.fold_angle.abs() < 179f64.to_radians() {
            continue;
        }
        for v in [edge.a, edge.b] {
            if edge.fold_angle > 0.0 {
                counts[v as usize].1 += 1;
            } else {
                counts[v as usize].0 += 1;
            }
        }
    }
    let interior = |p: DVec2| p.x > 1e-6 && p.x < 1.0 - 1e-6 && p.y > 1e-6 && p.y < 1.0 - 1e-6;
    counts
        .iter()
        .enumerate()
        .filter(|&(v, &(m, val))| interior(paper.cp[v]) && m + val > 0 && (m - val).abs() != 2)
        .map(|(v, &(m, val))| (paper.cp[v], m, val))
        .collect()
}

/// The paper lies flat, its layers in a valid order, Maekawa holding at every vertex.
fn check(stage: &str, paper: &Paper) {
    let state = flat_state_of(paper).unwrap_or_else(|| panic!("{stage}: flat"));
    assert!(count_orders(&state, 10).unwrap() >= 1, "{stage}: a layer order");
    layers_valid(paper).unwrap_or_else(|e| panic!("{stage}: layers as drawn: {e}"));
    assert_eq!(maekawa_failures(paper), vec![], "{stage}: Maekawa");
}

fn xy(p: DVec3) -> DVec2 {
    p.truncate()
}

fn mirror(p: DVec2, a: DVec2, b: DVec2) -> DVec2 {
    let u = (b - a).normalize();
    let foot = a + u * (p - a).dot(u);
    2.0 * foot - p
}

/// One narrowing fold on the side whose corner is `corner` (world): the
/// line from the bottom point `open` along the bisector of the angle between
/// the lower edge and the centre line, creased through every layer to the
/// diamond's upper edge (unless `crease` is false: the line is there), and
/// the flap near the corner turned towards the viewer about it, the lifted
/// layers along, as the page does. Returns the faces that turned.
fn narrow(folding: &mut Folding, open: DVec2, top: DVec2, corner: DVec2, other: DVec2, crease: bool) -> Vec<u32> {
    let d = (corner - open).normalize() + (top - open).normalize();
    let (e, w) = (top - corner, corner - open);
    let r = w.perp_dot(e) / d.perp_dot(e);
    let end = open + d * r;
    if crease {
        folding.commit(&Gesture::Crease(top_line(open.into(), end.into()))).unwrap();
        folding.settle_finish();
    }
    let press = (open.lerp(corner, 0.85)).lerp((corner + other) / 2.0, 0.04);
    let paper = &folding.sheet.paper;
    let f = top_face_at(paper, press);
    let (hinges, _) = folding.hinges(f, press.extend(0.0), false);
    let direction = (end - open).normalize().extend(0.0);
    let hinge = hinges
        .iter()
        .find(|h| h.line.direction.dot(direction).abs() > 1.0 - 1e-6 && h.line.distance(open.extend(0.0)) < 1e-4)
        .expect("the narrowing line is a hinge");
    let edge = hinge.edge;
    let moving = folding.moving_faces(f, edge, Layers::Lifted, true).unwrap();
    turn_flap(folding, f, edge, Layers::Lifted, press.extend(0.0), std::f64::consts::PI);
    moving
}

fn sides(paper: &Paper, open: DVec2, top: DVec2) -> (DVec2, DVec2) {
    let u = (top - open).normalize();
    let across = |p: DVec2| (p - open).perp_dot(u);
    let mut best = (DVec2::ZERO, DVec2::ZERO);
    let (mut lo, mut hi) = (0.0, 0.0);
    for p in &paper.pos {
        let a = across(xy(*p));
        if a > hi {
            hi = a;
            best.0 = xy(*p);
        }
        if a < lo {
            lo = a;
            best.1 = xy(*p);
        }
    }
    best
}

/// The vertices at the world point `p` (xy).
fn at_point(paper: &Paper, p: DVec2) -> usize {
    paper.pos.iter().filter(|q| xy(**q).distance(p) < 1e-6).count()
}

#[test]
fn the_page_s_bird_base_narrows_front_and_back_and_reverse_folds_neck_tail_and_head() {
    let mut folding = bird_base();
    check("bird base", &folding.sheet.paper);
    let paper = &folding.sheet.paper;
    // The legs' tips: the corners furthest from the sheet's centre; the petals' the nearest.
    let centre = corner_at(paper, [0.5, 0.5]);
    let corners = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    let far: Vec<f64> = corners.iter().map(|&c| corner_at(paper, c).distance(centre)).collect();
    let bottom = corners[(0..4).max_by(|&i, &j| far[i].total_cmp(&far[j])).unwrap()];
    let top_corner = corners[(0..4).min_by(|&i, &j| far[i].total_cmp(&far[j])).unwrap()];
    let (open, top) = (xy(corner_at(paper, bottom)), xy(corner_at(paper, top_corner)));
    let (c1, c2) = sides(paper, open, top);
    // Two layers of the sheet meet at each side corner: the front's and the back's.
    assert_eq!((at_point(paper, c1), at_point(paper, c2)), (2, 2));
    // Step 7 on the front: each fold turns the front flap of the leg alone (a lower edge of two layers),
    // the back's layer staying at the side corner.
    for (corner, other) in [(c1, c2), (c2, c1)] {
        let moving = narrow(&mut folding, open, top, corner, other, true);
        assert_eq!(moving.len(), 6, "the front flap's faces");
        check("front narrowed", &folding.sheet.paper);
        assert_eq!(at_point(&folding.sheet.paper, corner), 1, "the back's side corner stays");
    }
    folding.commit(&Gesture::TurnOver).unwrap();
    folding.settle_finish();
    let paper = &folding.sheet.paper;
    let (open, top) = (xy(corner_at(paper, bottom)), xy(corner_at(paper, top_corner)));
    let (c1, c2) = sides(paper, open, top);
    for (corner, other) in [(c1, c2), (c2, c1)] {
        narrow(&mut folding, open, top, corner, other, false);
        check("back narrowed", &folding.sheet.paper);
        assert_eq!(at_point(&folding.sheet.paper, corner), 0, "both side corners on the centre line");
    }
    // Step 8: the tail and the neck, each leg's point reverse-folded up between the layers.
    let mut neck = (DVec2::ZERO, DVec2::ZERO);
    for which in [1.0, -1.0] {
        neck = reverse_up(&mut folding, open, top, which);
        check("reverse folded", &folding.sheet.paper);
    }
    // The head: the neck's tip reverse-folded down.
    let (start, end) = neck;
    let tip = mirror(open, start, end);
    let base = (start + end) / 2.0;
    let u = (tip - base).normalize();
    let turn = std::f64::consts::FRAC_PI_2 + std::f64::consts::FRAC_PI_8;
    let d = DVec2::new(u.x * turn.cos() - u.y * turn.sin(), u.x * turn.sin() + u.y * turn.cos());
    let centre = tip.lerp(base, 1.0 / 6.0);
    let (a, b) = (centre - d * 0.08, centre + d * 0.08);
    folding.commit(&Gesture::Crease(top_line(a.into(), b.into()))).unwrap();
    folding.settle_finish();
    let press = tip.lerp(base, 0.05);
    let paper = &folding.sheet.paper;
    let f = top_face_at(paper, press);
    let (hinges, _) = folding.hinges(f, press.extend(0.0), false);
    let hinge = hinges
        .iter()
        .find(|h| h.line.direction.dot(d.extend(0.0)).abs() > 1.0 - 1e-6 && h.line.distance(centre.extend(0.0)) < 1e-4)
        .expect("the head's line is a hinge");
    let op = folding.plan_reverse_fold(f, hinge.edge, false).unwrap_or_else(|e| panic!("head planned: {e:?}"));
    folding.commit(&Gesture::Recorded(op)).unwrap();
    folding.settle_finish();
    check("head", &folding.sheet.paper);
    let head = mirror(tip, a, b);
    assert!(folding.sheet.paper.pos.iter().any(|p| xy(*p).distance(head) < 1e-5), "the head's tip at {head}");
}

/// Crane step 8 on one leg: the line across it, then its point inside-reverse-folded up.
fn reverse_up(folding: &mut Folding, open: DVec2, top: DVec2, which: f64) -> (DVec2, DVec2) {
    let u = (top - open).normalize();
    let v = DVec2::new(u.y, -u.x);
    let at = |along: f64, out: f64| open + u * along + v * out;
    let start = at(open.distance(top) / 2.0 * 0.96, 0.0);
    let angle = 67.5f64.to_radians();
    let d = -angle.cos() * u + which * angle.sin() * v;
    let end = start + d * 0.1;
    let before = folding.sheet.paper.crease_count();
    folding.commit(&Gesture::Crease(top_line(start.into(), end.into()))).unwrap();
    folding.settle_finish();
    assert!(folding.sheet.paper.crease_count() > before, "the line creased the leg");
    let press = at(0.15, which * 0.012);
    let paper = &folding.sheet.paper;
    let f = top_face_at(paper, press);
    let (hinges, _) = folding.hinges(f, press.extend(0.0), false);
    let direction = d.extend(0.0);
    let hinge = hinges
        .iter()
        .find(|h| h.line.direction.dot(direction).abs() > 1.0 - 1e-6 && h.line.distance(start.extend(0.0)) < 1e-4)
        .expect("the line is a hinge");
    let op = folding.plan_reverse_fold(f, hinge.edge, false).unwrap_or_else(|e| panic!("reverse fold planned: {e:?}"));
    folding.commit(&Gesture::Recorded(op)).unwrap();
    folding.settle_finish();
    let tip = mirror(open, start, end);
    // The leg's point lands on its mirror image across the line, up and out.
    assert!(folding.sheet.paper.pos.iter().any(|p| xy(*p).distance(tip) < 1e-5), "the point at {tip}");
    (start, end)
}

