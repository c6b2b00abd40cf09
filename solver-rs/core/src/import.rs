//! A crease pattern from a file becomes a sheet creased along its lines,
//! unfolded, ready to fold by hand: how Tsuru opens crease patterns made by
//! other tools (ORIPA, Rabbit Ear, Origami Simulator).
//!
//! The segments are not trusted to form a clean planar graph: every crossing
//! and every end lying on another segment becomes a vertex, nearby points
//! merge, duplicate edges collapse. The faces are then traced from the
//! graph (at each vertex, the edges sorted by angle; a face turns to the
//! next edge clockwise), the outer face is dropped, and every face must be
//! convex, as the paper model needs.

use std::collections::HashMap;

use glam::DVec2;

use crate::model::{Edge, Face, Paper, NO_FACE};

/// Points closer than this (crease-pattern units) are one point: the
/// model's shortest edge.
const MERGE: f64 = crate::model::LENGTH_TOLERANCE;

/// Why a crease pattern could not be made into a sheet.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ImportError {
    /// A coordinate is outside the unit square or not a number.
    OutsideSheet,
    /// A face of the pattern is not convex (Tsuru's faces must be).
    NotConvex,
    /// A crease ends in the middle of a face.
    LooseEnd,
    /// More segments, or more crossings, than Tsuru opens.
    TooLarge,
}

impl std::fmt::Display for ImportError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ImportError::OutsideSheet => "the crease pattern reaches outside the square sheet",
            ImportError::NotConvex => "the crease pattern has a face that is not convex, which Tsuru cannot fold",
            ImportError::TooLarge => "the crease pattern has more creases, or more crossings, than Tsuru opens",
            ImportError::LooseEnd => "a crease of the pattern ends in the middle of a face, which Tsuru cannot fold",
        })
    }
}

/// Most segments a pattern may have (the crossing search is quadratic).
pub const MAX_SEGMENTS: usize = 4_000;

/// Most cuts (a point where a segment meets another, counted on each
/// segment it lies on) a pattern may have. A crossing is two cuts and, at a
/// point of its own, adds one vertex and two edges: one face (F = E − V + 1).
/// So a pattern with more cuts has more faces than the model takes
/// (`MAX_FACES`), by half this bound less its crossings that share a point
/// (a grid's lines meet four at a point, hence the room); and everything after
/// the crossing search works on the cuts. Counted as they are found: random
/// long segments (3,000 of them cross a million times) are refused at the
/// crossing search, not after tracing a million faces.
pub const MAX_CUTS: usize = 4 * crate::settle::MAX_FACES;

/// Merges points within `MERGE` of each other, on a hashed grid.
struct PointSet {
    points: Vec<DVec2>,
    cells: HashMap<(i64, i64), Vec<u32>>,
}

impl PointSet {
    fn cell(p: DVec2) -> (i64, i64) {
        ((p.x / (4.0 * MERGE)).floor() as i64, (p.y / (4.0 * MERGE)).floor() as i64)
    }

    fn insert(&mut self, p: DVec2) -> u32 {
        let (cx, cy) = Self::cell(p);
        for dx in -1..=1 {
            for dy in -1..=1 {
                if let Some(ids) = self.cells.get(&(cx + dx, cy + dy)) {
                    if let Some(&id) = ids.iter().find(|&&id| self.points[id as usize].distance(p) <= MERGE) {
                        return id;
                    }
                }
            }
        }
        let id = self.points.len() as u32;
        self.points.push(p);
        self.cells.entry((cx, cy)).or_default().push(id);
        id
    }
}

/// The unit square creased along `segments` (crease-pattern coordinates).
pub fn paper_from_crease_pattern(segments: &[[DVec2; 2]]) -> Result<Paper, ImportError> {
    if segments.len() > MAX_SEGMENTS {
        return Err(ImportError::TooLarge);
    }
    let inside = |p: DVec2| p.is_finite() && (-MERGE..=1.0 + MERGE).contains(&p.x) && (-MERGE..=1.0 + MERGE).contains(&p.y);
    if !segments.iter().flatten().all(|&p| inside(p)) {
        return Err(ImportError::OutsideSheet);
    }
    let corners = [DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0), DVec2::new(1.0, 1.0), DVec2::new(0.0, 1.0)];
    let mut all: Vec<[DVec2; 2]> = (0..4).map(|k| [corners[k], corners[(k + 1) % 4]]).collect();
    all.extend(segments.iter().map(|&[p, q]| [p.clamp(DVec2::ZERO, DVec2::ONE), q.clamp(DVec2::ZERO, DVec2::ONE)]));
    all.retain(|[p, q]| p.distance(*q) > MERGE);

    // 1. Every segment is cut at every point of another that it passes through.
    let mut cuts: Vec<Vec<f64>> = vec![vec![0.0, 1.0]; all.len()];
    let mut cut_count = 0;
    for i in 0..all.len() {
        if cut_count > MAX_CUTS {
            return Err(ImportError::TooLarge);
        }
        let [p, q] = all[i];
        let d = q - p;
        let length2 = d.length_squared();
        for (j, &[r, s]) in all.iter().enumerate() {
            if i == j {
                continue;
            }
            let e = s - r;
            // Ends of the other segment lying on this one.
            for end in [r, s] {
                let t = (end - p).dot(d) / length2;
                if t > 0.0 && t < 1.0 && (p + d * t).distance(end) <= MERGE {
                    cuts[i].push(t);
                    cut_count += 1;
                }
            }
            // A proper crossing.
            let denominator = d.perp_dot(e);
            if denominator.abs() > 1e-15 {
                let t = (r - p).perp_dot(e) / denominator;
                let u = (r - p).perp_dot(d) / denominator;
                if t > 0.0 && t < 1.0 && u > 0.0 && u < 1.0 {
                    cuts[i].push(t);
                    cut_count += 1;
                }
            }
        }
    }
    let mut points = PointSet { points: Vec::new(), cells: HashMap::new() };
    let mut pairs: Vec<(u32, u32)> = Vec::new();
    for (i, &[p, q]) in all.iter().enumerate() {
        let mut ts = std::mem::take(&mut cuts[i]);
        ts.sort_by(f64::total_cmp);
        let ids: Vec<u32> = ts.iter().map(|&t| points.insert(p.lerp(q, t))).collect();
        for w in ids.windows(2) {
            if w[0] != w[1] {
                pairs.push((w[0].min(w[1]), w[0].max(w[1])));
            }
        }
    }
    pairs.sort_unstable();
    pairs.dedup();
    let cp = points.points;

    // 2. Half-edges around each vertex, sorted by angle (counter-clockwise).
    let mut around: Vec<Vec<u32>> = vec![Vec::new(); cp.len()];
    for &(a, b) in &pairs {
        around[a as usize].push(b);
        around[b as usize].push(a);
    }
    for (v, list) in around.iter_mut().enumerate() {
        let here = cp[v];
        list.sort_by(|&x, &y| {
            let (dx, dy) = (cp[x as usize] - here, cp[y as usize] - here);
            dx.y.atan2(dx.x).total_cmp(&dy.y.atan2(dy.x))
        });
    }

    // 3. Trace faces: from half-edge u → v, the next is v → w with w the
    // neighbour of v just clockwise of u: the face on the left, traced
    // counter-clockwise.
    let mut used: std::collections::HashSet<(u32, u32)> = Default::default();
    let mut loops: Vec<Vec<u32>> = Vec::new();
    for &(a, b) in &pairs {
        for (start_u, start_v) in [(a, b), (b, a)] {
            if used.contains(&(start_u, start_v)) {
                continue;
            }
            let mut face = Vec::new();
            let (mut u, mut v) = (start_u, start_v);
            loop {
                used.insert((u, v));
                face.push(u);
                let list = &around[v as usize];
                let k = list.iter().position(|&x| x == u).expect("neighbours are symmetric");
                let w = list[(k + list.len() - 1) % list.len()];
                (u, v) = (v, w);
                if (u, v) == (start_u, start_v) || face.len() > cp.len() + 1 {
                    break;
                }
            }
            loops.push(face);
        }
    }
    let area = |face: &[u32]| -> f64 {
        (0..face.len())
            .map(|k| cp[face[k] as usize].perp_dot(cp[face[(k + 1) % face.len()] as usize]))
            .sum::<f64>()
            * 0.5
    };
    loops.retain(|face| area(face) > 0.0); // the outer face runs clockwise

    // 4. Every face convex (collinear corners allowed), no crease ending
    // inside one (its loop would run out along the crease and back).
    for face in &loops {
        let n = face.len();
        let mut seen = face.clone();
        seen.sort_unstable();
        if seen.windows(2).any(|w| w[0] == w[1]) {
            return Err(ImportError::LooseEnd);
        }
        for k in 0..n {
            let (p, q, r) = (cp[face[k] as usize], cp[face[(k + 1) % n] as usize], cp[face[(k + 2) % n] as usize]);
            if (q - p).perp_dot(r - q) < -1e-12 {
                return Err(ImportError::NotConvex);
            }
        }
    }

    // 5. The paper model.
    let mut paper = Paper {
        pos: cp.iter().map(|p| p.extend(0.0)).collect(),
        cp: cp.clone(),
        edges: Vec::with_capacity(pairs.len()),
        faces: Vec::with_capacity(loops.len()),
    };
    let mut edge_of: HashMap<(u32, u32), u32> = HashMap::new();
    for &(a, b) in &pairs {
        edge_of.insert((a, b), paper.edges.len() as u32);
        paper.edges.push(Edge {
            a,
            b,
            faces: [NO_FACE, NO_FACE],
            rest: cp[a as usize].distance(cp[b as usize]),
            fold_angle: 0.0,
            sense: 0,
        });
    }
    for (f, face) in loops.iter().enumerate() {
        let n = face.len();
        let edges: Vec<u32> = (0..n)
            .map(|k| {
                let (a, b) = (face[k], face[(k + 1) % n]);
                edge_of[&(a.min(b), a.max(b))]
            })
            .collect();
        for &e in &edges {
            let slots = &mut paper.edges[e as usize].faces;
            if slots[0] == NO_FACE {
                slots[0] = f as u32;
            } else {
                slots[1] = f as u32;
            }
        }
        paper.faces.push(Face {
            vertices: face.clone(),
            edges,
            layer: 0,
        });
    }
    Ok(paper)
}
