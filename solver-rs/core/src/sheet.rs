//! The sheet as the UI drives it: the paper model with its spring network,
//! and the operations of the paper's sections 3.2–3.4 — the axis rule,
//! rotating a face about a crease, creasing through every layer, squash.

use std::f64::consts::FRAC_PI_2;

use glam::{DQuat, DVec2, DVec3};

use crate::kinematics;
use crate::layers;
use crate::model::{EdgeId, FaceId, Paper};
use crate::plain::MinMax;
use crate::split::{split_faces_by_wedge, Wedge};
use crate::springs::{relax, NewtonScratch, SolveReport, SolverDef, SpringNetwork};

/// Why an operation was refused. Nothing changes when one is returned.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SheetError {
    NoSuchFace,
    NoSuchEdge,
    /// The edge is not a crease of that face.
    NotAnAxis,
    /// A rotation is in progress (or none is, for `set_rotation`).
    RotationState,
    /// A NaN or infinite argument.
    NotFinite,
    /// The fold leaves the paper flat, but no order of its layers exists:
    /// these two faces would have to pass through each other.
    Blocked { faces: (FaceId, FaceId) },
    /// One crease given two different angles at once.
    Contradictory { edge: EdgeId },
    /// The fold would stack more layers over one another than the layer
    /// solve's budget for a model of this size works out
    /// (`layer_order::PAIRS_PER_FACE`): `pairs` candidate pairs of faces, of
    /// at most `budget`.
    TooThick { pairs: usize, budget: usize },
    /// The springs could not follow the fold within its budget: the paper
    /// would have to stretch (a face turned against the creases that hold it).
    Stretches,
}

impl SheetError {
    /// A short stable code.
    pub fn reason(&self) -> &'static str {
        match self {
            SheetError::NoSuchFace | SheetError::NoSuchEdge => "not-there",
            SheetError::NotAnAxis => "not-an-axis",
            SheetError::RotationState => "rotation-state",
            SheetError::NotFinite => "not-finite",
            SheetError::Blocked { .. } => "blocked",
            SheetError::Contradictory { .. } => "contradictory",
            SheetError::TooThick { .. } => "too-thick",
            SheetError::Stretches => "stretches",
        }
    }
}

/// How far short of a rotation's end (a fraction of its angle) its creases'
/// angles are read before they are read at the end (`Sheet::end_rotation`).
const APPROACH_SHORT: f64 = 1e-4;

/// How a frame of an animated collapse relaxes, on a copy of the sheet:
/// a short budget, enough for the paper to bend as paper would on the way.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameDef {
    pub max_iterations: u32,
    pub tolerance: f64,
}

pub const FRAME: FrameDef = FrameDef { max_iterations: 100, tolerance: 1e-4 };

impl std::fmt::Display for SheetError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            SheetError::NoSuchFace => "no such face",
            SheetError::NoSuchEdge => "no such edge",
            SheetError::NotAnAxis => "the edge is not a crease of that face",
            SheetError::RotationState => "a rotation must be begun before it is set, and ended before anything else",
            SheetError::NotFinite => "an argument is not a finite number",
            SheetError::Stretches => "the paper cannot follow that fold without stretching",
            SheetError::Contradictory { edge } => return write!(f, "crease {edge} is given two different angles"),
            SheetError::TooThick { budget, .. } => {
                return write!(
                    f,
                    "the paper is too thick to fold there: more than {budget} pairs of layers would lie over one another (at most {} for each face of the model); fold fewer layers",
                    crate::layer_order::PAIRS_PER_FACE
                )
            }
            SheetError::Blocked { faces } => {
                return write!(
                    f,
                    "the paper cannot fold that way: layers {} and {} would have to pass through each other",
                    faces.0, faces.1
                )
            }
        })
    }
}

/// A collapse whose creases' angles leave some spring stretched by more than
/// this (relative) is refused at once: angles that fit together leave only
/// the grid's rounding (the gallery crane's collapses: below 10⁻⁵), angles
/// that do not tear faces apart by far more; settling such paper for its
/// whole budget took 130 ms on 4 faces before it was refused all the same.
const TORN: f64 = 1e-2;

/// A live flap's turn is checked for contact at least this often (radians):
/// a face of a few hundredths of the sheet is not passed through between
/// two checks of a flap as long as the sheet.
const CONTACT_STEP: f64 = 0.02;

/// A face being rotated about one of its creases.
#[derive(Clone, Debug)]
struct Rotation {
    face: FaceId,
    /// A point on the axis and its unit direction (from the edge's vertex a to b).
    origin: DVec3,
    axis: DVec3,
    /// The face's vertices and their positions when the rotation began.
    base: Vec<(usize, DVec3)>,
    /// The other vertices of the flap hinged on the axis (see `flap_of`) and
    /// their positions when the rotation began: the rigid prediction of
    /// where the rest of the paper goes.
    flap: Vec<(usize, DVec3)>,
    /// Every vertex position when the rotation began.
    before: Vec<DVec3>,
    /// Per vertex, whether it turns (in `base` or `flap`).
    turns: Vec<bool>,
    /// Every crease's fold angle and sense when the rotation began (the
    /// springs update them on the way), for a refused end.
    angles_before: Vec<(f64, i8)>,
    /// A flap turned rigidly (`begin_flap_rotation`): its end is exact, and
    /// a flat end no order of the layers allows is refused. A face turned
    /// with the springs taking up the rest (`begin_rotation`) ends only as
    /// near its place as they relax (some 10⁻⁴), too far for the exact
    /// solver's tolerance to judge: its layers are the solver's when it
    /// finds an order, else the heuristics'.
    rigid: bool,
    angle: f64,
    /// The faces that turn (every vertex of theirs turned), those that do
    /// not, and every face's layer when the rotation began.
    moving: Vec<FaceId>,
    still: Vec<FaceId>,
    layers_before: Vec<i32>,
    /// Past a quarter turn the turning faces are drawn at the layers they
    /// come to lie on (see `landing_layers`): whether they are now.
    landing: bool,
    /// A rigid turn stopped where a turning face met a still one (the two):
    /// `set_rotation` turns no further towards it (`crate::contact`).
    contact: Option<(FaceId, FaceId)>,
    /// Whether it stops at contact: a turn by hand (`stop_at_contact`),
    /// not a recorded fold made again (its angle was reached clear once).
    stops: bool,
    /// The still faces indexed for contact, made at the first step of a
    /// turn that stops (they do not move while the flap turns: made once,
    /// not every frame).
    still_faces: Option<crate::contact::StillFaces>,
    /// The springs are ordered outward from the turning face's vertices (see
    /// `SpringNetwork::order_outward_from`) before the first relaxation that
    /// moves anything: a rigid turn relaxes nothing, and its springs keep
    /// their order. The seeds until then (None: so ordered, to be put back
    /// in canonical order at the end).
    springs_from: Option<Vec<bool>>,
    /// The creases whose fold angle a rigid turn changes: those with a face
    /// that turns and one that does not, or with a face holding a turning
    /// vertex without turning whole. (The others keep theirs: two faces that
    /// turn together keep their dihedral, two that stay are where they were.)
    hinge_creases: Vec<EdgeId>,
}

#[derive(Clone, Debug)]
pub struct Sheet {
    pub paper: Paper,
    pub def: SolverDef,
    network: SpringNetwork,
    inverse_mass: Vec<f64>,
    rotation: Option<Rotation>,
    scratch: NewtonScratch,
    /// What the layer solver learnt of the faces' geometry at the last flat
    /// fold (`solve_layers`): reused for the faces that have not moved since.
    layer_cache: crate::layer_order::LayerCache,
    /// A fold no order of the layers allows is refused (`Blocked`) — what a
    /// live gesture gets. A replay of a recorded log clears it: a step
    /// recorded before the layer solver judged folds keeps the layers its
    /// motion gave, so that a link or a gallery file made then still opens.
    pub refuse_blocked: bool,
}

impl Default for Sheet {
    fn default() -> Self {
        Self::new(Paper::square())
    }
}

impl Sheet {
    pub fn new(paper: Paper) -> Self {
        let mut sheet = Sheet {
            paper,
            def: SolverDef::default(),
            network: SpringNetwork::default(),
            inverse_mass: Vec::new(),
            rotation: None,
            scratch: NewtonScratch::default(),
            layer_cache: Default::default(),
            refuse_blocked: true,
        };
        sheet.rebuild_springs();
        sheet
    }

    /// The layer solver's memo (see `layer_order::LayerCache`): taken out of
    /// a sheet and put into the one that replaces it (a restored snapshot),
    /// it carries over what still holds.
    pub fn take_layer_cache(&mut self) -> crate::layer_order::LayerCache {
        std::mem::take(&mut self.layer_cache)
    }

    pub fn set_layer_cache(&mut self, cache: crate::layer_order::LayerCache) {
        self.layer_cache = cache;
    }

    pub fn layer_cache(&self) -> &crate::layer_order::LayerCache {
        &self.layer_cache
    }

    pub fn network(&self) -> &SpringNetwork {
        &self.network
    }

    /// After a change of topology: springs anew, nothing kinematic.
    fn rebuild_springs(&mut self) {
        self.network = SpringNetwork::build(&self.paper);
        self.inverse_mass = vec![1.0; self.paper.vertex_count()];
    }

    pub fn max_spring_error(&self) -> f64 {
        self.network.max_relative_error(&self.paper.pos)
    }

    /// Relaxes the springs within a budget of iterations; fold angles follow.
    pub fn relax(&mut self, max_iterations: u32, tolerance: f64) -> SolveReport {
        let def = SolverDef {
            max_iterations,
            tolerance,
            ..self.def
        };
        // At rest already (every frame of a rigid turn): nothing to relax.
        let error = self.network.max_relative_error(&self.paper.pos);
        let report = if error <= tolerance {
            SolveReport { iterations: 0, max_error: error, settled: true }
        } else {
            if let Some(rotation) = self.rotation.as_mut() {
                if let Some(seeds) = rotation.springs_from.take() {
                    self.network.order_outward_from(&seeds);
                }
            }
            relax(&self.network, &mut self.paper.pos, &self.inverse_mass, &def, &mut self.scratch)
        };
        match &self.rotation {
            // Nothing relaxed during a rigid turn (every turning vertex is held): only the
            // placement moved the paper, and only its hinges' angles changed.
            Some(rotation) if rotation.rigid && report.iterations == 0 => self.paper.update_fold_angles_of(&rotation.hinge_creases),
            _ => self.paper.update_fold_angles(),
        }
        if self.rotation.is_none() {
            self.keep_on_the_table();
        }
        report
    }

    /// Settling a tangled sheet (a face flipped over within its plane, as a
    /// damaged snapshot may hold) drags it off as a whole, some units per
    /// settle; past half the bound a snapshot holds (`snapshot::MAX_COORDINATE`)
    /// the paper is moved back as a whole, its box centred on the origin (no
    /// spring, angle or layer changes), so that its own snapshot always opens.
    fn keep_on_the_table(&mut self) {
        let far = crate::snapshot::MAX_COORDINATE / 2.0;
        if self.paper.pos.iter().all(|p| p.abs().max_element() <= far) {
            return;
        }
        let (lo, hi) = self.paper.pos.iter().fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| (lo.least(*p), hi.most(*p)));
        let centre = 0.5 * (lo + hi);
        if centre.is_finite() {
            self.paper.pos.iter_mut().for_each(|p| *p -= centre);
        }
    }

    /// Creases every layer under a drawn fold line. Returns the new creases.
    pub fn crease(&mut self, wedge: &Wedge) -> Result<Vec<EdgeId>, SheetError> {
        if self.rotation.is_some() {
            return Err(SheetError::RotationState);
        }
        Ok(self.cut(|paper| split_faces_by_wedge(paper, wedge)))
    }

    /// Makes the creases `split` cuts, the layer solver told which face
    /// each half was cut from; the new creases.
    fn cut(&mut self, split: impl FnOnce(&mut Paper) -> Vec<EdgeId>) -> Vec<EdgeId> {
        let before = if self.layer_cache.has_order() { crate::layer_order::face_identities(&self.paper) } else { Vec::new() };
        let creases = split(&mut self.paper);
        if !creases.is_empty() {
            self.layer_cache.note_cuts(&self.paper, &before, &creases);
            self.rebuild_springs();
        }
        creases
    }

    /// Creases along crease-pattern segments (a recorded fold line's replay).
    pub fn crease_along(&mut self, segments: &[[DVec2; 2]]) -> Result<Vec<EdgeId>, SheetError> {
        if self.rotation.is_some() {
            return Err(SheetError::RotationState);
        }
        Ok(self.cut(|paper| crate::split::split_faces_along_segments(paper, segments)))
    }

    /// The axis rule of the paper's section 3.2: for a press at `point` on
    /// face `f`, the crease of that face on the opposite side of the press,
    /// seen from the face's centre (people hold paper far from the fold).
    /// None if the face has no crease.
    pub fn axis_for(&self, f: FaceId, point: DVec3) -> Option<EdgeId> {
        if f as usize >= self.paper.faces.len() || !point.is_finite() {
            return None;
        }
        self.axis_for_cp(f, self.paper.cp_of_world(f, point))
    }

    /// The axis rule with the press given in crease-pattern coordinates
    /// (faces are rigid, so the rule reads the same on the unfolded sheet).
    pub fn axis_for_cp(&self, f: FaceId, press: DVec2) -> Option<EdgeId> {
        let paper = &self.paper;
        let face = paper.faces.get(f as usize)?;
        let creases: Vec<usize> = (0..face.edges.len())
            .filter(|&k| paper.edges[face.edges[k] as usize].is_crease())
            .collect();
        if creases.is_empty() {
            return None;
        }
        let centre = paper.face_cp_centroid(f);
        let away = centre - press;
        let n = face.vertices.len();
        let segment = |k: usize| (paper.cp[face.vertices[k] as usize], paper.cp[face.vertices[(k + 1) % n] as usize]);
        if away.length() > 1e-9 {
            // The border edge the ray centre → away leaves the face through.
            let mut exit: Option<(f64, usize)> = None;
            for &k in &creases {
                let (p, q) = segment(k);
                let edge = q - p;
                let denominator = away.perp_dot(edge);
                if denominator.abs() < 1e-15 {
                    continue;
                }
                let t = (p - centre).perp_dot(edge) / denominator;
                let s = (p - centre).perp_dot(away) / denominator;
                if t > 0.0 && (-1e-9..=1.0 + 1e-9).contains(&s) && exit.is_none_or(|(best, _)| t < best) {
                    exit = Some((t, k));
                }
            }
            if let Some((_, k)) = exit {
                return Some(face.edges[k]);
            }
        }
        // The ray leaves through a boundary edge: take the crease that lies
        // most nearly in the direction away from the press.
        let direction = if away.length() > 1e-9 { away.normalize() } else { DVec2::X };
        creases
            .iter()
            .map(|&k| {
                let (p, q) = segment(k);
                let towards = (0.5 * (p + q) - centre).normalize_or_zero();
                (towards.dot(direction), k)
            })
            .max_by(|a, b| a.0.total_cmp(&b.0).then(b.1.cmp(&a.1)))
            .map(|(_, k)| face.edges[k])
    }

    /// +1 when a turn of face `f` about its edge `e` by a positive angle
    /// (right-handed about the edge's a → b, the rotation gesture's sense)
    /// first moves the face's crease-pattern point `at` towards `towards`,
    /// −1 otherwise: how a script asks for a fold that lifts a flap
    /// towards the viewer.
    pub fn turn_sense(&self, f: FaceId, e: EdgeId, at: DVec2, towards: DVec3) -> Result<f64, SheetError> {
        if f as usize >= self.paper.faces.len() {
            return Err(SheetError::NoSuchFace);
        }
        let edge = self.paper.edges.get(e as usize).ok_or(SheetError::NoSuchEdge)?;
        let (a, b) = (self.paper.pos[edge.a as usize], self.paper.pos[edge.b as usize]);
        let velocity = (b - a).cross(self.paper.world_of_cp(f, at) - a);
        Ok(if velocity.dot(towards) > 0.0 { 1.0 } else { -1.0 })
    }

    /// Starts rotating face `f` about its crease `e`: the face becomes
    /// kinematic (its vertices follow the rotation exactly), the rest of the
    /// sheet follows through the springs.
    pub fn begin_rotation(&mut self, f: FaceId, e: EdgeId) -> Result<(), SheetError> {
        if self.rotation.is_some() {
            return Err(SheetError::RotationState);
        }
        let face = self.paper.faces.get(f as usize).ok_or(SheetError::NoSuchFace)?;
        let edge = self.paper.edges.get(e as usize).ok_or(SheetError::NoSuchEdge)?;
        if !edge.is_crease() || !face.edges.contains(&e) {
            return Err(SheetError::NotAnAxis);
        }
        let (a, b) = (self.paper.pos[edge.a as usize], self.paper.pos[edge.b as usize]);
        let axis = (b - a).normalize_or_zero();
        if axis == DVec3::ZERO {
            return Err(SheetError::NotAnAxis);
        }
        let base: Vec<usize> = face.vertices.iter().map(|&v| v as usize).collect();
        let predicted = if self.def.predict_flap {
            flap_vertices(&self.paper, f, e)
        } else {
            Vec::new()
        };
        let flap: Vec<usize> = predicted.into_iter().filter(|v| !face.vertices.contains(&(*v as u32))).collect();
        self.open_rotation(f, a, axis, &base, &flap, false);
        Ok(())
    }

    /// Starts turning a whole flap about a crease `e` of its hinge line
    /// (`crate::hinges`): every vertex of the faces `flap` (which hold `f`)
    /// follows the rotation exactly, the rest of the sheet stays. For a
    /// flap that stops at the line, the motion is rigid and exact.
    pub fn begin_flap_rotation(&mut self, f: FaceId, e: EdgeId, flap: &[FaceId]) -> Result<(), SheetError> {
        if self.rotation.is_some() {
            return Err(SheetError::RotationState);
        }
        if f as usize >= self.paper.faces.len() || flap.iter().any(|&g| g as usize >= self.paper.faces.len()) {
            return Err(SheetError::NoSuchFace);
        }
        let edge = self.paper.edges.get(e as usize).ok_or(SheetError::NoSuchEdge)?;
        if !edge.is_crease() || !flap.contains(&f) || !edge.faces.iter().any(|g| flap.contains(g)) {
            return Err(SheetError::NotAnAxis);
        }
        let (a, b) = (self.paper.pos[edge.a as usize], self.paper.pos[edge.b as usize]);
        let axis = (b - a).normalize_or_zero();
        if axis == DVec3::ZERO {
            return Err(SheetError::NotAnAxis);
        }
        let mut base: Vec<usize> = flap
            .iter()
            .flat_map(|&g| self.paper.faces[g as usize].vertices.iter().map(|&v| v as usize))
            .collect();
        base.sort_unstable();
        base.dedup();
        self.open_rotation(f, a, axis, &base, &[], true);
        Ok(())
    }

    /// The rotation about the line through `origin` along `axis`: `base`
    /// vertices kinematic, `flap` vertices moved along as a prediction.
    fn open_rotation(&mut self, f: FaceId, origin: DVec3, axis: DVec3, base: &[usize], flap: &[usize], rigid: bool) {
        let mut pinned = vec![false; self.paper.vertex_count()];
        for &v in base {
            pinned[v] = true;
            self.inverse_mass[v] = 0.0;
        }
        let mut turning = pinned.clone();
        for &v in flap {
            turning[v] = true;
        }
        let (moving, still) = (0..self.paper.faces.len() as FaceId)
            .partition(|&g| self.paper.faces[g as usize].vertices.iter().all(|&v| turning[v as usize]));
        let at = |v: &usize| (*v, self.paper.pos[*v]);
        let mut whole = vec![false; self.paper.faces.len()];
        for &g in &moving {
            whole[g as usize] = true;
        }
        let touched = |g: FaceId| self.paper.faces[g as usize].vertices.iter().any(|&v| turning[v as usize]);
        let hinge_creases = (0..self.paper.edges.len() as EdgeId)
            .filter(|&e| {
                let [f, g] = self.paper.edges[e as usize].faces;
                self.paper.edges[e as usize].is_crease()
                    && !(whole[f as usize] && whole[g as usize])
                    && (touched(f) || touched(g))
            })
            .collect();
        self.rotation = Some(Rotation {
            face: f,
            origin,
            axis,
            base: base.iter().map(at).collect(),
            flap: flap.iter().map(at).collect(),
            before: self.paper.pos.clone(),
            turns: turning,
            angles_before: self.paper.edges.iter().map(|e| (e.fold_angle, e.sense)).collect(),
            rigid,
            angle: 0.0,
            moving,
            still,
            layers_before: self.paper.faces.iter().map(|g| g.layer).collect(),
            landing: false,
            contact: None,
            stops: false,
            still_faces: None,
            hinge_creases,
            springs_from: Some(pinned),
        });
    }

    /// The layers the turning faces are drawn at past a quarter turn of
    /// `angle`'s sense: over (or under, turning behind) every face that
    /// stays, their own order reversed, as they will lie at the half turn.
    /// A face's layer counts along its own front normal, which the turn
    /// reverses, so no one layer could put a turning face above the stack
    /// both where it starts and where it lands: kept, it meets the layer it
    /// lands on in one plane at the end of every flat fold, drawn through
    /// it (z-fighting). The layers for the end are the solver's
    /// (`end_rotation`); these are only for the way there.
    fn landing_layers(&self, rotation: &Rotation, angle: f64) -> Vec<(FaceId, i32)> {
        let facing = |g: FaceId| self.facing_before(rotation, g);
        let height = |g: FaceId| self.height_before(rotation, g);
        let (low, high) = rotation.still.iter().fold((0, 0), |(lo, hi), &g| (lo.min(height(g)), hi.max(height(g))));
        let over = self.turns_over(rotation, angle);
        let mut order = rotation.moving.clone();
        order.sort_by_key(|&g| height(g));
        let n = order.len() as i32;
        order
            .iter()
            .enumerate()
            .map(|(rank, &g)| {
                let rank = rank as i32;
                // The half turn reverses the group: its lowest face comes to lie highest.
                let landed = if over { high + n - rank } else { low - 1 - rank };
                (g, -landed * facing(g))
            })
            .collect()
    }

    /// Turns the model over as diagrams do: half a turn about the vertical
    /// (world y) line through the middle of its extent, so that its back
    /// faces the viewer. Faces keep their layers: each face's offset is
    /// along its own normal, which turns with it.
    pub fn turn_over(&mut self) -> Result<(), SheetError> {
        if self.rotation.is_some() {
            return Err(SheetError::RotationState);
        }
        let (lo, hi) = self.paper.pos.iter().fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
        let centre = 0.5 * (lo + hi);
        for p in &mut self.paper.pos {
            *p = DVec3::new(2.0 * centre.x - p.x, p.y, 2.0 * centre.z - p.z);
        }
        Ok(())
    }

    /// Sets the rotation angle (radians, right-handed about the axis from
    /// the edge's vertex a to b) relative to where the rotation began.
    /// Whether the faces' layers changed (past a quarter turn, the turning
    /// faces are drawn at the layers they land on: `landing_layers`).
    pub fn set_rotation(&mut self, angle: f64) -> Result<bool, SheetError> {
        if !angle.is_finite() {
            return Err(SheetError::NotFinite);
        }
        let mut rotation = self.rotation.take().ok_or(SheetError::RotationState)?;
        let previous = rotation.angle;
        self.place(&rotation, angle);
        rotation.angle = angle;
        // A live flap's rigid turn stops where it meets paper that stays: the last angle clear of it,
        // looked for in steps small enough that no face is passed through between two of them (paper
        // already crossing where the turn is, as a replayed older fold may leave it, turns on).
        if rotation.rigid && rotation.stops {
            rotation.contact = None;
            self.place(&rotation, previous);
            if let Some(pair) = (previous == 0.0).then(|| self.stacked_in_the_way(&rotation, angle)).flatten() {
                // Lying flat on the turning face where it starts, a still face is met at once.
                rotation.angle = 0.0;
                rotation.contact = Some(pair);
            } else {
                // The still faces do not move while the flap turns: indexed once, as they lie where it
                // starts (a still face holding a vertex on the turning side, which does move, is
                // followed by the contact search itself).
                let still = rotation
                    .still_faces
                    .get_or_insert_with(|| crate::contact::StillFaces::new_at(&self.paper, &rotation.before, &rotation.still));
                let turn = crate::contact::first_contact(
                    &self.paper,
                    &rotation.moving,
                    still,
                    (rotation.origin, rotation.axis),
                    &rotation.before,
                    &rotation.turns,
                    (previous, angle),
                    CONTACT_STEP,
                );
                if let crate::contact::TurnContact::Met { clear, faces } = turn {
                    rotation.angle = clear;
                    rotation.contact = Some(faces);
                }
            }
            self.place(&rotation, rotation.angle);
        }
        let angle = rotation.angle;
        let landing = angle.abs() > FRAC_PI_2;
        let changed = landing != rotation.landing;
        if changed {
            rotation.landing = landing;
            self.set_layers(&rotation.layers_before);
            if landing {
                for (g, layer) in self.landing_layers(&rotation, angle) {
                    self.paper.faces[g as usize].layer = layer;
                }
            }
        }
        self.rotation = Some(rotation);
        Ok(changed)
    }

    /// Every face's layer, in handle order.
    fn set_layers(&mut self, layers: &[i32]) {
        for (face, &layer) in self.paper.faces.iter_mut().zip(layers) {
            face.layer = layer;
        }
    }

    /// +1 when face `g` faced the viewer (+z) where the rotation began, −1 when turned away.
    fn facing_before(&self, rotation: &Rotation, g: FaceId) -> i32 {
        if self.paper.face_normal_at(g, &rotation.before).z < 0.0 {
            -1
        } else {
            1
        }
    }

    /// How high face `g` lay in its stack, counted towards the viewer, where the rotation began.
    fn height_before(&self, rotation: &Rotation, g: FaceId) -> i32 {
        rotation.layers_before[g as usize] * self.facing_before(rotation, g)
    }

    /// Whether a turn by `angle`'s sense takes the turning paper up, towards
    /// the viewer: where the pressed face's middle is a quarter turn on.
    fn turns_over(&self, rotation: &Rotation, angle: f64) -> bool {
        let quarter = DQuat::from_axis_angle(rotation.axis, FRAC_PI_2.copysign(angle));
        let corners = &self.paper.faces[rotation.face as usize].vertices;
        let middle = corners.iter().map(|&v| rotation.before[v as usize]).sum::<DVec3>() / corners.len() as f64;
        (quarter * (middle - rotation.origin)).z >= 0.0
    }

    /// The turning vertices where a turn by `angle` puts them.
    fn place(&mut self, rotation: &Rotation, angle: f64) {
        let turn = DQuat::from_axis_angle(rotation.axis, angle);
        for &(v, p) in rotation.base.iter().chain(&rotation.flap) {
            self.paper.pos[v] = rotation.origin + turn * (p - rotation.origin);
        }
    }

    /// A still face stacked on a turning one, where the turn starts, on the
    /// side a turn by `angle` takes it (over it towards the viewer, under
    /// it behind): paper has no thickness, so the turn would pass through it
    /// at once. The faces stacked flat are one plane, where no crossing
    /// shows (`crate::contact`); their layers say which side each is on.
    fn stacked_in_the_way(&self, rotation: &Rotation, angle: f64) -> Option<(FaceId, FaceId)> {
        let height = |g: FaceId| self.height_before(rotation, g);
        let over = self.turns_over(rotation, angle);
        let boxes = layers::face_boxes(&self.paper, 1e-3);
        let index = crate::spatial::BoxIndex::new(rotation.still.iter().map(|&s| boxes[s as usize]));
        let mut near: Vec<u32> = Vec::new();
        rotation.moving.iter().find_map(|&m| {
            let (lo, hi) = boxes[m as usize];
            near.clear();
            near.extend(index.meeting(lo, hi));
            // In the order of the still faces' list.
            near.sort_unstable();
            near.iter()
                .map(|&k| rotation.still[k as usize])
                .filter(|&s| if over { height(s) > height(m) } else { height(s) < height(m) })
                .find(|&s| layers::stacked_within(&self.paper, m, s, crate::hinges::LINE_TOLERANCE))
                .map(|s| (m, s))
        })
    }

    /// The rotation in progress, a rigid turn by hand, stops where it meets
    /// paper that stays (`set_rotation`).
    pub fn stop_at_contact(&mut self) {
        if let Some(rotation) = self.rotation.as_mut() {
            rotation.stops = rotation.rigid;
        }
    }

    /// Where the rotation in progress stopped against paper in its way: a
    /// turning face and the still face it met (`set_rotation`).
    pub fn rotation_contact(&self) -> Option<(FaceId, FaceId)> {
        self.rotation.as_ref().and_then(|r| r.contact)
    }

    /// The axis of the rotation in progress: (point, unit direction, angle).
    pub fn rotation_axis(&self) -> Option<(DVec3, DVec3, f64)> {
        self.rotation.as_ref().map(|r| (r.origin, r.axis, r.angle))
    }

    /// Ends the rotation: the face is free again, and the faces that moved
    /// are stacked onto the layers they came to lie on. When the paper ends
    /// flat, its layers are the exact solver's (`solve_layers`), and a flap's
    /// rigid turn whose layers have no valid order is refused: the rotation
    /// ends with the paper as it was when it began, and `Blocked` names two
    /// faces (a face turned with the springs keeps the heuristics' layers).
    pub fn end_rotation(&mut self) -> Result<(), SheetError> {
        let rotation = self.rotation.take().ok_or(SheetError::RotationState)?;
        // The layers as they were when it began (not as drawn on the way: `landing_layers`).
        self.set_layers(&rotation.layers_before);
        // Met where it starts (a face stacked on it, on the side it turns to): nothing turned, and the
        // fold is refused naming the two, as a flat end no order allows is.
        if let (Some(faces), true) = (rotation.contact, rotation.angle == 0.0) {
            self.paper.pos.clone_from(&rotation.before);
            self.inverse_mass.iter_mut().for_each(|w| *w = 1.0);
            if rotation.springs_from.is_none() {
                self.network.order_canonically();
            }
            return Err(SheetError::Blocked { faces });
        }
        // A crease turned by exactly a half turn lies flat both ways, and its
        // dihedral reads ±π as rounding falls: its angles are read first
        // just short of the end, where the side it turns to still shows,
        // and then at the end, each the nearest to the one before.
        let end = self.paper.pos.clone();
        let short = DQuat::from_axis_angle(rotation.axis, rotation.angle * (1.0 - APPROACH_SHORT));
        for &(v, p) in rotation.base.iter().chain(&rotation.flap) {
            self.paper.pos[v] = rotation.origin + short * (p - rotation.origin);
        }
        self.paper.update_fold_angles();
        self.paper.pos = end;
        self.paper.update_fold_angles();
        let half_turn = DQuat::from_axis_angle(rotation.axis, 0.5 * rotation.angle);
        let landing_direction = |p: DVec3| half_turn * (p - rotation.origin);
        layers::stack_moved_faces(&mut self.paper, &rotation.before, rotation.face, landing_direction);
        self.inverse_mass.iter_mut().for_each(|w| *w = 1.0);
        if rotation.springs_from.is_none() {
            self.network.order_canonically();
        }
        self.note_rigid_turn(&rotation);
        if let Err(error) = self.solve_layers() {
            if !rotation.rigid {
                return Ok(());
            }
            self.paper.pos.clone_from(&rotation.before);
            for (edge, &(angle, sense)) in self.paper.edges.iter_mut().zip(&rotation.angles_before) {
                edge.fold_angle = angle;
                edge.sense = sense;
            }
            self.set_layers(&rotation.layers_before);
            return Err(error);
        }
        Ok(())
    }

    /// Tells the layer solver's memo that a rigid turn from flat to flat
    /// moved its faces by one isometry: they keep their own order (reversed
    /// when turned over) and their overlaps, so that only the pairs of a
    /// turned face and a still one are decided anew.
    fn note_rigid_turn(&mut self, rotation: &Rotation) {
        let flat = |pos: &[DVec3]| {
            let z0 = pos.first().map_or(0.0, |p| p.z);
            pos.iter().all(|p| (p.z - z0).abs() <= crate::layer_order::FLAT_PLANE_TOLERANCE)
        };
        if !rotation.rigid || !self.layer_cache.has_order() || !flat(&rotation.before) || !flat(&self.paper.pos) {
            return;
        }
        let before = crate::layer_order::face_identities_at(&self.paper, &rotation.before);
        let turned_over = (DQuat::from_axis_angle(rotation.axis, rotation.angle) * DVec3::Z).z < 0.0;
        self.layer_cache.note_turn(&self.paper, &before, &rotation.moving, turned_over);
    }

    /// When the paper lies flat, sets every face's layer from the exact
    /// layer solver (`layer_order::solved_layers`), keeping the order the
    /// layers give now where it is valid. `Blocked` (nothing changed) when
    /// no order exists; a search that gives up leaves the layers as they are.
    pub fn solve_layers(&mut self) -> Result<(), SheetError> {
        use crate::layer_order::{solved_layers_cached, LayerError};
        match solved_layers_cached(&self.paper, &mut self.layer_cache) {
            None | Some(Err(LayerError::TooHard)) => Ok(()),
            Some(Err(LayerError::TooLarge { pairs, budget })) if self.refuse_blocked => Err(SheetError::TooThick { pairs, budget }),
            Some(Err(LayerError::TooLarge { .. })) => Ok(()),
            Some(Err(LayerError::NoOrder { faces })) if self.refuse_blocked => Err(SheetError::Blocked { faces: (faces.0 as FaceId, faces.1 as FaceId) }),
            Some(Err(LayerError::NoOrder { .. })) => Ok(()),
            Some(Ok(layers)) => {
                for (face, layer) in self.paper.faces.iter_mut().zip(layers) {
                    face.layer = layer;
                }
                Ok(())
            }
        }
    }

    /// Folds face `f` about crease `e` by `angle` in a deterministic way, as
    /// a replay does: in increments of at most `max_step` radians, each
    /// relaxed to `self.def`'s tolerance (looser than settling's: the
    /// increments are on the way; the paper settles after the fold).
    pub fn rotate_face(&mut self, f: FaceId, e: EdgeId, angle: f64, max_step: f64) -> Result<SolveReport, SheetError> {
        if !angle.is_finite() || !max_step.is_finite() || max_step <= 0.0 {
            return Err(SheetError::NotFinite);
        }
        let before = self.paper.clone();
        self.begin_rotation(f, e)?;
        let steps = ((angle.abs() / max_step).ceil() as u32).max(1);
        let mut report = SolveReport {
            iterations: 0,
            max_error: 0.0,
            settled: true,
        };
        // Each increment has a budget (`SolverDef::max_iterations`); paper that
        // cannot follow within it (a face turned against creases that hold it)
        // is not stretched further: the fold is refused.
        let budget = self.def.max_iterations;
        for k in 1..=steps {
            self.set_rotation(angle * f64::from(k) / f64::from(steps))?;
            let step = self.relax(budget, self.def.tolerance);
            report.iterations += step.iterations;
            report.max_error = step.max_error;
            report.settled = step.settled;
            if !step.settled {
                self.rotation = None;
                self.paper = before;
                return Err(SheetError::Stretches);
            }
        }
        self.end_rotation()?;
        Ok(report)
    }

    /// A collapse: drives the creases `targets` lists to their fold angles
    /// (radians, positive valley) all at once, every other crease keeping
    /// its angle, with face `fixed` staying where it is. Every face moves
    /// rigidly by the turns of the creases between it and `fixed`, each
    /// about that crease where it lies now (`kinematics`), so a consistent
    /// set of angles — a real folded state — lands exactly, faces that do
    /// not turn do not move at all, and an inconsistent set is left to the
    /// springs (relax afterwards). The
    /// layers of the stacks it makes follow from how the faces approach
    /// (the pose at `APPROACH` of the way). Returns nothing; nothing changes
    /// on an error.
    pub fn fold_creases(
        &mut self,
        fixed: FaceId,
        targets: &[(EdgeId, f64)],
    ) -> Result<(), SheetError> {
        self.fold_creases_layered(fixed, targets, None)
    }

    /// [`Sheet::fold_creases`], the layers after it given (`layers`, one per
    /// face: a planned fold's, see `compound_folds::targets`) instead of read
    /// from the approach. Either way, when the paper ends flat its layers
    /// are then the exact solver's, keeping those where they are valid, and
    /// a fold whose layers have no valid order is refused (`Blocked`,
    /// nothing changed).
    pub fn fold_creases_layered(
        &mut self,
        fixed: FaceId,
        targets: &[(EdgeId, f64)],
        layers: Option<&[i32]>,
    ) -> Result<(), SheetError> {
        /// How far along the motion the layers are read from: just short of
        /// the end, where only the side each face comes from still shows.
        const APPROACH: f64 = 1.0 - 1e-5;
        /// The thickness of a layer when reading them (world units): far
        /// more than how far a face is from its place at `APPROACH`.
        const LAYER: f64 = 1e-2;
        if self.rotation.is_some() {
            return Err(SheetError::RotationState);
        }
        if fixed as usize >= self.paper.faces.len() {
            return Err(SheetError::NoSuchFace);
        }
        let (start, end) = self.crease_angles(targets)?;
        let change = |e: EdgeId| end[e as usize] - start[e as usize];
        let motions = kinematics::face_motions(&self.paper, fixed, change, |_, _| DVec3::ZERO);
        let before = self.paper.clone();
        let previous_normals: Vec<DVec3> = (0..before.faces.len() as FaceId).map(|f| before.face_normal(f)).collect();
        let previous: Vec<i32> = before.faces.iter().map(|f| f.layer).collect();
        // How the layers approach: the same motion stopped just short, on
        // paper whose layers stand apart as drawn (each face off its plane
        // by its layer, counted from the middle of its stack), turning
        // about each crease midway between the layers of its two faces — as
        // thick paper folds.
        let thickness: Vec<DVec3> = layers::centred_offsets(&before).into_iter().map(|o| o * LAYER).collect();
        let near = kinematics::face_motions(
            &self.paper,
            fixed,
            |e| change(e) * APPROACH,
            |g, h| 0.5 * (thickness[g as usize] + thickness[h as usize]),
        );
        self.paper.pos = kinematics::moved_positions(&self.paper, &motions);
        // Angles that do not fit together tear the faces apart where two
        // walks of the kinematics meet: no settling makes that paper.
        if self.network.max_relative_error(&self.paper.pos) > TORN {
            self.paper = before;
            return Err(SheetError::Stretches);
        }
        for (edge, &angle) in self.paper.edges.iter_mut().zip(&end) {
            if edge.is_crease() {
                edge.fold_angle = angle;
            }
        }
        self.paper.update_fold_angles();
        match layers {
            Some(layers) => {
                for (face, &layer) in self.paper.faces.iter_mut().zip(layers) {
                    face.layer = layer;
                }
            }
            None => layers::stack_by_approach(
                &mut self.paper,
                |f, p| near[f as usize].transform_point3(before.world_of_cp(f, p) + thickness[f as usize]),
                &previous,
                &previous_normals,
            ),
        }
        if let Err(error) = self.solve_layers() {
            self.paper = before;
            return Err(error);
        }
        Ok(())
    }

    /// Every edge's fold angle now (spring noise removed) and after
    /// `targets` are reached (the others keep theirs): the two ends of a
    /// collapse. Refuses a target that is not a crease or not an angle.
    fn crease_angles(&self, targets: &[(EdgeId, f64)]) -> Result<(Vec<f64>, Vec<f64>), SheetError> {
        let pi = std::f64::consts::PI;
        let start: Vec<f64> = self.paper.edges.iter().map(|e| kinematics::snapped(e.fold_angle)).collect();
        let mut end = start.clone();
        let mut given = vec![false; end.len()];
        for &(e, angle) in targets {
            let edge = self.paper.edges.get(e as usize).ok_or(SheetError::NoSuchEdge)?;
            if !edge.is_crease() {
                return Err(SheetError::NotAnAxis);
            }
            if !angle.is_finite() || angle.abs() > pi + 1e-9 {
                return Err(SheetError::NotFinite);
            }
            let angle = angle.clamp(-pi, pi);
            if std::mem::replace(&mut given[e as usize], true) && end[e as usize] != angle {
                return Err(SheetError::Contradictory { edge: e });
            }
            end[e as usize] = angle;
        }
        Ok((start, end))
    }

    /// Where the vertices would be `t` of the way (0 to 1) through
    /// `fold_creases(fixed, targets)`, every crease turned by `t` of its
    /// change: the frames of an animated collapse. Nothing changes. Most
    /// collapses are not rigid on the way (a waterbomb's centre cannot close
    /// up at every angle), so each face's motion is exact but a vertex
    /// shared by faces that disagree goes to their mean; `collapse_frame`
    /// lets the springs take that up.
    pub fn collapse_positions(
        &self,
        fixed: FaceId,
        targets: &[(EdgeId, f64)],
        t: f64,
    ) -> Result<Vec<DVec3>, SheetError> {
        if fixed as usize >= self.paper.faces.len() {
            return Err(SheetError::NoSuchFace);
        }
        if !t.is_finite() {
            return Err(SheetError::NotFinite);
        }
        let (start, end) = self.crease_angles(targets)?;
        let t = t.clamp(0.0, 1.0);
        let motions = kinematics::face_motions(
            &self.paper,
            fixed,
            |e| (end[e as usize] - start[e as usize]) * t,
            |_, _| DVec3::ZERO,
        );
        Ok(kinematics::moved_positions(&self.paper, &motions))
    }

    /// A frame of an animated collapse: `collapse_positions`, then the
    /// springs relaxed as [`FRAME`] says on a copy, so the paper bends as
    /// paper would on the way. Nothing changes.
    pub fn collapse_frame(&self, fixed: FaceId, targets: &[(EdgeId, f64)], t: f64) -> Result<Vec<DVec3>, SheetError> {
        let mut frame = self.clone();
        frame.paper.pos = self.collapse_positions(fixed, targets, t)?;
        frame.relax(FRAME.max_iterations, FRAME.tolerance);
        Ok(frame.paper.pos)
    }

    /// Squash (section 3.4): moves every vertex towards the plane through
    /// `point` perpendicular to `view` by `factor` of its distance (1 = fully
    /// flat). Distances are ignored here; relax afterwards.
    pub fn squash(&mut self, view: DVec3, point: DVec3, factor: f64) -> Result<(), SheetError> {
        if self.rotation.is_some() {
            return Err(SheetError::RotationState);
        }
        if !view.is_finite() || !point.is_finite() || !factor.is_finite() {
            return Err(SheetError::NotFinite);
        }
        let view = view.normalize_or_zero();
        if view == DVec3::ZERO {
            return Ok(());
        }
        let factor = factor.clamp(0.0, 1.0);
        layers::order_by_depth(&mut self.paper, view);
        for p in &mut self.paper.pos {
            *p -= view * ((*p - point).dot(view) * factor);
        }
        Ok(())
    }
}

/// The vertices that turn with face `f` when it rotates about crease `e`,
/// as rigid paper would: every face reachable from `f` across creases,
/// except that a crease lying on the axis line (in 3D) is crossed only
/// towards a face on `f`'s side of the axis — a layer hinged on the axis and
/// sandwiched in the flap turns with it, while paper on the far side stays.
/// In a flat-folded model with a crease through every layer this is exactly
/// the flap on `f`'s side, in all its layers, and the prediction is exact;
/// the springs then only clean up. If the flood reaches the face across the
/// axis itself (the paper is closed around the axis, as in a 3D model), no
/// rigid flap exists and only `f` is predicted; the springs find the rest.
fn flap_vertices(paper: &Paper, f: FaceId, e: EdgeId) -> Vec<usize> {
    let axis_edge = &paper.edges[e as usize];
    let (a, b) = (paper.pos[axis_edge.a as usize], paper.pos[axis_edge.b as usize]);
    let direction = (b - a).normalize_or_zero();
    let on_axis = |p: DVec3| (p - a).reject_from_normalized(direction).length() < 1e-4;
    let opposite = if axis_edge.faces[0] == f { axis_edge.faces[1] } else { axis_edge.faces[0] };
    let towards_f = (paper.face_centroid(f) - a).reject_from_normalized(direction).normalize_or_zero();
    let on_f_side = |g: FaceId| (paper.face_centroid(g) - a).dot(towards_f) > 1e-6;
    let mut reached = vec![false; paper.faces.len()];
    reached[f as usize] = true;
    let mut stack = vec![f];
    while let Some(g) = stack.pop() {
        for &crease in &paper.faces[g as usize].edges {
            let edge = &paper.edges[crease as usize];
            if !edge.is_crease() {
                continue;
            }
            let h = if edge.faces[0] == g { edge.faces[1] } else { edge.faces[0] };
            let hinged_on_axis = on_axis(paper.pos[edge.a as usize]) && on_axis(paper.pos[edge.b as usize]);
            if hinged_on_axis && (h == opposite || !on_f_side(h)) {
                continue;
            }
            if h == opposite {
                return paper.faces[f as usize].vertices.iter().map(|&v| v as usize).collect();
            }
            if !reached[h as usize] {
                reached[h as usize] = true;
                stack.push(h);
            }
        }
    }
    let mut vertices: Vec<usize> = (0..paper.faces.len())
        .filter(|&g| reached[g])
        .flat_map(|g| paper.faces[g].vertices.iter().map(|&v| v as usize))
        .collect();
    vertices.sort_unstable();
    vertices.dedup();
    vertices
}
