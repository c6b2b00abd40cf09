//! Helpers shared by the integration tests: building wedges as a top-down
//! camera would, and the structural invariants every model must keep.
#![allow(dead_code)]

use glam::{DVec2, DVec3};
use tsuru_core::layer_order::{flat_state_of, order_of_layers, solve, LayerDef, LayerProblem};
use tsuru_core::model::{FaceId, Paper, LENGTH_TOLERANCE};
use tsuru_core::recording::{Folding, Gesture};
use tsuru_core::{Sheet, Wedge};

/// The wedge of a line drawn between two points of the xy-plane, seen by an
/// orthographic camera looking down −z.
pub fn top_line(a: [f64; 2], b: [f64; 2]) -> Wedge {
    Wedge::Orthographic {
        a: DVec3::new(a[0], a[1], 5.0),
        b: DVec3::new(b[0], b[1], 5.0),
        view: DVec3::NEG_Z,
    }
}

/// The same line seen by a perspective camera at `eye`.
pub fn perspective_line(eye: DVec3, a: [f64; 2], b: [f64; 2]) -> Wedge {
    Wedge::Perspective {
        eye,
        ray_a: DVec3::new(a[0], a[1], 0.0) - eye,
        ray_b: DVec3::new(b[0], b[1], 0.0) - eye,
    }
}

/// The face whose crease-pattern region holds `point`.
pub fn face_at(sheet: &Sheet, point: [f64; 2]) -> u32 {
    sheet.paper.face_at_cp(DVec2::new(point[0], point[1])).expect("a face there")
}

/// The crease of face `f` whose crease-pattern segment passes through `point`.
pub fn crease_through(sheet: &Sheet, f: u32, point: [f64; 2]) -> u32 {
    let paper = &sheet.paper;
    let p = DVec2::new(point[0], point[1]);
    *paper.faces[f as usize]
        .edges
        .iter()
        .find(|&&e| {
            let edge = &paper.edges[e as usize];
            let (a, b) = (paper.cp[edge.a as usize], paper.cp[edge.b as usize]);
            edge.is_crease() && ((p - a).perp_dot(b - a)).abs() < 1e-9 && (p - a).dot(p - b) <= 1e-12
        })
        .expect("a crease through that point")
}

/// Every structural invariant of the paper model; panics with the first
/// one that fails.
pub fn check_invariants(paper: &Paper) {
    let mut area = 0.0;
    for (f, face) in paper.faces.iter().enumerate() {
        let n = face.vertices.len();
        assert!(n >= 3, "face {f} has {n} vertices");
        assert_eq!(face.edges.len(), n);
        let a = paper.face_cp_area(f as u32);
        assert!(a > 0.0, "face {f} is not counter-clockwise (area {a})");
        area += a;
        for k in 0..n {
            let (p, q, r) = (
                paper.cp[face.vertices[k] as usize],
                paper.cp[face.vertices[(k + 1) % n] as usize],
                paper.cp[face.vertices[(k + 2) % n] as usize],
            );
            assert!((q - p).perp_dot(r - q) >= -1e-12, "face {f} is not convex at {k}");
            let e = &paper.edges[face.edges[k] as usize];
            let (v, w) = (face.vertices[k], face.vertices[(k + 1) % n]);
            assert!((e.a, e.b) == (v, w) || (e.a, e.b) == (w, v), "face {f} edge {k} does not join its vertices");
            assert!(e.faces.contains(&(f as u32)), "edge does not name face {f}");
        }
    }
    assert!((area - 1.0).abs() < 1e-9, "face areas sum to {area}");
    let mut use_count = vec![0; paper.edges.len()];
    for face in &paper.faces {
        for &e in &face.edges {
            use_count[e as usize] += 1;
        }
    }
    let mut outline = 0.0;
    for (e, edge) in paper.edges.iter().enumerate() {
        let expected = if edge.is_crease() { 2 } else { 1 };
        assert_eq!(use_count[e], expected, "edge {e} is used by {} faces", use_count[e]);
        let (a, b) = (paper.cp[edge.a as usize], paper.cp[edge.b as usize]);
        assert!(a.distance(b) >= LENGTH_TOLERANCE, "edge {e} is too short");
        let on_border = |p: DVec2, q: DVec2| {
            (p.x.abs() < 1e-12 && q.x.abs() < 1e-12)
                || ((p.x - 1.0).abs() < 1e-12 && (q.x - 1.0).abs() < 1e-12)
                || (p.y.abs() < 1e-12 && q.y.abs() < 1e-12)
                || ((p.y - 1.0).abs() < 1e-12 && (q.y - 1.0).abs() < 1e-12)
        };
        assert_eq!(!edge.is_crease(), on_border(a, b), "edge {e}: boundary edges must be exactly the square's outline");
        if !edge.is_crease() {
            outline += a.distance(b);
        }
    }
    assert!((outline - 4.0).abs() < 1e-9, "outline length {outline}");
    let (v, e, f) = (paper.pos.len() as i64, paper.edges.len() as i64, paper.faces.len() as i64);
    assert_eq!(v - e + f, 1, "Euler characteristic");
    assert!(paper.pos.iter().all(|p| p.is_finite()), "NaN position");
}

/// The area of the union of the faces' footprints on the xy-plane, by
/// rasterising on a fine grid (for "footprint area 0.5" style checks).
pub fn footprint_area(paper: &Paper, resolution: usize) -> f64 {
    let mut covered = 0usize;
    let (lo, hi) = paper.pos.iter().fold((DVec2::splat(f64::MAX), DVec2::splat(f64::MIN)), |(lo, hi), p| {
        (lo.min(p.truncate()), hi.max(p.truncate()))
    });
    let size = hi - lo;
    for i in 0..resolution {
        for j in 0..resolution {
            let p = lo + size * DVec2::new((i as f64 + 0.5) / resolution as f64, (j as f64 + 0.5) / resolution as f64);
            let inside = paper.faces.iter().any(|face| {
                let n = face.vertices.len();
                let mut sign = 0.0f64;
                (0..n).all(|k| {
                    let a = paper.pos[face.vertices[k] as usize].truncate();
                    let b = paper.pos[face.vertices[(k + 1) % n] as usize].truncate();
                    let c = (b - a).perp_dot(p - a);
                    if c.abs() < 1e-12 {
                        return true;
                    }
                    if sign == 0.0 {
                        sign = c.signum();
                    }
                    c.signum() == sign
                })
            });
            covered += usize::from(inside);
        }
    }
    covered as f64 / (resolution * resolution) as f64 * size.x * size.y
}

/// A model's shape independent of handle order: its crease-pattern vertices
/// (with their 3D positions) and edges (with crease flags), sorted.
pub fn structure(paper: &Paper) -> (Vec<[i64; 5]>, Vec<[i64; 5]>) {
    let q = |x: f64| (x * 1e8).round() as i64;
    let mut vertices: Vec<[i64; 5]> = paper
        .cp
        .iter()
        .zip(&paper.pos)
        .map(|(c, p)| [q(c.x), q(c.y), q(p.x), q(p.y), q(p.z)])
        .collect();
    vertices.sort();
    let mut edges: Vec<[i64; 5]> = paper
        .edges
        .iter()
        .map(|e| {
            let (a, b) = (paper.cp[e.a as usize], paper.cp[e.b as usize]);
            let (a, b) = if (q(a.x), q(a.y)) <= (q(b.x), q(b.y)) { (a, b) } else { (b, a) };
            [q(a.x), q(a.y), q(b.x), q(b.y), i64::from(e.is_crease())]
        })
        .collect();
    edges.sort();
    (vertices, edges)
}

/// The crease-pattern segments of some creases.
pub fn segments_of(paper: &Paper, creases: &[u32]) -> Vec<[DVec2; 2]> {
    creases
        .iter()
        .map(|&e| {
            let edge = &paper.edges[e as usize];
            [paper.cp[edge.a as usize], paper.cp[edge.b as usize]]
        })
        .collect()
}

/// Turns the flap of `face` about the line of its hinge crease `edge` by
/// `angle` as the viewer sees it (positive: towards the viewer), pressed at
/// the world point `press`, with `layers`; commits and settles. The recorded fold.
pub fn turn_flap(
    folding: &mut tsuru_core::recording::Folding,
    face: u32,
    edge: u32,
    layers: tsuru_core::hinges::Layers,
    press: DVec3,
    angle: f64,
) -> tsuru_core::operation::Operation {
    folding.begin_hinge_rotation(face, edge, layers, angle >= 0.0).unwrap();
    let sign = tsuru_core::hinges::towards_viewer_sign(&folding.sheet.paper, edge, press);
    folding.set_rotation(sign * angle).unwrap();
    let recorded = folding.end_rotation().unwrap();
    folding.settle_finish();
    recorded
}

/// A fold line creased from above between `a` and `b` (through every layer
/// under it), then the flap pressed at `press` turned about that line by
/// `angle` as the viewer sees it (positive: towards the viewer), the
/// layers lifted with it, as a hand does; committed and settled. The
/// operations recorded.
pub fn crease_and_turn(folding: &mut Folding, a: [f64; 2], b: [f64; 2], press: [f64; 2], angle: f64) -> Vec<tsuru_core::operation::Operation> {
    let crease = folding.commit(&Gesture::Crease(top_line(a, b))).unwrap().recorded.unwrap();
    folding.settle_finish();
    let at = DVec3::new(press[0], press[1], 0.0);
    let f = top_face_at(&folding.sheet.paper, at.truncate());
    let (a, b) = (DVec3::new(a[0], a[1], 0.0), DVec3::new(b[0], b[1], 0.0));
    let (hinges, _) = folding.hinges(f, at, false);
    let hinge = hinges
        .iter()
        .find(|h| h.line.direction.cross((b - a).normalize()).length() < 1e-6 && h.line.distance(a) < 1e-4)
        .expect("the pressed flap turns about the line");
    let fold = turn_flap(folding, f, hinge.edge, tsuru_core::hinges::Layers::Lifted, at, angle);
    vec![crease, fold]
}

/// Whether the layers as drawn are a valid order of the flat paper: every two
/// overlapping faces at different heights, and the exact solver accepting
/// the order as drawn (no crease's sense, no face through a fold, contradicted).
pub fn layers_valid(paper: &Paper) -> Result<(), String> {
    let state = flat_state_of(paper).ok_or("not flat")?;
    let drawn = order_of_layers(paper);
    let pairs = LayerProblem::new(&state, &LayerDef::default()).pairs.len();
    if drawn.len() != pairs {
        return Err(format!("{} of {pairs} overlapping pairs at one height", pairs - drawn.len()));
    }
    solve(&state, &drawn).map(|_| ()).map_err(|e| format!("{e:?}"))
}

/// The faces whose folded outline holds the world point `p` (seen from +z), from the top down.
pub fn stack_at(paper: &Paper, p: DVec2) -> Vec<FaceId> {
    let mut faces: Vec<FaceId> = (0..paper.faces.len() as FaceId)
        .filter(|&f| {
            let outline: Vec<DVec2> = paper.faces[f as usize].vertices.iter().map(|&v| paper.pos[v as usize].truncate()).collect();
            let n = outline.len();
            let sides: Vec<f64> = (0..n).map(|k| (outline[(k + 1) % n] - outline[k]).perp_dot(p - outline[k])).collect();
            sides.iter().all(|&s| s > 1e-9) || sides.iter().all(|&s| s < -1e-9)
        })
        .collect();
    faces.sort_by_key(|&f| std::cmp::Reverse(paper.faces[f as usize].layer * if paper.face_normal(f).z < 0.0 { -1 } else { 1 }));
    faces
}

/// The topmost face whose folded outline holds the world point `p`.
pub fn top_face_at(paper: &Paper, p: DVec2) -> FaceId {
    stack_at(paper, p)[0]
}

/// The four creases of a base precreased from above (the diagonals valley
/// when `diagonals_valley`, the midlines the other way), then the collapse
/// pressed at `press` whose landing `pick` chooses, committed as the page does.
pub fn precreased_base(diagonals_valley: bool, press: [f64; 2], pick: impl Fn(DVec3) -> bool) -> Folding {
    let mut folding = Folding::default();
    let (d, m) = if diagonals_valley { (1, -1) } else { (-1, 1) };
    for (a, b, sense) in [([0.0, 0.0], [1.0, 1.0], d), ([1.0, 0.0], [0.0, 1.0], d), ([0.5, 0.0], [0.5, 1.0], m), ([0.0, 0.5], [1.0, 0.5], m)] {
        folding.commit(&Gesture::fold_line(top_line(a, b), sense)).unwrap();
    }
    folding.settle_finish();
    let f = face_at(&folding.sheet, press);
    let (op, _) = folding
        .plan_collapses(f, DVec3::new(press[0], press[1], 0.0))
        .into_iter()
        .find(|(_, landing)| pick(*landing))
        .expect("the collapse");
    folding.commit(&Gesture::Recorded(op)).unwrap();
    folding.settle_finish();
    folding
}

/// The preliminary (square) base: valley diagonals and mountain midlines
/// from above, the corner (1, 1) taken down onto (0, 0); corners at the
/// origin, the sheet's centre at (½, ½).
pub fn preliminary_base() -> Folding {
    precreased_base(true, [0.95, 0.9], |landing| landing.length() < 0.15)
}

/// The sheet creased along x = ½ and its right half folded over onto the
/// left as a hand folds it (a hinge fold towards the viewer).
pub fn book_fold() -> Folding {
    book_fold_logged().0
}

/// [`book_fold`], and the operations it recorded.
pub fn book_fold_logged() -> (Folding, Vec<tsuru_core::operation::Operation>) {
    let mut folding = Folding::default();
    let crease = folding.commit(&Gesture::Crease(top_line([0.5, 0.0], [0.5, 1.0]))).unwrap().recorded.unwrap();
    folding.settle_finish();
    let press = DVec3::new(0.9, 0.5, 0.0);
    let flap = face_at(&folding.sheet, [0.9, 0.5]);
    let (hinges, _) = folding.hinges(flap, press, false);
    let edge = hinges.iter().find(|h| h.line.direction.x.abs() < 1e-9).expect("the midline is a hinge").edge;
    let fold = turn_flap(&mut folding, flap, edge, tsuru_core::hinges::Layers::Lifted, press, std::f64::consts::PI);
    (folding, vec![crease, fold])
}

/// The square folded along its diagonal (the lower right half onto the upper left), then creased
/// through both layers across the point at (1, 1), perpendicular to the spine: the line x + y = 1.6.
pub fn point_with_line() -> Folding {
    let mut folding = Folding::default();
    folding.commit(&Gesture::Crease(top_line([0.0, 0.0], [1.0, 1.0]))).unwrap();
    folding.settle_finish();
    let press = DVec3::new(0.9, 0.1, 0.0);
    let f = face_at(&folding.sheet, [0.9, 0.1]);
    let edge = folding.hinges(f, press, false).0[0].edge;
    turn_flap(&mut folding, f, edge, tsuru_core::hinges::Layers::Lifted, press, std::f64::consts::PI);
    folding.commit(&Gesture::Crease(top_line([0.8, 0.8], [0.6, 1.0]))).unwrap();
    folding.settle_finish();
    assert_eq!(folding.sheet.paper.faces.len(), 4);
    folding
}

/// The face pressed and the crease it turns over for a compound fold: the
/// topmost face at the world point `at`, and its crease whose ends lie on
/// the line `on_line` says (seen in the world now).
pub fn petal_press(paper: &Paper, at: DVec2, on_line: impl Fn(DVec3) -> bool) -> (FaceId, u32) {
    let pressed = top_face_at(paper, at);
    let hinge = *paper.faces[pressed as usize]
        .edges
        .iter()
        .find(|&&e| {
            let edge = &paper.edges[e as usize];
            on_line(paper.pos[edge.a as usize]) && on_line(paper.pos[edge.b as usize])
        })
        .expect("the pressed face is on the line");
    (pressed, hinge)
}

/// The back flap of a bird base half made (`folding` turned over after its
/// front's petal fold, lying as the page's fixture does: x from 0 to 1/√2,
/// the bottom corner at (1/√2, 0), the back flap's top line on y = x)
/// petal-folded as the page does it: pressed near the bottom corner.
pub fn petal_fold_back(folding: &mut Folding) {
    let paper = &folding.sheet.paper;
    let extent = paper.pos.iter().fold(0.0f64, |m, p| m.max(p.x));
    let (pressed, hinge) = petal_press(paper, DVec2::new(extent - 0.15, 0.2), |p: DVec3| (p.x - p.y).abs() < 1e-4);
    let op = folding.plan_compound_fold(tsuru_core::operation::CompoundKind::Petal, pressed, hinge).unwrap();
    folding.commit(&Gesture::Recorded(op)).unwrap();
    folding.settle_finish();
}

/// How many cases a property test runs: `default` in `npm test`, or
/// `TSURU_FUZZ_CASES` (the longer run of `npm run fuzz`).
#[allow(dead_code)]
pub fn fuzz_cases(default: u32) -> u32 {
    std::env::var("TSURU_FUZZ_CASES").ok().and_then(|n| n.parse().ok()).unwrap_or(default)
}
