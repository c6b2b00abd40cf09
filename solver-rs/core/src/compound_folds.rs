//! Compound folds by hand — the petal fold, the open sink, the squash fold,
//! the rabbit ear: the pressed face turns over one of its creases, flat,
//! and the rest of the paper moves as little as it must, folding and
//! unfolding whatever creases that takes. (Without its squash lines a flap
//! can only turn over whole, and a triangle without its rabbit-ear lines
//! has no ear: `crate::squash_lines` and `crate::rabbit_ear_lines` make
//! them, and the least motion on them is the fold the person means; the
//! layers of a rabbit ear's flap are held together, `plan_together`.)
//!
//! In a flat state every face lies in the table's plane, and a flat fold
//! moves each face by a motion of the plane: the identity (it stays), or a
//! composition of reflections across crease lines. Across a crease shared
//! by faces g and h, either the crease keeps its state (h moves as g does)
//! or it changes — folds flat, or unfolds — and h moves as g does after a
//! reflection across the crease's line as it lies now. The pressed face is
//! given its reflection across the chosen crease, the face across that
//! crease stays, and a branch-and-bound search over the faces finds the
//! choice of motions that agrees across every crease and moves the least
//! paper (by area). Agreement across every crease is Kawasaki's theorem at
//! every vertex; which way each changed crease folds (mountain or valley)
//! is the layer order's business, not this module's.

use glam::{DAffine2, DMat2, DVec2};

use crate::model::{EdgeId, FaceId, Paper, FLAT_ANGLE};

/// Vertices this close to the table's plane (world units) count as on it.
const FLAT: f64 = 1e-6;
/// Two motions of the plane agree when their coefficients differ by less:
/// recorded creases end on the 2⁻²⁰ grid of the sheet, so the pieces of one
/// line in different faces bend off it by up to about 1e-5 radians, and
/// motions composed of a few reflections across them agree to some 1e-5
/// (`hinges::LINE_TOLERANCE`, the same allowance for creases on one line).
const SAME: f64 = crate::hinges::LINE_TOLERANCE;
/// The layer solver's settings for Tsuru's own flat states: faces that meet
/// along a crease drawn by hand overlap by up to about 1e-6 (the grid the
/// creases end on), so overlaps and crossings are read to 1e-5 of the
/// model's size — above that noise, far below any flap a person folds.
const LAYERS: crate::layer_order::LayerDef = crate::layer_order::LayerDef { tolerance: 1e-5, scale: None, max_guesses: 1_000_000, max_pairs: None };
/// The search gives up after visiting this many partial choices.
const MAX_NODES: usize = 200_000;

/// A flat fold planned on a flat model: how each face moves, and the
/// creases that change.
#[derive(Clone, Debug, PartialEq)]
pub struct CompoundFold {
    /// The face across the pressed crease: it stays where it is.
    pub fixed: FaceId,
    /// Each face's motion in the table's plane (the identity for those that stay).
    pub motions: Vec<DAffine2>,
    /// The creases that fold flat (`true`) or unfold (`false`).
    pub changes: Vec<(EdgeId, bool)>,
}

impl CompoundFold {
    /// Whether face `f` moves.
    pub fn moves(&self, f: FaceId) -> bool {
        !same(self.motions[f as usize], DAffine2::IDENTITY)
    }
}

/// Why no compound fold was planned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CompoundError {
    /// The model is not lying flat on the table.
    NotFlat,
    /// The crease is not one of the pressed face's, or not between two faces.
    NotACrease,
    /// No choice of creases lets the face turn over flat.
    Impossible,
    /// The search ran out of steps.
    TooComplex,
    /// No order of the layers allows the fold: these two faces would have
    /// to pass through each other.
    Blocked { faces: (FaceId, FaceId) },
    /// A squash fold whose flap would turn over whole, not open: it has no
    /// spine on the hinge to press down (see `crate::squash_lines`).
    NotOpened,
    /// A rabbit ear with no ear: the triangle has no lines meeting inside it
    /// to fold on (see `crate::rabbit_ear_lines`).
    NoEar,
}

impl CompoundError {
    pub fn reason(self) -> &'static str {
        match self {
            CompoundError::NotFlat => "not-flat",
            CompoundError::NotACrease => "not-a-hinge",
            CompoundError::Impossible => "cannot-fold",
            CompoundError::TooComplex => "too-complex",
            CompoundError::Blocked { .. } => "blocked",
            CompoundError::NotOpened => "not-a-squash",
            CompoundError::NoEar => "not-a-rabbit-ear",
        }
    }
}

impl std::fmt::Display for CompoundError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CompoundError::NotFlat => f.write_str("a compound fold needs the model lying flat"),
            CompoundError::NotACrease => f.write_str("the face does not turn about that crease"),
            CompoundError::Impossible => f.write_str("the paper cannot fold flat that way: no creases let this face turn over"),
            CompoundError::TooComplex => f.write_str("too many creases to work out this fold"),
            CompoundError::Blocked { faces } => write!(
                f,
                "the paper cannot fold that way: layers {} and {} would have to pass through each other",
                faces.0, faces.1
            ),
            CompoundError::NoEar => f.write_str(
                "a rabbit ear folds two sides of a triangle onto its third along lines that meet inside it: this triangle has none to fold on",
            ),
            CompoundError::NotOpened => f.write_str(
                "a squash fold opens a flap of two layers folded along a spine that meets its hinge: this flap would only turn over whole",
            ),
        }
    }
}

/// The reflection of the plane across the line through `a` and `b`.
fn reflection(a: DVec2, b: DVec2) -> DAffine2 {
    let d = (b - a).normalize();
    let m = DMat2::from_cols(DVec2::new(2.0 * d.x * d.x - 1.0, 2.0 * d.x * d.y), DVec2::new(2.0 * d.x * d.y, 2.0 * d.y * d.y - 1.0));
    DAffine2 { matrix2: m, translation: a - m * a }
}

fn same(p: DAffine2, q: DAffine2) -> bool {
    let (p, q) = (p.to_cols_array(), q.to_cols_array());
    p.iter().zip(&q).all(|(x, y)| (x - y).abs() < SAME)
}

/// A flat fold turning face `f` over its crease `e` (folding `e` flat, or
/// unfolding it), the face across `e` staying, moving as little paper as
/// the creases allow. Ties go to the first found (faces in handle order).
pub fn plan(paper: &Paper, f: FaceId, e: EdgeId) -> Result<CompoundFold, CompoundError> {
    plan_together(paper, f, e, &[])
}

/// [`plan`], each group of faces in `together` taking one motion (layers
/// lying exactly on one another that the fold takes as one: a rabbit ear
/// of a flap of several layers).
pub fn plan_together(paper: &Paper, f: FaceId, e: EdgeId, together: &[Vec<FaceId>]) -> Result<CompoundFold, CompoundError> {
    if paper.pos.iter().any(|p| p.z.abs() > FLAT) {
        return Err(CompoundError::NotFlat);
    }
    let edge = paper.edges.get(e as usize).ok_or(CompoundError::NotACrease)?;
    if !edge.is_crease() || !edge.faces.contains(&f) {
        return Err(CompoundError::NotACrease);
    }
    let fixed = if edge.faces[0] == f { edge.faces[1] } else { edge.faces[0] };
    let flat = |p: glam::DVec3| DVec2::new(p.x, p.y);
    let mirror: Vec<Option<DAffine2>> = paper
        .edges
        .iter()
        .map(|edge| edge.is_crease().then(|| reflection(flat(paper.pos[edge.a as usize]), flat(paper.pos[edge.b as usize]))))
        .collect();
    let neighbours: Vec<Vec<(EdgeId, FaceId)>> = paper
        .faces
        .iter()
        .enumerate()
        .map(|(g, face)| {
            face.edges
                .iter()
                .filter(|&&k| paper.edges[k as usize].is_crease())
                .map(|&k| {
                    let faces = paper.edges[k as usize].faces;
                    (k, if faces[0] as usize == g { faces[1] } else { faces[0] })
                })
                .collect()
        })
        .collect();
    let mut partners: Vec<Vec<FaceId>> = vec![Vec::new(); paper.faces.len()];
    for group in together {
        for &g in group {
            if let Some(list) = partners.get_mut(g as usize) {
                list.extend(group.iter().copied().filter(|&h| h != g && (h as usize) < paper.faces.len()));
            }
        }
    }
    let mut search = Search {
        mirror: &mirror,
        neighbours: &neighbours,
        partners: &partners,
        area: (0..paper.faces.len() as FaceId).map(|g| paper.face_cp_area(g)).collect(),
        motions: vec![None; paper.faces.len()],
        best: None,
        nodes: 0,
    };
    search.motions[fixed as usize] = Some(DAffine2::IDENTITY);
    search.motions[f as usize] = Some(mirror[e as usize].expect("a crease"));
    if partners[f as usize].contains(&fixed) {
        return Err(CompoundError::Impossible);
    }
    let cost = search.area[f as usize];
    search.run(cost);
    if search.nodes > MAX_NODES {
        return Err(CompoundError::TooComplex);
    }
    let (_, motions) = search.best.ok_or(CompoundError::Impossible)?;
    let changes = paper
        .edges
        .iter()
        .enumerate()
        .filter(|(_, edge)| edge.is_crease() && !same(motions[edge.faces[0] as usize], motions[edge.faces[1] as usize]))
        .map(|(k, edge)| (k as EdgeId, edge.fold_angle.abs() < FLAT_ANGLE))
        .collect();
    Ok(CompoundFold { fixed, motions, changes })
}

/// Whether the planned fold opens the flap of face `f` about the line of
/// its crease `e` (some of the flap moves as `f` does, some not): what a
/// squash fold does and a plain fold of the flap does not.
pub fn opens_flap(paper: &Paper, plan: &CompoundFold, f: FaceId, e: EdgeId) -> bool {
    let flap = crate::hinges::line_of(paper, e).and_then(|line| crate::hinges::flap_about(paper, f, &line));
    flap.is_some_and(|flap| flap.iter().any(|&g| !same(plan.motions[g as usize], plan.motions[f as usize])))
}

/// Whether at least `count` of the creases the planned fold changes meet
/// at one vertex (a rabbit ear changes four at its ear's base).
pub fn creases_meet(paper: &Paper, plan: &CompoundFold, count: usize) -> bool {
    let mut at = vec![0usize; paper.pos.len()];
    for &(k, _) in &plan.changes {
        let edge = &paper.edges[k as usize];
        at[edge.a as usize] += 1;
        at[edge.b as usize] += 1;
    }
    at.iter().any(|&n| n >= count)
}

struct Search<'a> {
    mirror: &'a [Option<DAffine2>],
    neighbours: &'a [Vec<(EdgeId, FaceId)>],
    /// The faces each face must move with.
    partners: &'a [Vec<FaceId>],
    area: Vec<f64>,
    motions: Vec<Option<DAffine2>>,
    /// The least moving area found, and its motions (unreached faces stay).
    best: Option<(f64, Vec<DAffine2>)>,
    nodes: usize,
}

impl Search<'_> {
    /// The motions face `h` may take given the faces around it already
    /// chosen: as each neighbour, or as it after a reflection across the
    /// crease between them; and as each face it moves with.
    fn options(&self, h: FaceId) -> Vec<DAffine2> {
        let mut options: Option<Vec<DAffine2>> = None;
        for &(k, g) in &self.neighbours[h as usize] {
            let Some(m) = self.motions[g as usize] else { continue };
            let here = [m, m * self.mirror[k as usize].expect("a crease")];
            options = Some(match options {
                None => here.to_vec(),
                Some(list) => list.into_iter().filter(|&o| here.iter().any(|&p| same(o, p))).collect(),
            });
        }
        // And as the faces it moves with (which may be all that is chosen next to it).
        for &g in &self.partners[h as usize] {
            if let Some(m) = self.motions[g as usize] {
                options = Some(match options {
                    None => vec![m],
                    Some(list) => list.into_iter().filter(|&o| same(o, m)).collect(),
                });
            }
        }
        let mut options = options.unwrap_or_default();
        // Staying first: the cheaper branch.
        options.sort_by_key(|&o| !same(o, DAffine2::IDENTITY));
        options
    }

    fn run(&mut self, cost: f64) {
        self.nodes += 1;
        if self.nodes > MAX_NODES || self.best.as_ref().is_some_and(|(b, _)| cost >= *b - 1e-12) {
            return;
        }
        // The unchosen faces next to a moving face must be chosen; take the
        // one with the fewest options.
        let mut next: Option<(FaceId, Vec<DAffine2>)> = None;
        for (g, m) in self.motions.iter().enumerate() {
            let Some(m) = m else { continue };
            if same(*m, DAffine2::IDENTITY) {
                continue;
            }
            let partners = self.partners[g].iter().copied();
            for h in self.neighbours[g].iter().map(|&(_, h)| h).chain(partners) {
                if self.motions[h as usize].is_some() {
                    continue;
                }
                let options = self.options(h);
                if next.as_ref().is_none_or(|(_, o)| options.len() < o.len()) {
                    let empty = options.is_empty();
                    next = Some((h, options));
                    if empty {
                        return;
                    }
                }
            }
        }
        let Some((h, options)) = next else {
            // Every face next to a moving one is chosen, and every choice
            // agrees with its chosen neighbours: a flat fold.
            let motions = self.motions.iter().map(|m| m.unwrap_or(DAffine2::IDENTITY)).collect();
            self.best = Some((cost, motions));
            return;
        };
        for option in options {
            // A face that stays must agree with its neighbours already chosen, too
            // (the options did that), and with the unchosen: they stay as well.
            self.motions[h as usize] = Some(option);
            let extra = if same(option, DAffine2::IDENTITY) { 0.0 } else { self.area[h as usize] };
            self.run(cost + extra);
            self.motions[h as usize] = None;
            if self.nodes > MAX_NODES {
                return;
            }
        }
    }
}

/// How the layers of the paper that moves go, given the same motions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layering {
    /// As a hand lifts a flap: the pressed face comes up towards the viewer,
    /// and paper that moves together turns over together (its layers
    /// reversed): a petal fold.
    Lift,
    /// Turned inside out into the layers it lay between: paper that moves
    /// together keeps its order as seen, and its folds between moving faces
    /// change sense where that needs: an open sink.
    Sink,
}

/// The creases a planned fold drives, with their angles (radians), and the
/// layer of every face after it: an unfolding crease goes to 0; every crease
/// that folds goes to the half turn its place in the layers asks for (and,
/// sinking, a fold between moving faces turns to the other sense where the
/// layers ask for it). The layers come from the exact solver
/// (`crate::layer_order`) on the flat state after the fold: the faces that
/// stay keep their order, and the faces that move together keep theirs as
/// `layering` says. Refused, naming two faces that would have to pass
/// through each other, when no order of the layers allows the fold.
pub fn targets(paper: &Paper, plan: &CompoundFold, f: FaceId, e: EdgeId, layering: Layering) -> Result<Layered, CompoundError> {
    let sink = layering == Layering::Sink;
    let pi = std::f64::consts::PI;
    let lift = crate::kinematics::half_turn_towards(paper, e, f, glam::DVec3::Z).unwrap_or(pi);
    let changed: std::collections::HashMap<EdgeId, bool> = plan.changes.iter().copied().collect();
    let turns_over = |g: usize| plan.motions[g].matrix2.determinant() < 0.0;
    let flat = |v: u32| DVec2::new(paper.pos[v as usize].x, paper.pos[v as usize].y);
    let polygons: Vec<Vec<DVec2>> = paper
        .faces
        .iter()
        .enumerate()
        .map(|(g, face)| face.vertices.iter().map(|&v| plan.motions[g].transform_point2(flat(v))).collect())
        .collect();
    let flipped: Vec<bool> = (0..paper.faces.len()).map(|g| (paper.face_normal(g as FaceId).z < 0.0) != turns_over(g)).collect();
    // The state after the fold. With `upward`, each crease that comes to fold
    // between paper that moves and paper that stays (a petal fold's side
    // flaps, the layer each drags along) folds the way that first lifts the
    // moving face towards the viewer, as the hand lifting the flap takes it
    // up off the table: the side it swings round is then the side it came
    // from, not through the layers beneath. Without, the solver chooses.
    let state_of = |upward: bool| {
        let mut hinges = Vec::new();
        let mut hinge_of = std::collections::HashMap::new();
        for (k, edge) in paper.edges.iter().enumerate() {
            if !edge.is_crease() {
                continue;
            }
            let k = k as EdgeId;
            let was_folded = edge.fold_angle.abs() >= FLAT_ANGLE;
            let folded = was_folded != changed.contains_key(&k);
            let [g, h] = edge.faces;
            let inside_moving = plan.moves(g) && plan.moves(h);
            let sense = match (folded, changed.contains_key(&k)) {
                (false, _) => 0,
                (true, false) if sink && inside_moving => 0,
                (true, false) => edge.fold_angle.signum() as i8,
                (true, true) if k == e && !sink => lift.signum() as i8,
                (true, true) if upward && plan.moves(g) != plan.moves(h) => {
                    let moving = if plan.moves(g) { g } else { h };
                    crate::kinematics::half_turn_towards(paper, k, moving, glam::DVec3::Z).map_or(0, |a| a.signum() as i8)
                }
                (true, true) => 0,
            };
            let motion = plan.motions[edge.faces[0] as usize];
            hinge_of.insert(k, hinges.len());
            hinges.push(crate::layer_order::Hinge {
                f: edge.faces[0] as usize,
                g: edge.faces[1] as usize,
                a: motion.transform_point2(flat(edge.a)),
                b: motion.transform_point2(flat(edge.b)),
                folded,
                sense,
            });
        }
        (crate::layer_order::FlatState { polygons: polygons.clone(), flipped: flipped.clone(), hinges }, hinge_of)
    };
    // The order the faces keep: those that stay, and those that move together.
    let together = |g: usize, h: usize| same(plan.motions[g], plan.motions[h]);
    let drawn = crate::layer_order::order_of_layers(paper);
    let kept = |moving: bool| -> Vec<(usize, usize)> {
        drawn
            .iter()
            .copied()
            .filter(|&(u, l)| together(u, l) && plan.moves(u as FaceId) == moving)
            .map(|(u, l)| if turns_over(u) && !sink { (l, u) } else { (u, l) })
            .collect()
    };
    let (moving, still) = (kept(true), kept(false));
    let both: Vec<(usize, usize)> = moving.iter().chain(&still).copied().collect();
    // The order of the paper that stays is a preference; that of the paper that
    // moves is what a sink is (inside out), so it is never dropped.
    let solve = |state: &crate::layer_order::FlatState| {
        let mut problem = crate::layer_order::LayerProblem::new(state, &LAYERS);
        problem.solve(&both).or_else(|_| problem.solve(if sink { &moving } else { &[] }))
    };
    let lifted = state_of(!sink);
    let ((state, hinge_of), order) = match solve(&lifted.0) {
        Ok(order) => (lifted, order),
        Err(_) if !sink => {
            let free = state_of(false);
            let order = solve(&free.0);
            (free, order.map_err(blocked)?)
        }
        Err(error) => return Err(blocked(error)),
    };
    let mut targets: Vec<(EdgeId, f64)> = plan
        .changes
        .iter()
        .map(|&(k, folds)| {
            let angle = if folds { pi * f64::from(order.sense_of(&state, hinge_of[&k])) } else { 0.0 };
            (k, if folds && angle == 0.0 { lift } else { angle })
        })
        .collect();
    if sink {
        // Folds between moving faces that the layers turn inside out.
        for (k, edge) in paper.edges.iter().enumerate() {
            let k = k as EdgeId;
            let sense = if edge.is_crease() && !changed.contains_key(&k) { order.sense_of(&state, hinge_of[&k]) } else { 0 };
            if sense != 0 && edge.fold_angle.abs() >= FLAT_ANGLE && sense != edge.fold_angle.signum() as i8 {
                targets.push((k, pi * f64::from(sense)));
            }
        }
    }
    let heights = order.heights(paper.faces.len());
    let layers = heights.iter().zip(&state.flipped).map(|(&h, &flipped)| if flipped { -h } else { h }).collect();
    Ok(Layered { targets, layers })
}

fn blocked(error: crate::layer_order::LayerError) -> CompoundError {
    match error {
        crate::layer_order::LayerError::NoOrder { faces } => CompoundError::Blocked { faces: (faces.0 as FaceId, faces.1 as FaceId) },
        crate::layer_order::LayerError::TooHard | crate::layer_order::LayerError::TooLarge { .. } => CompoundError::TooComplex,
    }
}

/// What a planned fold drives: each changing crease with its angle
/// (radians), and every face's layer after it.
#[derive(Clone, Debug, PartialEq)]
pub struct Layered {
    pub targets: Vec<(EdgeId, f64)>,
    pub layers: Vec<i32>,
}
