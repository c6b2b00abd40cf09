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

use crate::model::{Edge, Face, Paper, NO_FACE};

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

/// Decodes and checks a snapshot: every handle in range, every loop closed
/// and consistent with its edges. Never panics on bad bytes.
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
    for _ in 0..nv {
        paper.pos.push(DVec3::new(r.f64()?, r.f64()?, r.f64()?));
        paper.cp.push(DVec2::new(r.f64()?, r.f64()?));
    }
    for _ in 0..ne {
        let (a, b, f0, f1) = (r.u32()?, r.u32()?, r.u32()?, r.u32()?);
        let fold_angle = r.f64()?;
        let sense = if version >= 2 { r.take::<1>()?[0] as i8 } else { 0 };
        if !(-1..=1).contains(&sense) {
            return Err("snapshot crease has an unknown sense".into());
        }
        if a as usize >= nv || b as usize >= nv || a == b || f0 as usize >= nf || (f1 != NO_FACE && f1 as usize >= nf) {
            return Err("snapshot edge refers outside the model".into());
        }
        let rest = paper.cp[a as usize].distance(paper.cp[b as usize]);
        paper.edges.push(Edge { a, b, faces: [f0, f1], rest, fold_angle, sense });
    }
    for f in 0..nf {
        let layer = r.u32()? as i32;
        let n = r.u32()? as usize;
        if !(3..=nv.max(3)).contains(&n) {
            return Err("snapshot face has a bad loop".into());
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
        }
        paper.faces.push(Face { vertices, edges, layer });
    }
    if r.at != bytes.len() {
        return Err("snapshot has trailing bytes".into());
    }
    Ok(paper)
}
