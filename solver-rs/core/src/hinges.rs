//! Hinges: the lines a flap of paper can turn about, as a hand folds.
//!
//! The paper's axis rule turns the pressed face about one of its own
//! creases. A person folding paper thinks in lines instead: with the four
//! base creases, a corner folds along the diagonal, although the small face
//! under the finger is bounded by a midline and the other diagonal. A hinge
//! is a line through the model (every crease lying on it, in every layer)
//! and the flap that turns about it: the paper reached from the pressed
//! face across every crease not on the line. The line is a hinge for that
//! face only when the flap stops at the line — if the paper is joined round
//! the end of the line, or wraps across it, the flap would take both sides
//! of some crease of the line with it and nothing can turn.


use glam::DVec3;

use crate::model::{distance_to_segment, EdgeId, FaceId, Paper, NO_FACE, SEGMENT_TOLERANCE};
use glam::DVec2;
use crate::plain::MinMax;

/// Creases lie on one line when both ends are this near it (world units):
/// the spring noise of a settled model is far below, the narrowest flap far above.
pub const LINE_TOLERANCE: f64 = 1e-4;

/// A line of creases in the model as it is now.
#[derive(Clone, Debug, PartialEq)]
pub struct CreaseLine {
    /// A point of the line (the foot of the origin on it) and its unit direction.
    pub point: DVec3,
    pub direction: DVec3,
    /// The creases on the line, in handle order.
    pub creases: Vec<EdgeId>,
    /// The parameters along `direction` (from `point`) of the line's
    /// outermost crease ends: the extent of the line across the paper.
    pub extent: (f64, f64),
}

impl CreaseLine {
    pub fn distance(&self, p: DVec3) -> f64 {
        (p - self.point).reject_from_normalized(self.direction).length()
    }

    /// The world ends of the line's extent.
    pub fn ends(&self) -> (DVec3, DVec3) {
        (self.point + self.direction * self.extent.0, self.point + self.direction * self.extent.1)
    }
}

/// The unit direction with its sign fixed (first clear component positive),
/// so that a crease and its reverse give the same line.
fn canonical(direction: DVec3) -> DVec3 {
    let d = direction.normalize_or_zero();
    let first = [d.x, d.y, d.z].into_iter().find(|c| c.abs() > 1e-9).unwrap_or(0.0);
    if first < 0.0 {
        -d
    } else {
        d
    }
}

struct UnionFind(Vec<usize>);

impl UnionFind {
    fn find(&mut self, mut i: usize) -> usize {
        while self.0[i] != i {
            self.0[i] = self.0[self.0[i]];
            i = self.0[i];
        }
        i
    }
    fn union(&mut self, i: usize, j: usize) {
        let (a, b) = (self.find(i), self.find(j));
        if a != b {
            self.0[a.max(b)] = a.min(b);
        }
    }
}

/// Every line of creases in the model, in the order of their first crease.
///
/// Each crease is keyed by its line's direction and its foot point from the
/// origin, on a grid of cells a few tolerances wide; creases of one cell,
/// and of neighbouring cells, are joined when they truly lie on one line.
/// So the work grows with the number of creases, not with its square.
pub fn crease_lines(paper: &Paper) -> Vec<CreaseLine> {
    crease_lines_among(paper, (0..paper.edges.len() as EdgeId).filter(|&e| paper.edges[e as usize].is_crease()).collect())
}

/// [`crease_lines`] of the creases `creases` alone (in handle order).
fn crease_lines_among(paper: &Paper, creases: Vec<EdgeId>) -> Vec<CreaseLine> {
    const CELL: f64 = 1e-3;
    let lines: Vec<(DVec3, DVec3)> = creases
        .iter()
        .map(|&e| {
            let edge = &paper.edges[e as usize];
            let (a, b) = (paper.pos[edge.a as usize], paper.pos[edge.b as usize]);
            let d = canonical(b - a);
            (a - d * a.dot(d), d)
        })
        .collect();
    let key = |(point, d): (DVec3, DVec3)| -> [i64; 6] {
        let q = |x: f64| (x / CELL).floor() as i64;
        [q(d.x), q(d.y), q(d.z), q(point.x), q(point.y), q(point.z)]
    };
    let mut cells: crate::fast_hash::FastMap<[i64; 6], Vec<usize>> = Default::default();
    for (i, &line) in lines.iter().enumerate() {
        cells.entry(key(line)).or_default().push(i);
    }
    // The cells by their direction's part (the first three keys): each
    // cell's neighbours are found among the cells of the 27 neighbouring
    // directions whose points' part is within one step, not by asking for
    // all 728 neighbouring keys.
    let mut by_direction: crate::fast_hash::FastMap<[i64; 3], Vec<[i64; 3]>> = Default::default();
    for cell in cells.keys() {
        by_direction.entry([cell[0], cell[1], cell[2]]).or_default().push([cell[3], cell[4], cell[5]]);
    }
    let on_line = |i: usize, j: usize| {
        let (point, d) = lines[i];
        let edge = &paper.edges[creases[j] as usize];
        [edge.a, edge.b]
            .iter()
            .all(|&v| (paper.pos[v as usize] - point).reject_from_normalized(d).length() <= LINE_TOLERANCE)
            && lines[j].1.dot(d).abs() >= 1.0 - 1e-6
    };
    let mut sets = UnionFind((0..creases.len()).collect());
    let mut keys: Vec<&[i64; 6]> = cells.keys().collect();
    keys.sort_unstable();
    for cell in keys {
        let members = &cells[cell];
        let first = members[0];
        for neighbour in neighbours(cell, &by_direction) {
            let Some(others) = cells.get(&neighbour) else { continue };
            for &j in others {
                if sets.find(j) != sets.find(first) && on_line(first, j) {
                    sets.union(first, j);
                }
            }
        }
    }
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut group_of: crate::fast_hash::FastMap<usize, usize> = Default::default();
    for i in 0..creases.len() {
        let root = sets.find(i);
        let g = *group_of.entry(root).or_insert_with(|| {
            groups.push(Vec::new());
            groups.len() - 1
        });
        groups[g].push(i);
    }
    groups
        .into_iter()
        .map(|members| {
            let (point, direction) = lines[members[0]];
            let mut extent = (f64::INFINITY, f64::NEG_INFINITY);
            for &i in &members {
                let edge = &paper.edges[creases[i] as usize];
                for v in [edge.a, edge.b] {
                    let t = (paper.pos[v as usize] - point).dot(direction);
                    extent = (extent.0.least(t), extent.1.most(t));
                }
            }
            CreaseLine { point, direction, creases: members.iter().map(|&i| creases[i]).collect(), extent }
        })
        .collect()
}

/// The cells present among `cell` and its 728 neighbours (each of the six
/// keys one step either way), from the present cells' point keys by direction key.
fn neighbours<'a>(cell: &'a [i64; 6], by_direction: &'a crate::fast_hash::FastMap<[i64; 3], Vec<[i64; 3]>>) -> impl Iterator<Item = [i64; 6]> + 'a {
    (0..27).flat_map(move |mut n| {
        let mut direction = [cell[0], cell[1], cell[2]];
        for k in &mut direction {
            *k += n % 3 - 1;
            n /= 3;
        }
        by_direction.get(&direction).into_iter().flatten().filter_map(move |point| {
            let near = (0..3).all(|k| (point[k] - cell[3 + k]).abs() <= 1);
            near.then(|| [direction[0], direction[1], direction[2], point[0], point[1], point[2]])
        })
    })
}

/// The faces joined to face `f` across unfolded creases (one piece of paper
/// lying open, however it is creased), `f` first, in breadth-first order.
pub fn flat_region(paper: &Paper, f: FaceId) -> Vec<FaceId> {
    let mut reached = vec![false; paper.faces.len()];
    reached[f as usize] = true;
    let mut region = vec![f];
    let mut k = 0;
    while k < region.len() {
        let g = region[k];
        k += 1;
        for &e in &paper.faces[g as usize].edges {
            let edge = &paper.edges[e as usize];
            if !edge.is_crease() || edge.fold_angle.abs() >= crate::model::FLAT_ANGLE {
                continue;
            }
            let h = if edge.faces[0] == g { edge.faces[1] } else { edge.faces[0] };
            if !reached[h as usize] {
                reached[h as usize] = true;
                region.push(h);
            }
        }
    }
    region
}

/// The flap that turns with face `f` about `line`: every face reached from
/// `f` across creases that are not on the line. None when the flap is joined
/// to itself across the line (some crease of the line has the flap on both
/// of its sides): the paper goes round the line's end or wraps over it, and
/// no flap can turn about it. The faces come sorted.
pub fn flap_about(paper: &Paper, f: FaceId, line: &CreaseLine) -> Option<Vec<FaceId>> {
    FlapFinder::new(paper).flap(paper, f, line)
}

/// [`flap_about`] for many lines of one paper: its marks kept between calls
/// (stamped, never cleared), so that each flap costs its own faces and
/// the line's creases, not the whole paper.
#[derive(Clone, Debug)]
pub struct FlapFinder {
    /// Per face, the call that reached it; per edge, the call whose line holds it.
    reached: Vec<u32>,
    on_line: Vec<u32>,
    call: u32,
    stack: Vec<FaceId>,
    /// Each face's neighbours across its creases, with the crease, in one
    /// array (`across[start[g]..start[g + 1]]`): read by every flood, made once.
    start: Vec<u32>,
    across: Vec<(FaceId, EdgeId)>,
}

impl FlapFinder {
    pub fn new(paper: &Paper) -> Self {
        let mut start = Vec::with_capacity(paper.faces.len() + 1);
        let mut across = Vec::new();
        start.push(0);
        for (g, face) in paper.faces.iter().enumerate() {
            for &e in &face.edges {
                let edge = &paper.edges[e as usize];
                let h = if edge.faces[0] as usize == g { edge.faces[1] } else { edge.faces[0] };
                if edge.is_crease() && h != NO_FACE {
                    across.push((h, e));
                }
            }
            start.push(across.len() as u32);
        }
        FlapFinder { reached: vec![0; paper.faces.len()], on_line: vec![0; paper.edges.len()], call: 0, stack: Vec::new(), start, across }
    }

    pub fn flap(&mut self, paper: &Paper, f: FaceId, line: &CreaseLine) -> Option<Vec<FaceId>> {
        let (faces, hinged) = self.part(paper, f, line);
        hinged.then_some(faces)
    }

    /// The faces joined to `f` without crossing `line`, and whether they are
    /// a flap hinged on it: the line bounds them (no crease of it has both
    /// its faces among them) and they touch it. A flap's faces come in
    /// handle order; others as found.
    pub fn part(&mut self, paper: &Paper, f: FaceId, line: &CreaseLine) -> (Vec<FaceId>, bool) {
        self.call += 1;
        let call = self.call;
        for &e in &line.creases {
            self.on_line[e as usize] = call;
        }
        let mut flap = vec![f];
        self.reached[f as usize] = call;
        self.stack.clear();
        self.stack.push(f);
        while let Some(g) = self.stack.pop() {
            for &(h, e) in &self.across[self.start[g as usize] as usize..self.start[g as usize + 1] as usize] {
                if self.on_line[e as usize] == call {
                    continue;
                }
                if self.reached[h as usize] != call {
                    self.reached[h as usize] = call;
                    flap.push(h);
                    self.stack.push(h);
                }
            }
        }
        let reached = |g: FaceId| g != NO_FACE && self.reached[g as usize] == call;
        let bounded = line.creases.iter().all(|&e| {
            let [a, b] = paper.edges[e as usize].faces;
            !(reached(a) && reached(b))
        });
        let touches = line.creases.iter().any(|&e| paper.edges[e as usize].faces.iter().any(|&g| reached(g)));
        if !(bounded && touches) {
            // Not a flap: its faces as the flood found them.
            return (flap, false);
        }
        // In order: a large flap read off the marks (a pass over the faces
        // costs less than sorting it), a small one sorted.
        if flap.len() * 8 > self.reached.len() {
            flap.clear();
            flap.extend((0..self.reached.len() as FaceId).filter(|&g| self.reached[g as usize] == call));
        } else {
            flap.sort_unstable();
        }
        (flap, true)
    }
}

/// A line face `f` can turn about (its flap: [`flap_about`], or the faces a
/// turn takes: [`moving_faces`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Hinge {
    pub line: CreaseLine,
    /// A crease of the line bounding the flap: the rotation's axis runs from
    /// its first vertex to its second.
    pub edge: EdgeId,
}

/// Faces joined as a union–find whose joins can be undone, last first
/// (no path compression: the tree a join made is what is undone).
struct JoinsUndone {
    parent: Vec<u32>,
    size: Vec<u32>,
    /// Per join: the root that was put under another.
    joined: Vec<u32>,
}

impl JoinsUndone {
    fn new(n: usize) -> Self {
        JoinsUndone { parent: (0..n as u32).collect(), size: vec![1; n], joined: Vec::new() }
    }
    fn root(&self, mut x: u32) -> u32 {
        while self.parent[x as usize] != x {
            x = self.parent[x as usize];
        }
        x
    }
    fn join(&mut self, a: u32, b: u32) {
        let (mut a, mut b) = (self.root(a), self.root(b));
        if a == b {
            return;
        }
        if self.size[a as usize] < self.size[b as usize] {
            std::mem::swap(&mut a, &mut b);
        }
        self.parent[b as usize] = a;
        self.size[a as usize] += self.size[b as usize];
        self.joined.push(b);
    }
    fn undo_to(&mut self, joins: usize) {
        while self.joined.len() > joins {
            let b = self.joined.pop().expect("a join");
            let a = self.parent[b as usize];
            self.size[a as usize] -= self.size[b as usize];
            self.parent[b as usize] = b;
        }
    }
}

/// For every line `k`, whether face `f`'s part about it (the
/// faces joined to `f` without crossing the line) is a flap hinged on it —
/// the line bounds it and it touches the line — and if so the first crease
/// of the line next to it: what flooding each line's part finds
/// ([`FlapFinder::part`]), for all the lines together. A flood per line
/// reads each line's part in turn (a press on a model of 16,572 faces read
/// a million); here the faces are joined across
/// every crease but those of one line, for each line in turn, by halving the
/// lines: the creases of one half joined while the other half is solved,
/// then undone. Each crease is joined once per halving: E · log L joins.
fn flap_hinges(paper: &Paper, lines: &[CreaseLine], line_of_crease: &[u32], f: FaceId) -> Vec<Option<EdgeId>> {
    let mut joins = JoinsUndone::new(paper.faces.len());
    let mut out = vec![None; lines.len()];
    // Creases on no line (none, as `crease_lines` makes them) are always crossed.
    for (e, edge) in paper.edges.iter().enumerate() {
        if edge.is_crease() && line_of_crease.get(e).is_none_or(|&k| k == u32::MAX) {
            joins.join(edge.faces[0], edge.faces[1]);
        }
    }
    let join_line = |joins: &mut JoinsUndone, k: usize| {
        for &e in &lines[k].creases {
            let [a, b] = paper.edges[e as usize].faces;
            joins.join(a, b);
        }
    };
    // Solving lines lo..hi: the creases of every line outside it are joined.
    fn solve(lo: usize, hi: usize, joins: &mut JoinsUndone, out: &mut [Option<EdgeId>], leaf: &mut dyn FnMut(&JoinsUndone, usize) -> Option<EdgeId>, join_line: &dyn Fn(&mut JoinsUndone, usize)) {
        if hi - lo == 1 {
            out[lo] = leaf(joins, lo);
            return;
        }
        let mid = lo + (hi - lo) / 2;
        let before = joins.joined.len();
        (mid..hi).for_each(|k| join_line(joins, k));
        solve(lo, mid, joins, out, leaf, join_line);
        joins.undo_to(before);
        (lo..mid).for_each(|k| join_line(joins, k));
        solve(mid, hi, joins, out, leaf, join_line);
        joins.undo_to(before);
    }
    let mut leaf = |joins: &JoinsUndone, k: usize| -> Option<EdgeId> {
        let root = joins.root(f);
        let inside = |g: FaceId| g != NO_FACE && joins.root(g) == root;
        let creases = &lines[k].creases;
        let bounded = creases.iter().all(|&e| {
            let [a, b] = paper.edges[e as usize].faces;
            !(inside(a) && inside(b))
        });
        if !bounded {
            return None;
        }
        creases.iter().copied().find(|&e| paper.edges[e as usize].faces.iter().any(|&g| inside(g)))
    };
    if !lines.is_empty() {
        solve(0, lines.len(), &mut joins, &mut out, &mut leaf, &join_line);
    }
    out
}

/// What the lines of one paper, as it lies, part it into: its lines of
/// creases, the last few faces' hinges ([`flap_hinges`]) and, per line, the
/// flaps found so far for moving faces (a flap is worked out once for every
/// face in it). A hover, the press after it and the turn's moving faces ask
/// about the same lines of the same paper: the live paper keeps one
/// (`Folding`), made again when the paper changes.
#[derive(Clone, Debug, Default)]
pub struct FlapMemo {
    /// The paper it is of: its positions, and a hash of its faces' and edges' connections.
    key: Option<(Vec<DVec3>, u64)>,
    lines: Vec<CreaseLine>,
    /// Each crease's line (`u32::MAX`: not a crease).
    line_of_crease: Vec<u32>,
    /// Per line, the parts found: which faces they hold (a bit each), and
    /// their faces in handle order when they are a flap hinged on it.
    parts: Vec<Vec<(Vec<u64>, Option<Vec<FaceId>>)>>,
    finder: Option<FlapFinder>,
    /// The last few moving faces worked out: (face, line, layers, upward) and the answer.
    moved: Vec<((FaceId, usize, Layers, bool), Result<Vec<FaceId>, HingeError>)>,
    /// The last few faces' hinges: per line, the crease its flap hinges on
    /// ([`flap_hinges`] of every line; a press leaves out the lines through it).
    hinged: Vec<(FaceId, Vec<Option<EdgeId>>)>,
}

/// How many answers of `moving_faces`, and faces' hinges, a [`FlapMemo`]
/// keeps (the hover's and the press's are one; a few presses about).
const MOVED_KEPT: usize = 8;

impl FlapMemo {
    /// A hash of how the paper's faces and edges are joined, and which edges are creases.
    fn connections(paper: &Paper) -> u64 {
        use crate::fast_hash::hash_in;
        paper.edges.iter().fold(hash_in(paper.faces.len() as u64, paper.edges.len() as u64), |h, e| {
            let h = hash_in(hash_in(h, u64::from(e.a) << 32 | u64::from(e.b)), u64::from(e.faces[0]) << 32 | u64::from(e.faces[1]));
            hash_in(h, u64::from(e.is_crease()))
        })
    }

    /// Whether it is of this paper (as it lies now).
    pub fn is_of(&self, paper: &Paper) -> bool {
        self.key.as_ref().is_some_and(|(pos, h)| *pos == paper.pos && *h == Self::connections(paper))
    }

    /// Made again unless it is of this paper.
    fn refresh(&mut self, paper: &Paper) {
        if self.is_of(paper) {
            return;
        }
        let connections = Self::connections(paper);
        self.lines = crease_lines(paper);
        self.line_of_crease = vec![u32::MAX; paper.edges.len()];
        for (k, line) in self.lines.iter().enumerate() {
            for &e in &line.creases {
                self.line_of_crease[e as usize] = k as u32;
            }
        }
        self.parts = vec![Vec::new(); self.lines.len()];
        self.finder = Some(FlapFinder::new(paper));
        self.moved.clear();
        self.hinged.clear();
        self.key = Some((paper.pos.clone(), connections));
    }

    /// Face `f`'s flap about line `k` ([`FlapFinder::flap`]): from the part
    /// found before that holds it, else worked out and kept.
    fn flap(&mut self, paper: &Paper, f: FaceId, k: usize) -> Option<&Vec<FaceId>> {
        let holds = |bits: &[u64]| bits[f as usize / 64] >> (f % 64) & 1 == 1;
        let index = match self.parts[k].iter().position(|(bits, _)| holds(bits)) {
            Some(index) => index,
            None => {
                let finder = self.finder.as_mut().expect("made with the lines");
                let (faces, hinged) = finder.part(paper, f, &self.lines[k]);
                let mut bits = vec![0u64; paper.faces.len().div_ceil(64)];
                for &g in &faces {
                    bits[g as usize / 64] |= 1 << (g % 64);
                }
                self.parts[k].push((bits, hinged.then_some(faces)));
                self.parts[k].len() - 1
            }
        };
        self.parts[k][index].1.as_ref()
    }

    /// [`hinges_of`], from what is known of this paper's lines.
    pub fn hinges_of(&mut self, paper: &Paper, f: FaceId, press: DVec3) -> Vec<Hinge> {
        if f as usize >= paper.faces.len() {
            return Vec::new();
        }
        self.refresh(paper);
        // A hover asks again for the face under the cursor as it moves over it.
        let known = self.hinged.iter().position(|(g, _)| *g == f);
        let index = known.unwrap_or_else(|| {
            let found = flap_hinges(paper, &self.lines, &self.line_of_crease, f);
            if self.hinged.len() == MOVED_KEPT {
                self.hinged.drain(..1);
            }
            self.hinged.push((f, found));
            self.hinged.len() - 1
        });
        let found = &self.hinged[index].1;
        self.lines
            .iter()
            .zip(found)
            .filter(|(line, _)| line.distance(press) > LINE_TOLERANCE * 10.0)
            .filter_map(|(line, &edge)| Some(Hinge { line: line.clone(), edge: edge? }))
            .collect()
    }

    /// [`moving_faces`], from what is known of this paper's lines.
    pub fn moving_faces(&mut self, paper: &Paper, f: FaceId, line: &CreaseLine, layers: Layers, upward: bool) -> Result<Vec<FaceId>, HingeError> {
        self.refresh(paper);
        let k = line.creases.first().map(|&e| self.line_of_crease[e as usize]).filter(|&k| k != u32::MAX && self.lines[k as usize] == *line);
        let Some(k) = k else { return moving_faces(paper, f, line, layers, upward) };
        let k = k as usize;
        // Which way the turn goes matters only to the layers lifted with it.
        let upward = upward && layers == Layers::Lifted;
        if let Some((_, known)) = self.moved.iter().find(|(key, _)| *key == (f, k, layers, upward)) {
            return known.clone();
        }
        let moving = moving_faces_with(paper, f, line, layers, upward, |g| self.flap(paper, g, k).cloned());
        if self.moved.len() == MOVED_KEPT {
            self.moved.drain(..1);
        }
        self.moved.push(((f, k, layers, upward), moving.clone()));
        moving
    }
}

/// Every hinge of face `f`: each line of creases its flap stops at, the
/// lines through `press` (a point of the face, which could not move) left
/// out. In the order of `crease_lines`.
pub fn hinges_of(paper: &Paper, f: FaceId, press: DVec3) -> Vec<Hinge> {
    FlapMemo::default().hinges_of(paper, f, press)
}

/// Every line holding a crease of face `f` itself, as a hinge of the face
/// alone (its `edge` the face's crease on the line): the lines a compound
/// fold can turn the face over (`crate::compound_folds`), however the paper
/// round it is joined. The lines through `press` are left out.
pub fn face_lines(paper: &Paper, f: FaceId, press: DVec3) -> Vec<Hinge> {
    let Some(face) = paper.faces.get(f as usize) else { return Vec::new() };
    crease_lines(paper)
        .into_iter()
        .filter(|line| line.distance(press) > LINE_TOLERANCE * 10.0)
        .filter_map(|line| {
            let edge = *face.edges.iter().find(|e| line.creases.contains(e))?;
            Some(Hinge { line, edge })
        })
        .collect()
}

/// Which layers turn with the pressed one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layers {
    /// The pressed flap and every layer on its side of the line lying on
    /// the side it turns to (above it, folding towards the viewer): what a
    /// finger lifting the flap takes along, and what the fold must not pass.
    Lifted,
    /// The pressed flap alone.
    Flap,
    /// Every layer on the flap's side of the line stacked with it.
    All,
}

impl Layers {
    /// The code a recorded operation keeps.
    pub fn code(self) -> u64 {
        match self {
            Layers::Lifted => 0,
            Layers::Flap => 1,
            Layers::All => 2,
        }
    }
    pub fn from_code(code: u64) -> Option<Layers> {
        [Layers::Lifted, Layers::Flap, Layers::All].into_iter().find(|l| l.code() == code)
    }
}

/// Why no flap can turn about a line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum HingeError {
    /// The pressed paper is joined round the line's end, or across it.
    NotAHinge,
    /// A layer that would have to turn too (or that the fold would pass
    /// through) is held by paper that does not turn.
    Held(FaceId),
    /// A reverse fold of a flap of one layer.
    OneLayer,
    /// The fold would not lie flat: its layers would have to cross.
    NotFlat,
}

impl HingeError {
    pub fn reason(&self) -> &'static str {
        match self {
            HingeError::NotAHinge => "not-a-hinge",
            HingeError::Held(_) => "held",
            HingeError::OneLayer => "one-layer",
            HingeError::NotFlat => "not-flat",
        }
    }
}

impl std::fmt::Display for HingeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            HingeError::NotAHinge => f.write_str("the paper is joined across this line: nothing can turn about it"),
            HingeError::Held(_) => f.write_str("a layer in the way is joined to paper that does not fold: fold this flap alone, or all layers"),
            HingeError::OneLayer => f.write_str("a reverse fold turns a point of two layers or more: this flap has one"),
            HingeError::NotFlat => f.write_str("this fold cannot lie flat here: its layers would have to cross"),
        }
    }
}

/// The faces that turn about `line` when face `f` is lifted, `upward` when
/// the fold turns it towards the viewer (+z), with `layers` saying which
/// layers go along (sorted). Each face taken along brings its own flap, and
/// every such flap must stop at the line.
pub fn moving_faces(paper: &Paper, f: FaceId, line: &CreaseLine, layers: Layers, upward: bool) -> Result<Vec<FaceId>, HingeError> {
    let mut finder = FlapFinder::new(paper);
    moving_faces_with(paper, f, line, layers, upward, |g| finder.flap(paper, g, line))
}

/// [`moving_faces`], each face's flap about the line from `flap_of`.
fn moving_faces_with(
    paper: &Paper,
    f: FaceId,
    line: &CreaseLine,
    layers: Layers,
    upward: bool,
    mut flap_of: impl FnMut(FaceId) -> Option<Vec<FaceId>>,
) -> Result<Vec<FaceId>, HingeError> {
    let mut moving = flap_of(f).ok_or(HingeError::NotAHinge)?;
    if layers == Layers::Flap {
        return Ok(moving);
    }
    let side = |g: FaceId| (paper.face_centroid(g) - line.point).reject_from_normalized(line.direction);
    let own_side = side(f);
    // Cheap tests first: the faces on the flap's side of the line, and their boxes.
    let count = paper.faces.len();
    let on_own_side: Vec<bool> = (0..count as FaceId).map(|g| side(g).dot(own_side) > 0.0).collect();
    let boxes = crate::layers::face_boxes(paper, 1e-3);
    let index = crate::spatial::BoxIndex::new(boxes.iter().copied());
    // How high a face lies in the stack of `m`, counted towards the viewer.
    let height = |g: FaceId, m: FaceId| {
        let n = paper.face_normal(m);
        let towards_viewer = if n.z < 0.0 { -1 } else { 1 };
        let facing = if paper.face_normal(g).dot(n) < 0.0 { -1 } else { 1 };
        paper.faces[g as usize].layer * facing * towards_viewer
    };
    let mut taken = vec![false; paper.faces.len()];
    for &g in &moving {
        taken[g as usize] = true;
    }
    let mut frontier = moving.clone();
    let mut near: Vec<FaceId> = Vec::new();
    while let Some(m) = frontier.pop() {
        // The faces whose boxes meet m's, in handle order.
        let (lo, hi) = boxes[m as usize];
        near.clear();
        near.extend(index.meeting(lo, hi));
        near.sort_unstable();
        for &g in &near {
            if taken[g as usize] || !on_own_side[g as usize] || !crate::layers::stacked_within(paper, m, g, LINE_TOLERANCE) {
                continue;
            }
            let in_the_way = match layers {
                Layers::All => true,
                _ => (height(g, m) > height(m, m)) == upward,
            };
            if !in_the_way {
                continue;
            }
            let flap = flap_of(g).ok_or(HingeError::Held(g))?;
            for h in flap {
                if !taken[h as usize] {
                    taken[h as usize] = true;
                    moving.push(h);
                    frontier.push(h);
                }
            }
        }
    }
    moving.sort_unstable();
    Ok(moving)
}




/// A reverse fold of the tip of face `f`'s flap beyond `line`, as the
/// creases it drives: the face that stays still, and each crease with the
/// fold angle it goes to (radians, positive valley). Inside (`outside`
/// false), the tip turns in between the layers of the flap; outside, it
/// wraps round them. Either way every layer of the tip is mirrored across
/// the line, so each crease of the line that bounds the tip folds flat, to
/// the side the tip goes, and every folded crease joining the tip's two
/// halves (the spine of the point) turns over: a mirror image swaps valley
/// and mountain. A folded crease within one half (the narrowing folds of a
/// crane's leg) keeps its fold: that half turns as one.
pub fn reverse_fold_targets(paper: &Paper, f: FaceId, line: &CreaseLine, outside: bool) -> Result<(FaceId, Vec<(EdgeId, f64)>), HingeError> {
    let pi = std::f64::consts::PI;
    let tip = flap_about(paper, f, line).ok_or(HingeError::NotAHinge)?;
    let in_tip = |g: FaceId| tip.binary_search(&g).is_ok();
    // The creases of the line between the tip (t) and the rest of the flap (s).
    let bounds: Vec<(EdgeId, FaceId, FaceId)> = line
        .creases
        .iter()
        .filter_map(|&e| {
            let [a, b] = paper.edges[e as usize].faces;
            match (in_tip(a), b != NO_FACE && in_tip(b)) {
                (true, false) if b != NO_FACE => Some((e, a, b)),
                (false, true) => Some((e, b, a)),
                _ => None,
            }
        })
        .collect();
    let Some(&(_, _, fixed)) = bounds.first() else { return Err(HingeError::NotAHinge) };
    if bounds.len() < 2 {
        return Err(HingeError::OneLayer);
    }
    // Heights in the stack, along the normal of the face that stays.
    let up = paper.face_normal(fixed);
    let height = |g: FaceId| f64::from(paper.faces[g as usize].layer) * paper.face_normal(g).dot(up).signum();
    // Where the tip's layers divide into its two halves (the two sides of
    // its spine): heights count every face of the model, so the tip's
    // layers at the line need not be numbered without gaps, nor its halves
    // hold as many layers each. Each division is tried, the middle by rank
    // first, and the first that lies flat with a valid order of its layers is taken.
    let mut at_line: Vec<f64> = bounds.iter().map(|b| height(b.1)).collect();
    at_line.sort_by(f64::total_cmp);
    at_line.dedup();
    let n = at_line.len();
    let mut divisions: Vec<usize> = (1..n).collect();
    divisions.sort_by_key(|&k| (2 * k).abs_diff(n));
    let targets_for = |middle: f64| {
        let mut targets = Vec::new();
        for &(e, t, s) in &bounds {
            // Towards the middle of the tip's layers at the line, seen from this one.
            let inwards = (middle - height(t)).signum();
            let towards = if outside { -inwards } else { inwards };
            // Turning towards the side of s its front faces is a valley fold.
            let front = paper.face_normal(s).dot(up).signum();
            targets.push((e, if towards * front > 0.0 { pi } else { -pi }));
        }
        // The tip's layers above the middle turn one way, those below the other: each half turns rigidly,
        // so a crease within a half keeps its fold (a narrowed point's inner folds), and only a crease
        // joining the halves (the spine) turns over.
        let half = |g: FaceId| (height(g) - middle).signum();
        for (e, edge) in paper.edges.iter().enumerate() {
            let e = e as EdgeId;
            let [a, b] = edge.faces;
            if b != NO_FACE && in_tip(a) && in_tip(b) && edge.fold_angle.abs() > 0.5 * pi && half(a) != half(b) {
                targets.push((e, -crate::kinematics::snapped(edge.fold_angle)));
            }
        }
        targets
    };
    divisions
        .into_iter()
        .map(|k| targets_for(0.5 * (at_line[k - 1] + at_line[k])))
        .find(|targets| crate::collapses::is_flat_state(paper, fixed, targets) && crate::collapses::layers_exist(paper, fixed, targets))
        .map(|targets| (fixed, targets))
        .ok_or(HingeError::NotFlat)
}

/// The crease whose crease-pattern segment passes through `point` (the
/// nearest, within [`SEGMENT_TOLERANCE`]), in any face.
pub fn crease_at_cp(paper: &Paper, point: DVec2) -> Option<EdgeId> {
    (0..paper.edges.len() as EdgeId)
        .filter(|&e| paper.edges[e as usize].is_crease())
        .map(|e| {
            let edge = &paper.edges[e as usize];
            (distance_to_segment(point, paper.cp[edge.a as usize], paper.cp[edge.b as usize]), e)
        })
        .filter(|&(d, _)| d <= SEGMENT_TOLERANCE)
        .min_by(|x, y| x.0.total_cmp(&y.0))
        .map(|(_, e)| e)
}

/// +1 when turning by a positive angle (right-handed about crease `e`'s
/// first → second vertex) first carries the point `pressed` towards the
/// viewer (+z), −1 when away; +1 when it moves across the view (a face
/// standing on edge). Valley and mountain, as the viewer sees them.
pub fn towards_viewer_sign(paper: &Paper, e: EdgeId, pressed: DVec3) -> f64 {
    let edge = &paper.edges[e as usize];
    let (a, b) = (paper.pos[edge.a as usize], paper.pos[edge.b as usize]);
    let direction = (b - a).normalize_or_zero();
    let motion = direction.cross((pressed - a).reject_from_normalized(direction));
    if motion.z < -1e-9 {
        -1.0
    } else {
        1.0
    }
}

/// The line of creases that holds crease `e`.
///
/// Only creases nearly parallel to it can be on it (a line's creases are
/// joined when they are parallel to within 1e-6, as [`crease_lines`] joins
/// them): the lines are made of those alone, a hundred times looser.
pub fn line_of(paper: &Paper, e: EdgeId) -> Option<CreaseLine> {
    let edge = paper.edges.get(e as usize).filter(|edge| edge.is_crease())?;
    let direction = |edge: &crate::model::Edge| (paper.pos[edge.b as usize] - paper.pos[edge.a as usize]).normalize_or_zero();
    let d = direction(edge);
    let parallel: Vec<EdgeId> = (0..paper.edges.len() as EdgeId)
        .filter(|&k| {
            let other = &paper.edges[k as usize];
            k == e || (other.is_crease() && direction(other).dot(d).abs() >= 1.0 - 1e-4)
        })
        .collect();
    crease_lines_among(paper, parallel).into_iter().find(|line| line.creases.contains(&e))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::split::split_faces_along_segments;
    use glam::DVec2;

    /// The unit square with both diagonals and both midlines creased.
    fn base_creases() -> Paper {
        let mut paper = Paper::square();
        // Each piece within one face (a segment cuts the face holding its middle).
        let c = DVec2::new(0.5, 0.5);
        let segments = [
            [DVec2::new(0.0, 0.0), DVec2::new(1.0, 1.0)],
            [DVec2::new(1.0, 0.0), c],
            [c, DVec2::new(0.0, 1.0)],
            [DVec2::new(0.5, 0.0), c],
            [c, DVec2::new(0.5, 1.0)],
            [DVec2::new(0.0, 0.5), c],
            [c, DVec2::new(1.0, 0.5)],
        ];
        for s in segments {
            let cut = split_faces_along_segments(&mut paper, &[s]);
            assert!(!cut.is_empty());
        }
        paper
    }

    #[test]
    fn the_four_base_creases_make_four_lines_of_two_creases_each() {
        let paper = base_creases();
        assert_eq!(paper.faces.len(), 8);
        let lines = crease_lines(&paper);
        assert_eq!(lines.len(), 4);
        for line in &lines {
            assert_eq!(line.creases.len(), 2, "{line:?}");
            let (a, b) = line.ends();
            // Every line crosses the whole sheet, through its centre.
            assert!(line.distance(DVec3::new(0.5, 0.5, 0.0)) < 1e-12);
            assert!(a.distance(b) >= 1.0 - 1e-12);
        }
    }

    #[test]
    fn a_corner_face_hinges_on_all_four_lines_with_the_half_on_its_side() {
        let paper = base_creases();
        let press = DVec3::new(0.9, 0.15, 0.0);
        let f = paper.face_at_cp(DVec2::new(0.9, 0.15)).unwrap();
        let hinges = hinges_of(&paper, f, press);
        assert_eq!(hinges.len(), 4);
        for hinge in &hinges {
            // Each flap is half the sheet: four of the eight triangles, all on the press's side.
            let flap = flap_about(&paper, f, &hinge.line).expect("a flap");
            assert_eq!(flap.len(), 4);
            let side = |p: DVec3| (p - hinge.line.point).cross(hinge.line.direction).z.signum();
            for &g in &flap {
                assert_eq!(side(paper.face_centroid(g)), side(press));
            }
            // The hinge's crease bounds it.
            assert!(paper.edges[hinge.edge as usize].faces.iter().any(|g| flap.contains(g)));
        }
        // The main diagonal is among them, though no crease of the pressed face lies on it.
        let diagonal = hinges
            .iter()
            .find(|h| h.line.direction.dot(DVec3::new(1.0, 1.0, 0.0).normalize()).abs() > 1.0 - 1e-12)
            .unwrap();
        assert!(diagonal.line.creases.iter().all(|e| !paper.faces[f as usize].edges.contains(e)));
    }

    #[test]
    fn a_crease_that_stops_inside_the_sheet_is_no_hinge() {
        let mut paper = Paper::square();
        split_faces_along_segments(&mut paper, &[[DVec2::new(0.0, 0.5), DVec2::new(1.0, 0.5)]]);
        // Half a line, from the middle of the sheet up to its top edge.
        let cut = split_faces_along_segments(&mut paper, &[[DVec2::new(0.5, 0.5), DVec2::new(0.5, 1.0)]]);
        assert_eq!(cut.len(), 1);
        let f = paper.face_at_cp(DVec2::new(0.9, 0.1)).unwrap();
        let hinges = hinges_of(&paper, f, DVec3::new(0.9, 0.1, 0.0));
        // Only the midline: the flap about the vertical line would go round its lower end.
        assert_eq!(hinges.len(), 1);
        assert!(hinges[0].line.direction.dot(DVec3::X).abs() > 1.0 - 1e-12);
    }

    #[test]
    fn creases_of_two_layers_at_one_place_make_one_line() {
        // The sheet folded in half (the upper half on the lower), then creased through both layers.
        let mut paper = Paper::square();
        split_faces_along_segments(&mut paper, &[[DVec2::new(0.0, 0.5), DVec2::new(1.0, 0.5)]]);
        for p in &mut paper.pos {
            if p.y > 0.5 + 1e-9 {
                *p = DVec3::new(p.x, 1.0 - p.y, 0.0);
            }
        }
        split_faces_along_segments(
            &mut paper,
            &[[DVec2::new(0.25, 0.0), DVec2::new(0.25, 0.5)], [DVec2::new(0.25, 1.0), DVec2::new(0.25, 0.5)]],
        );
        let lines = crease_lines(&paper);
        let vertical: Vec<&CreaseLine> = lines.iter().filter(|l| l.direction.dot(DVec3::Y).abs() > 1.0 - 1e-9).collect();
        assert_eq!(vertical.len(), 1);
        assert_eq!(vertical[0].creases.len(), 2);
        // Pressed on the lower layer's left part: the flap is the left part of both layers, joined at the fold.
        let f = paper.face_at_cp(DVec2::new(0.1, 0.1)).unwrap();
        let flap = flap_about(&paper, f, vertical[0]).unwrap();
        assert_eq!(flap.len(), 2);
        for g in flap {
            assert!(paper.face_cp_centroid(g).x < 0.25);
        }
    }
}
