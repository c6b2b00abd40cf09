//! An exact, compact binary image of a paper model: undo, crash recovery and
//! the worker's hand-over all restore bit-identical positions from it.
//!
//! Layout (little endian): magic `TSRU`, format version u32, then counts
//! (vertices, edges, faces) as u32; per vertex pos xyz f64 and cp xy f64; per
//! edge a, b, face0, face1 u32, fold angle f64 and (from version 2) the
//! crease's sense i8; per face layer i32, the loop length u32, then the
//! vertex and edge handles as u32. Version 1 snapshots (no senses) still
//! decode, every crease without a sense.

use glam::{DVec2, DVec3};

use crate::model::{Edge, Face, Paper, LENGTH_TOLERANCE, NO_FACE};

const MAGIC: &[u8; 4] = b"TSRU";
const VERSION: u32 = 2;

pub fn encode(paper: &Paper) -> Vec<u8> {
    let mut out = Vec::with_capacity(16 + paper.pos.len() * 40 + paper.edges.len() * 24 + paper.faces.len() * 40);
    out.extend_from_slice(MAGIC);
    for n in [VERSION, paper.pos.len() as u32, paper.edges.len() as u32, paper.faces.len() as u32] {
        out.extend_from_slice(&n.to_le_bytes());
    }
    for (p, c) in paper.pos.iter().zip(&paper.cp) {
        for x in [p.x, p.y, p.z, c.x, c.y] {
            out.extend_from_slice(&x.to_le_bytes());
        }
    }
    for e in &paper.edges {
        for n in [e.a, e.b, e.faces[0], e.faces[1]] {
            out.extend_from_slice(&n.to_le_bytes());
        }
        out.extend_from_slice(&e.fold_angle.to_le_bytes());
        out.push(e.sense as u8);
    }
    for f in &paper.faces {
        out.extend_from_slice(&f.layer.to_le_bytes());
        out.extend_from_slice(&(f.vertices.len() as u32).to_le_bytes());
        for &v in f.vertices.iter().chain(&f.edges) {
            out.extend_from_slice(&v.to_le_bytes());
        }
    }
    out
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take<const N: usize>(&mut self) -> Result<[u8; N], String> {
        let end = self.at.checked_add(N).filter(|&e| e <= self.bytes.len()).ok_or("snapshot is truncated")?;
        let chunk = self.bytes[self.at..end].try_into().expect("length checked");
        self.at = end;
        Ok(chunk)
    }
    fn u32(&mut self) -> Result<u32, String> {
        self.take::<4>().map(u32::from_le_bytes)
    }
    fn f64(&mut self) -> Result<f64, String> {
        let x = f64::from_le_bytes(self.take::<8>()?);
        if x.is_finite() {
            Ok(x)
        } else {
            Err("snapshot holds a non-finite number".into())
        }
    }
}

/// Most faces a snapshot may hold: as many as a replay may make
/// (`settle::MAX_FACES`, one more than a log's segments). A paper with more
/// could not be recorded in a log either.
pub const MAX_FACES: usize = crate::settle::MAX_FACES;

/// Most vertices a snapshot may hold. The square has 4 vertices, 4 edges and
/// 1 face, and every cut of a face adds one face, at most two vertices (the
/// cut's ends, where it crosses edges) and at most three edges (the crease
/// and a half of each edge crossed): V ≤ 2F + 2.
pub const MAX_VERTICES: usize = 2 * MAX_FACES + 2;

/// Most edges a snapshot may hold: E ≤ 3F + 1 (see [`MAX_VERTICES`]).
pub const MAX_EDGES: usize = 3 * MAX_FACES + 1;

/// Most springs (vertex pairs of a face, summed over the faces) a snapshot
/// may make: the solver keeps a spring between every two vertices of a face,
/// so one face of n vertices costs n²/2 of them. A face of 2,000 vertices
/// alone reaches this (some 50 MB of solver state); the faces of a folded
/// model have a handful of vertices each.
pub const MAX_SPRINGS: usize = 2_000_000;

/// How far (world units, the sheet's side) from the origin a vertex may be.
/// Far beyond, f64 loses the precision the engine's tolerances need (its
/// spacing is 2e-6 at 1e10, the length tolerance 1e-6; at this bound it is
/// 2e-12). The sheet starts about the origin and the engine moves it little
/// as a whole, but settling a tangled sheet (a face flipped over within the
/// plane) drags it several units, so a bound of the sheet's own scale (10)
/// refused the engine's own snapshot of such a sheet: this one is of
/// precision only.
pub const MAX_COORDINATE: f64 = 1e4;

/// How far outside the unit square a crease-pattern position may lie: cut
/// points are interpolated along their edges, so a vertex on the sheet's
/// border is off it by rounding only (~1e-16); this is the crease
/// splitter's length tolerance.
pub const CP_TOLERANCE: f64 = LENGTH_TOLERANCE;

/// Shortest edge (crease-pattern units) a snapshot may hold. The splitter
/// never makes an edge shorter than `LENGTH_TOLERANCE` (1e-6), but a state
/// may hold one all the same (the recording tests' sliver, 5e-7 wide, made
/// by moving a crease's vertices), and the engine works on it; what it cannot
/// work on is an edge of (almost) no length, over which a spring's relative
/// error (divided by its rest length) means nothing.
pub const MIN_EDGE_LENGTH: f64 = 1e-9;

/// Smallest crease-pattern area a face may have. A cut keeps, on each side,
/// a vertex more than the splitter's plane tolerance (1e-5) from a cut at
/// least `LENGTH_TOLERANCE` (1e-6) long, so no real face is smaller than
/// ½·1e-5·1e-6 = 5e-12.
pub const MIN_FACE_AREA: f64 = 1e-12;

/// How far (radians) a face's loop may turn clockwise at a vertex and still
/// count as convex, and how close to a full reversal (π) it may turn. Creases
/// split edges and leave straight (180°) vertices whose crease-pattern
/// positions are interpolated, so they bend either way by rounding (~1e-16).
pub const CONVEX_TOLERANCE: f64 = 1e-9;

/// How far the faces' crease-pattern areas may sum from 1 (the unit sheet):
/// each face's area is exact up to rounding (~1e-16), and 20,001 of them
/// sum within ~1e-12.
pub const AREA_TOLERANCE: f64 = 1e-9;

/// How far past ±π (radians) a fold angle may be: the engine clamps fold
/// angles to [-π, π], so this is rounding only.
pub const ANGLE_TOLERANCE: f64 = 1e-9;

/// Largest |layer| a face may have. The engine's layers are stacking heights,
/// at most one per face below (so at most `MAX_FACES`); this leaves room and
/// keeps sums and differences of layers far from overflowing an i32.
pub const MAX_LAYER: i32 = 1 << 20;

/// Decodes and checks a snapshot: counts within the engine's limits (checked
/// before anything is allocated), every handle in range, every number within
/// the sheet's bounds, every face a convex counter-clockwise polygon of the
/// unit square whose faces cover it, and the edges and faces naming each
/// other both ways. Never panics on bad bytes; whatever it accepts the
/// engine can work on. The refusals are English sentences for the user.
pub fn decode(bytes: &[u8]) -> Result<Paper, String> {
    let mut r = Reader { bytes, at: 0 };
    if &r.take::<4>()? != MAGIC {
        return Err("not a Tsuru snapshot".into());
    }
    let version = r.u32()?;
    if !(1..=VERSION).contains(&version) {
        return Err(format!("unknown snapshot version {version}"));
    }
    let (nv, ne, nf) = (r.u32()? as usize, r.u32()? as usize, r.u32()? as usize);
    if nv > MAX_VERTICES || ne > MAX_EDGES || nf > MAX_FACES {
        return Err(format!("snapshot is larger than Tsuru opens (at most {MAX_VERTICES} vertices, {MAX_EDGES} edges and {MAX_FACES} faces)"));
    }
    // Every element takes bytes, so counts beyond the length are lies.
    if nv.saturating_mul(40).saturating_add(ne.saturating_mul(24)).saturating_add(nf.saturating_mul(8)) > bytes.len() {
        return Err("snapshot counts exceed its length".into());
    }
    let mut paper = Paper {
        pos: Vec::with_capacity(nv),
        cp: Vec::with_capacity(nv),
        edges: Vec::with_capacity(ne),
        faces: Vec::with_capacity(nf),
    };
    for v in 0..nv {
        let pos = DVec3::new(r.f64()?, r.f64()?, r.f64()?);
        let cp = DVec2::new(r.f64()?, r.f64()?);
        if pos.abs().max_element() > MAX_COORDINATE {
            return Err(format!("snapshot vertex {v} lies too far from the sheet"));
        }
        if cp.min_element() < -CP_TOLERANCE || cp.max_element() > 1.0 + CP_TOLERANCE {
            return Err(format!("snapshot vertex {v} lies outside the sheet's crease pattern"));
        }
        paper.pos.push(pos);
        paper.cp.push(cp);
    }
    for e in 0..ne {
        let (a, b, f0, f1) = (r.u32()?, r.u32()?, r.u32()?, r.u32()?);
        let fold_angle = r.f64()?;
        let sense = if version >= 2 { r.take::<1>()?[0] as i8 } else { 0 };
        if !(-1..=1).contains(&sense) {
            return Err("snapshot crease has an unknown sense".into());
        }
        if a as usize >= nv || b as usize >= nv || a == b || f0 as usize >= nf || (f1 != NO_FACE && f1 as usize >= nf) {
            return Err("snapshot edge refers outside the model".into());
        }
        if f0 == f1 {
            return Err(format!("snapshot edge {e} names one face twice"));
        }
        if fold_angle.abs() > std::f64::consts::PI + ANGLE_TOLERANCE {
            return Err(format!("snapshot crease {e} is folded past 180°"));
        }
        let (p, q) = (paper.cp[a as usize], paper.cp[b as usize]);
        let rest = p.distance(q);
        if rest < MIN_EDGE_LENGTH {
            return Err(format!("snapshot edge {e} is shorter than Tsuru folds"));
        }
        if f1 == NO_FACE && !on_sheet_border(p, q) {
            return Err(format!("snapshot edge {e} has one face but does not lie on the sheet's border"));
        }
        paper.edges.push(Edge { a, b, faces: [f0, f1], rest, fold_angle, sense });
    }
    // Who uses each edge: (face, whether the face's loop runs a → b).
    let mut uses: Vec<[Option<(u32, bool)>; 2]> = vec![[None; 2]; ne];
    let mut vertex_used = vec![false; nv];
    let (mut area, mut springs) = (0.0, 0usize);
    for f in 0..nf {
        let layer = r.u32()? as i32;
        let n = r.u32()? as usize;
        if !(3..=nv.max(3)).contains(&n) {
            return Err("snapshot face has a bad loop".into());
        }
        if !(-MAX_LAYER..=MAX_LAYER).contains(&layer) {
            return Err(format!("snapshot face {f} lies in a layer beyond ±{MAX_LAYER}"));
        }
        springs = springs.saturating_add(n * (n - 1) / 2);
        if springs > MAX_SPRINGS {
            return Err("snapshot faces have more corners than Tsuru folds".into());
        }
        let vertices = (0..n).map(|_| r.u32()).collect::<Result<Vec<_>, _>>()?;
        let edges = (0..n).map(|_| r.u32()).collect::<Result<Vec<_>, _>>()?;
        for k in 0..n {
            let (v, w) = (vertices[k], vertices[(k + 1) % n]);
            let edge = edges[k] as usize;
            let fits = (v as usize) < nv
                && edge < ne
                && {
                    let e = &paper.edges[edge];
                    ((e.a, e.b) == (v, w) || (e.a, e.b) == (w, v)) && e.faces.contains(&(f as u32))
                };
            if !fits {
                return Err("snapshot face loop does not match its edges".into());
            }
            let slot = uses[edge].iter_mut().find(|u| u.is_none()).ok_or_else(|| format!("snapshot edge {edge} is used by more than two faces"))?;
            *slot = Some((f as u32, paper.edges[edge].a == v));
            vertex_used[v as usize] = true;
        }
        let corners: Vec<DVec2> = vertices.iter().map(|&v| paper.cp[v as usize]).collect();
        area += convex_area(&corners).ok_or_else(|| format!("snapshot face {f} is not a convex counter-clockwise polygon"))?;
        paper.faces.push(Face { vertices, edges, layer });
    }
    if r.at != bytes.len() {
        return Err("snapshot has trailing bytes".into());
    }
    for (e, (edge, used)) in paper.edges.iter().zip(&uses).enumerate() {
        let fits = match (edge.faces[1] == NO_FACE, used) {
            (true, [Some((f, _)), None]) => *f == edge.faces[0],
            // A crease runs one way in each of its faces (both counter-clockwise).
            (false, [Some((f, forward)), Some((g, backward))]) => {
                ([*f, *g] == edge.faces || [*g, *f] == edge.faces) && forward != backward
            }
            _ => false,
        };
        if !fits {
            return Err(format!("snapshot edge {e} is not used as its faces say"));
        }
    }
    if let Some(v) = vertex_used.iter().position(|&used| !used) {
        return Err(format!("snapshot vertex {v} belongs to no face"));
    }
    if (area - 1.0).abs() > AREA_TOLERANCE {
        return Err(format!("snapshot faces cover {area} of the sheet, not the whole of it"));
    }
    // One sheet, a disc: V − E + F = 1.
    if nv as i64 - ne as i64 + nf as i64 != 1 {
        return Err("snapshot faces do not make one sheet".into());
    }
    Ok(paper)
}

/// Whether the crease-pattern segment p–q lies along one side of the unit square.
fn on_sheet_border(p: DVec2, q: DVec2) -> bool {
    let near = |x: f64, side: f64| (x - side).abs() <= CP_TOLERANCE;
    [0.0, 1.0].iter().any(|&side| (near(p.x, side) && near(q.x, side)) || (near(p.y, side) && near(q.y, side)))
}

/// The area of a polygon that is convex and counter-clockwise (straight
/// vertices allowed, [`CONVEX_TOLERANCE`]), turning once round, with an area
/// above [`MIN_FACE_AREA`]; None when it is not.
fn convex_area(corners: &[DVec2]) -> Option<f64> {
    let n = corners.len();
    let (mut turning, mut twice) = (0.0, 0.0);
    for k in 0..n {
        let (p, q, r) = (corners[k], corners[(k + 1) % n], corners[(k + 2) % n]);
        let turn = (q - p).perp_dot(r - q).atan2((q - p).dot(r - q));
        if !(-CONVEX_TOLERANCE..=std::f64::consts::PI - CONVEX_TOLERANCE).contains(&turn) {
            return None;
        }
        turning += turn;
        twice += p.perp_dot(q);
    }
    let once_round = (turning - std::f64::consts::TAU).abs() <= n as f64 * CONVEX_TOLERANCE;
    (once_round && 0.5 * twice > MIN_FACE_AREA).then_some(0.5 * twice)
}
