//! Recording and applying operations (box2d's recording.c is the
//! precedent): a gesture on the live paper — a fold line drawn through the
//! camera, a face turned about a crease, a squash — becomes a recorded
//! [`Operation`] on the crease-pattern grid, and a recorded operation is
//! applied by finding its face and crease again by their crease-pattern
//! points.
//!
//! A gesture commits in three steps ([`Folding`]): it is recorded on the
//! live paper, the paper goes back to the state before the gesture (the
//! snapshot bytes of that state, decoded), and the recorded operation is
//! applied to it. What the user sees after a commit is therefore exactly
//! what a replay of the log gives.

use glam::{DVec2, DVec3};

use crate::hinges::{crease_at_cp, face_lines, line_of, moving_faces, reverse_fold_targets, towards_viewer_sign, Hinge, Layers};
use crate::import::paper_from_crease_pattern;
use crate::kinematics::creases_on_segment;
use crate::model::{EdgeId, FaceId, Paper};
use crate::operation::{
    angle_radians, angle_steps, from_grid, js_round, segment_coordinates, to_grid, CompoundKind, GridSegment, Operation, FACTOR_STEPS,
    FOLD_STEP,
};
use crate::settle::{SettleReport, Settling, SETTLE};
use crate::sheet::{Sheet, SheetError};
use crate::snapshot;
use crate::split::Wedge;

/// Why an operation cannot be recorded or applied. Nothing is recorded;
/// a sheet it was applied to may have changed (callers restore a snapshot).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OperationError {
    /// A short stable code: 'not-there', 'crease-pattern', 'too-thin',
    /// 'bad-snapshot', 'no-gesture', or a [`SheetError::reason`].
    pub reason: &'static str,
    pub message: String,
}

impl OperationError {
    fn new(reason: &'static str, message: impl Into<String>) -> Self {
        OperationError { reason, message: message.into() }
    }
    pub fn reason(&self) -> &'static str {
        self.reason
    }
}

impl std::fmt::Display for OperationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for OperationError {}

impl From<SheetError> for OperationError {
    fn from(e: SheetError) -> Self {
        OperationError::new(e.reason(), e.to_string())
    }
}

// ------------------------------------------------------------------ recording

/// The creases a split made, as a recorded fold line.
pub fn record_crease(paper: &Paper, creases: &[EdgeId]) -> Operation {
    Operation::Crease { segments: grid_segments(paper, creases) }
}

/// The crease-pattern segments of creases, on the grid.
fn grid_segments(paper: &Paper, creases: &[EdgeId]) -> Vec<GridSegment> {
    creases
        .iter()
        .map(|&e| {
            let edge = &paper.edges[e as usize];
            let (a, b) = (paper.cp[edge.a as usize], paper.cp[edge.b as usize]);
            [to_grid(a.x), to_grid(a.y), to_grid(b.x), to_grid(b.y)]
        })
        .collect()
}

/// A fold of face `f` about its crease `e` by `angle` radians (right-handed
/// about the edge's a → b, the rotation gesture's sense), as recorded: a
/// grid point well inside the face and one on the crease, each checked to
/// find the same face and crease again, and the angle about the crease as
/// it runs in the face's loop.
pub fn record_fold(paper: &Paper, f: FaceId, e: EdgeId, angle: f64) -> Result<Operation, OperationError> {
    if f as usize >= paper.faces.len() {
        return Err(OperationError::new("not-there", format!("no face {f}")));
    }
    let edge = paper.edges.get(e as usize).ok_or_else(|| OperationError::new("not-there", format!("no edge {e}")))?;
    let on_grid = |x: f64| from_grid(to_grid(x));
    let (a, b) = (paper.cp[edge.a as usize], paper.cp[edge.b as usize]);
    let axis = DVec2::new(on_grid((a.x + b.x) / 2.0), on_grid((a.y + b.y) / 2.0));
    if paper.edge_of_face_at_cp(f, axis) == Some(e) {
        if let Some(inside) = point_inside(paper, f, axis) {
            let degrees = (paper.loop_sign(f, e) * angle * 180.0) / std::f64::consts::PI;
            return Ok(Operation::Fold {
                face: [to_grid(inside.x), to_grid(inside.y)],
                axis: [to_grid(axis.x), to_grid(axis.y)],
                angle: js_round(degrees * crate::operation::ANGLE_STEPS_PER_DEGREE) as i64,
            });
        }
    }
    Err(OperationError::new("too-thin", "this face is too thin to fold"))
}

/// A grid point well inside face `f`: its centroid, or (for a sliver the
/// grid would leave) points nearer `towards`, where the face is widest
/// along the way; checked to find the face again.
fn point_inside(paper: &Paper, f: FaceId, towards: DVec2) -> Option<DVec2> {
    let face = paper.faces.get(f as usize)?;
    let cp = |v: u32| paper.cp[v as usize];
    let n = face.vertices.len() as f64;
    let centre = face.vertices.iter().fold(DVec2::ZERO, |c, &v| DVec2::new(c.x + cp(v).x / n, c.y + cp(v).y / n));
    let on_grid = |x: f64| from_grid(to_grid(x));
    [0.0, 0.25, 0.5, 0.75]
        .into_iter()
        .map(|w| DVec2::new(on_grid(centre.x + (towards.x - centre.x) * w), on_grid(centre.y + (towards.y - centre.y) * w)))
        .find(|&inside| paper.face_at_cp(inside) == Some(f))
}

/// A flap turned about a line of creases, as recorded from the paper as it
/// was before the turn: a point inside the pressed face `f`, a point on the
/// line's crease `e`, the angle (radians, right-handed about `e`'s a → b)
/// as the viewer sees it, and which layers turned.
pub fn record_hinge_fold(paper: &Paper, f: FaceId, e: EdgeId, angle: f64, layers: Layers) -> Result<Operation, OperationError> {
    let (inside, axis) = line_fold_points(paper, f, e)?;
    let seen = towards_viewer_sign(paper, e, paper.world_of_cp(f, inside)) * angle;
    Ok(Operation::HingeFold { face: grid_point(inside), axis: grid_point(axis), angle: angle_steps(seen), layers: layers.code() })
}

/// The points a fold about the line of crease `e` is recorded by: one inside
/// the pressed face `f`, and the middle of `e` on the grid, each checked to
/// find the same face and crease again.
fn line_fold_points(paper: &Paper, f: FaceId, e: EdgeId) -> Result<(DVec2, DVec2), OperationError> {
    let edge = paper.edges.get(e as usize).ok_or_else(|| OperationError::new("not-there", format!("no edge {e}")))?;
    let on_grid = |x: f64| from_grid(to_grid(x));
    let (a, b) = (paper.cp[edge.a as usize], paper.cp[edge.b as usize]);
    let axis = DVec2::new(on_grid((a.x + b.x) / 2.0), on_grid((a.y + b.y) / 2.0));
    if crease_at_cp(paper, axis) != Some(e) {
        return Err(OperationError::new("too-thin", "this crease is too short to fold about"));
    }
    let inside = point_inside(paper, f, axis).ok_or_else(|| OperationError::new("too-thin", "this face is too thin to fold"))?;
    Ok((inside, axis))
}

fn grid_point(p: DVec2) -> [i64; 2] {
    [to_grid(p.x), to_grid(p.y)]
}

/// A recorded reverse fold found again: the face that stays still and the
/// creases it drives, with their angles (radians).
pub fn locate_reverse_fold(paper: &Paper, face: [i64; 2], axis: [i64; 2], outside: bool) -> Result<(FaceId, Vec<(EdgeId, f64)>), OperationError> {
    let not_there = || OperationError::new("not-there", "this reverse fold refers to paper that is not there");
    let f = paper.face_at_cp(point_of(face)).ok_or_else(not_there)?;
    let e = crease_at_cp(paper, point_of(axis)).ok_or_else(not_there)?;
    let line = line_of(paper, e).ok_or_else(not_there)?;
    reverse_fold_targets(paper, f, &line, outside).map_err(|e| OperationError::new(e.reason(), e.to_string()))
}

/// A recorded compound fold found again: the face that stays still, the
/// creases that change, with their angles (radians), and every face's layer after it.
pub fn locate_compound_fold(paper: &Paper, kind: CompoundKind, face: [i64; 2], axis: [i64; 2]) -> Result<(FaceId, crate::compound_folds::Layered), OperationError> {
    let not_there = || OperationError::new("not-there", "this fold refers to paper that is not there");
    let refused = |e: crate::compound_folds::CompoundError| OperationError::new(e.reason(), e.to_string());
    let f = paper.face_at_cp(point_of(face)).ok_or_else(not_there)?;
    let e = crease_at_cp(paper, point_of(axis)).ok_or_else(not_there)?;
    let together = match kind {
        CompoundKind::RabbitEar => crate::rabbit_ear_lines::stacked_pieces(paper, f),
        _ => Vec::new(),
    };
    let plan = crate::compound_folds::plan_together(paper, f, e, &together).map_err(refused)?;
    if kind == CompoundKind::RabbitEar && !crate::compound_folds::creases_meet(paper, &plan, 3) {
        return Err(refused(crate::compound_folds::CompoundError::NoEar));
    }
    if kind == CompoundKind::Squash && !crate::compound_folds::opens_flap(paper, &plan, f, e) {
        return Err(refused(crate::compound_folds::CompoundError::NotOpened));
    }
    let layering = match kind {
        CompoundKind::Petal | CompoundKind::Squash | CompoundKind::RabbitEar => crate::compound_folds::Layering::Lift,
        CompoundKind::OpenSink => crate::compound_folds::Layering::Sink,
    };
    Ok((plan.fixed, crate::compound_folds::targets(paper, &plan, f, e, layering).map_err(refused)?))
}

/// A recorded hinge fold found again: the pressed face, a crease of the
/// line, the angle in the rotation gesture's sense, and the faces that turn.
#[derive(Clone, Debug, PartialEq)]
pub struct LocatedHinge {
    pub face: FaceId,
    pub edge: EdgeId,
    pub angle: f64,
    pub moving: Vec<FaceId>,
}

pub fn locate_hinge_fold(paper: &Paper, face: [i64; 2], axis: [i64; 2], angle: i64, layers: u64) -> Result<LocatedHinge, OperationError> {
    locate_hinge_fold_with(paper, face, axis, angle, layers, None)
}

/// [`locate_hinge_fold`], its moving faces from `flaps` when given (the
/// live paper's memo of this paper: the press worked them out).
fn locate_hinge_fold_with(
    paper: &Paper,
    face: [i64; 2],
    axis: [i64; 2],
    angle: i64,
    layers: u64,
    flaps: Option<&mut crate::hinges::FlapMemo>,
) -> Result<LocatedHinge, OperationError> {
    let not_there = || OperationError::new("not-there", "this fold refers to paper that is not there");
    let f = paper.face_at_cp(point_of(face)).ok_or_else(not_there)?;
    let e = crease_at_cp(paper, point_of(axis)).ok_or_else(not_there)?;
    let layers = Layers::from_code(layers).ok_or_else(|| OperationError::new("invalid", "a fold of unknown layers"))?;
    let line = line_of(paper, e).ok_or_else(not_there)?;
    let moving = match flaps {
        Some(flaps) => flaps.moving_faces(paper, f, &line, layers, angle >= 0),
        None => moving_faces(paper, f, &line, layers, angle >= 0),
    }
    .map_err(|e| OperationError::new(e.reason(), e.to_string()))?;
    let sign = towards_viewer_sign(paper, e, paper.world_of_cp(f, point_of(face)));
    Ok(LocatedHinge { face: f, edge: e, angle: sign * angle_radians(angle), moving })
}

/// A squash as recorded: the view direction and a point of the plane on
/// the grid, the factor (clamped to 0–1) in thousandths.
pub fn record_squash(direction: DVec3, point: DVec3, factor: f64) -> Operation {
    let grid = |p: DVec3| [to_grid(p.x), to_grid(p.y), to_grid(p.z)];
    Operation::Squash {
        direction: grid(direction),
        point: grid(point),
        factor: js_round(factor.clamp(0.0, 1.0) * FACTOR_STEPS) as i64,
    }
}

/// A collapse as recorded: crease-pattern segments with a target angle
/// each (radians, positive valley), and a point of the face that stays still.
pub fn record_collapse(face: DVec2, segments: &[[DVec2; 2]], angles: &[f64]) -> Operation {
    Operation::Collapse {
        face: [to_grid(face.x), to_grid(face.y)],
        segments: segments.iter().map(|[p, q]| [to_grid(p.x), to_grid(p.y), to_grid(q.x), to_grid(q.y)]).collect(),
        angles: angles.iter().map(|&a| angle_steps(a)).collect(),
    }
}

// ------------------------------------------------------------------ locating

fn segments_of(segments: &[GridSegment]) -> Vec<[DVec2; 2]> {
    segment_coordinates(segments)
        .chunks_exact(4)
        .map(|s| [DVec2::new(s[0], s[1]), DVec2::new(s[2], s[3])])
        .collect()
}

fn point_of(p: [i64; 2]) -> DVec2 {
    DVec2::new(from_grid(p[0]), from_grid(p[1]))
}

/// A recorded fold found again: its face, its crease, and its angle in the
/// rotation gesture's sense (right-handed about the edge's a → b).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocatedFold {
    pub face: FaceId,
    pub edge: EdgeId,
    pub angle: f64,
}

pub fn locate_fold(paper: &Paper, face: [i64; 2], axis: [i64; 2], angle: i64) -> Result<LocatedFold, OperationError> {
    let not_there = || OperationError::new("not-there", "this fold refers to paper that is not there");
    let f = paper.face_at_cp(point_of(face)).ok_or_else(not_there)?;
    let e = paper.edge_of_face_at_cp(f, point_of(axis)).ok_or_else(not_there)?;
    Ok(LocatedFold { face: f, edge: e, angle: paper.loop_sign(f, e) * angle_radians(angle) })
}

/// The creases lying on each segment, each with its segment's angle (radians).
pub fn crease_targets(paper: &Paper, segments: &[[DVec2; 2]], angles: &[f64]) -> Result<Vec<(EdgeId, f64)>, OperationError> {
    let mut targets = Vec::new();
    for (k, (&[a, b], &angle)) in segments.iter().zip(angles).enumerate() {
        if !(a.is_finite() && b.is_finite()) {
            return Err(OperationError::new("not-finite", "a segment is not finite"));
        }
        let creases = creases_on_segment(paper, a, b);
        if creases.is_empty() {
            return Err(OperationError::new("not-there", format!("segment {k} lies on no crease")));
        }
        targets.extend(creases.into_iter().map(|e| (e, angle)));
    }
    Ok(targets)
}

/// A recorded collapse found again: the face that stays still and the
/// creases with their target angles (radians).
pub fn locate_collapse(
    paper: &Paper,
    face: [i64; 2],
    segments: &[GridSegment],
    angles: &[i64],
) -> Result<(FaceId, Vec<(EdgeId, f64)>), OperationError> {
    let f = paper
        .face_at_cp(point_of(face))
        .ok_or_else(|| OperationError::new("not-there", "this collapse refers to paper that is not there"))?;
    let radians: Vec<f64> = angles.iter().map(|&a| angle_radians(a)).collect();
    let targets = crease_targets(paper, &segments_of(segments), &radians).map_err(|e| {
        OperationError::new("not-there", format!("this collapse refers to paper that is not there ({e})"))
    })?;
    Ok((f, targets))
}

// ------------------------------------------------------------------ applying

/// What applying an operation made.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Applied {
    /// Faces split (a fold line), the faces of the sheet (a crease pattern), 0 otherwise.
    pub faces_split: u32,
    /// The creases a fold line made.
    pub creases: Vec<EdgeId>,
}

/// Applies a recorded operation to a sheet (not settled afterwards).
pub fn apply(sheet: &mut Sheet, op: &Operation) -> Result<Applied, OperationError> {
    apply_with(sheet, op, None)
}

/// [`apply`], with the live paper's memo of its lines' flaps, used when it
/// is of the paper the operation is applied to (a turn's commit, made on the
/// paper it was pressed on).
fn apply_with(sheet: &mut Sheet, op: &Operation, flaps: Option<&mut crate::hinges::FlapMemo>) -> Result<Applied, OperationError> {
    match op {
        Operation::CreasePattern { segments } => {
            if sheet.paper.faces.len() != 1 {
                return Err(OperationError::new("crease-pattern", "a crease pattern can only be laid on a fresh sheet"));
            }
            let paper = paper_from_crease_pattern(&segments_of(segments))
                .map_err(|e| OperationError::new("crease-pattern", e.to_string()))?;
            let def = sheet.def;
            *sheet = Sheet::new(paper);
            sheet.def = def;
            Ok(Applied { faces_split: sheet.paper.faces.len() as u32, creases: Vec::new() })
        }
        Operation::Crease { segments } => {
            let creases = sheet.crease_along(&segments_of(segments))?;
            Ok(Applied { faces_split: creases.len() as u32, creases })
        }
        Operation::Precrease { segments, valley } => {
            let creases = sheet.crease_along(&segments_of(segments))?;
            give_sense(&mut sheet.paper, &creases, *valley);
            Ok(Applied { faces_split: creases.len() as u32, creases })
        }
        &Operation::Fold { face, axis, angle } => {
            let fold = locate_fold(&sheet.paper, face, axis, angle)?;
            sheet.rotate_face(fold.face, fold.edge, fold.angle, FOLD_STEP)?;
            Ok(Applied::default())
        }
        Operation::Squash { direction, point, factor } => {
            let vector = |p: &[i64; 3]| DVec3::new(from_grid(p[0]), from_grid(p[1]), from_grid(p[2]));
            sheet.squash(vector(direction), vector(point), *factor as f64 / FACTOR_STEPS)?;
            Ok(Applied::default())
        }
        Operation::Collapse { face, segments, angles } => {
            let (f, targets) = locate_collapse(&sheet.paper, *face, segments, angles)?;
            sheet.fold_creases(f, &targets).map_err(|e| {
                OperationError::new("not-there", format!("this collapse refers to paper that is not there ({e})"))
            })?;
            Ok(Applied::default())
        }
        &Operation::HingeFold { face, axis, angle, layers } => {
            let flaps = flaps.filter(|flaps| flaps.is_of(&sheet.paper));
            let hinge = locate_hinge_fold_with(&sheet.paper, face, axis, angle, layers, flaps)?;
            sheet.begin_flap_rotation(hinge.face, hinge.edge, &hinge.moving)?;
            sheet.set_rotation(hinge.angle)?;
            sheet.end_rotation()?;
            Ok(Applied::default())
        }
        Operation::TurnOver => {
            sheet.turn_over()?;
            Ok(Applied::default())
        }
        &Operation::ReverseFold { face, axis, outside } => {
            let (fixed, targets) = locate_reverse_fold(&sheet.paper, face, axis, outside)?;
            sheet.fold_creases(fixed, &targets)?;
            Ok(Applied::default())
        }
        &Operation::CompoundFold { kind, face, axis } => {
            let (fixed, layered) = locate_compound_fold(&sheet.paper, kind, face, axis)?;
            sheet.fold_creases_layered(fixed, &layered.targets, Some(&layered.layers))?;
            Ok(Applied::default())
        }
    }
}

/// Gives the creases the sense `valley` (or mountain) as seen from the
/// viewer (+z): in the paper's own terms a valley seen is a valley of a
/// face whose front faces the viewer, a mountain of one turned over.
fn give_sense(paper: &mut Paper, creases: &[EdgeId], valley: bool) {
    let seen: i8 = if valley { 1 } else { -1 };
    for &e in creases {
        let face = paper.edges[e as usize].faces[0];
        let facing = if paper.face_normal(face).z < 0.0 { -1 } else { 1 };
        paper.edges[e as usize].sense = seen * facing;
    }
}

// ------------------------------------------------------------------ the live paper

/// A gesture on the live paper, as the camera and the pointer made it.
#[derive(Clone, Debug, PartialEq)]
pub enum Gesture {
    /// A fold line drawn through the camera (creases every layer under it).
    Crease(Wedge),
    /// The same, precreased: every crease it makes gets the sense (valley:
    /// towards the viewer) as seen.
    Precrease { wedge: Wedge, valley: bool },
    /// Several fold lines made as one step, in order (the creases a petal
    /// fold takes on a flap without them: see [`Folding::petal_lines`]).
    Creases(Vec<Wedge>),
    /// Creases along crease-pattern segments, one face each, as one step
    /// (the squash lines of a flap: see [`Folding::squash_lines`]).
    CreaseAlong(Vec<[DVec2; 2]>),
    /// Face `face` turned about its crease `edge` by `angle` (radians,
    /// right-handed about the edge's a → b).
    Rotate { face: FaceId, edge: EdgeId, angle: f64 },
    /// See [`Sheet::squash`].
    Squash { direction: DVec3, point: DVec3, factor: f64 },
    /// See [`record_collapse`] (the app has no such gesture yet; scripts
    /// plan collapses on the model and commit them as the app would).
    Collapse { face: DVec2, segments: Vec<[DVec2; 2]>, angles: Vec<f64> },
    /// The model turned over.
    TurnOver,
    /// An operation the engine planned for the page (a compound fold: see
    /// `Folding::plan_reverse_fold`), committed as it is.
    Recorded(Operation),
}

impl Gesture {
    /// A fold line: plain (`sense` 0), or precreased as a valley (+1) or a
    /// mountain (−1) crease, as the viewer sees it.
    pub fn fold_line(wedge: Wedge, sense: i8) -> Gesture {
        match sense {
            0 => Gesture::Crease(wedge),
            s => Gesture::Precrease { wedge, valley: s > 0 },
        }
    }
}

/// A committed gesture.
#[derive(Clone, Debug, PartialEq)]
pub struct Commit {
    pub faces_split: u32,
    /// What the log records; None when nothing changed (a fold line that cut nothing).
    pub recorded: Option<Operation>,
}

/// An open rotation gesture: where it started.
#[derive(Clone, Debug)]
struct OpenRotation {
    before: Vec<u8>,
    face: FaceId,
    edge: EdgeId,
    /// A flap turned about a line of creases (recorded as a hinge fold), and
    /// which layers turn; None for a face turned about its own crease.
    hinge: Option<Layers>,
}

/// The paper as the app folds it: the sheet, the creases the last split
/// made, the rotation gesture in progress, and how far the sheet has
/// settled since it last changed.
#[derive(Clone, Debug)]
pub struct Folding {
    pub sheet: Sheet,
    last_creases: Vec<EdgeId>,
    rotation: Option<OpenRotation>,
    settling: Settling,
    /// The compound or reverse fold a preview located last, kept while the paper lies
    /// as it did then: a drag asks for a frame on every pointer move, and
    /// planning it (a search over the faces, the layer solver) need not be
    /// done again for each.
    preview: Option<PreviewPlan>,
    /// The paper a snapshot taken for a gesture was taken of (a snapshot
    /// decodes to the paper it was made of, bit for bit: see
    /// `tests/determinism.rs`): the gesture's commit goes back to it
    /// without decoding it again, twice, on every commit.
    encoded: Option<(Vec<u8>, Paper)>,
    /// What the paper's lines part it into, as far as asked (`hinges::FlapMemo`):
    /// a hover, the press after it and the turn's moving faces ask about the
    /// same lines of the same paper. Made again when the paper changes.
    flaps: std::cell::RefCell<crate::hinges::FlapMemo>,
}

/// A located compound or reverse fold, and the paper it was located on.
#[derive(Clone, Debug)]
struct PreviewPlan {
    op: Operation,
    pos: Vec<DVec3>,
    fixed: FaceId,
    targets: Vec<(EdgeId, f64)>,
    /// Every face's layer once the fold is made (`preview_layers`), when asked for.
    layers: Option<Vec<i32>>,
}

impl Default for Folding {
    fn default() -> Self {
        Folding::new(Sheet::default())
    }
}

impl Folding {
    /// A sheet that starts settling.
    pub fn new(sheet: Sheet) -> Self {
        let settling = Settling::start(SETTLE, sheet.max_spring_error());
        Folding { sheet, last_creases: Vec::new(), rotation: None, settling, preview: None, encoded: None, flaps: Default::default() }
    }

    pub fn from_snapshot(bytes: &[u8]) -> Result<Self, OperationError> {
        Ok(Folding::new(Sheet::new(decode_snapshot(bytes)?)))
    }

    pub fn last_creases(&self) -> &[EdgeId] {
        &self.last_creases
    }

    /// Whether a rotation gesture is open (its states are no restore points).
    pub fn gesture_open(&self) -> bool {
        self.rotation.is_some()
    }

    fn changed(&mut self) {
        self.settling = Settling::start(SETTLE, self.sheet.max_spring_error());
    }

    /// Goes back to snapshot bytes (taken by this paper: they decode).
    /// The live paper's snapshot, remembered with the paper (`decoded`).
    fn encode_live(&mut self) -> Vec<u8> {
        let bytes = snapshot::encode(&self.sheet.paper);
        self.encoded = Some((bytes.clone(), self.sheet.paper.clone()));
        bytes
    }

    /// The paper of a snapshot: the one it was taken of when it is the one
    /// remembered (`encode_live`), else decoded.
    fn decoded(&self, bytes: &[u8]) -> Result<Paper, OperationError> {
        match &self.encoded {
            Some((remembered, paper)) if remembered.as_slice() == bytes => Ok(paper.clone()),
            _ => decode_snapshot(bytes),
        }
    }

    fn restore(&mut self, before: &[u8]) -> Result<(), OperationError> {
        let def = self.sheet.def;
        // What the layer solver knows carries over: the paper goes back to the
        // state before a gesture, to apply its record (or to refuse it).
        let cache = self.sheet.take_layer_cache();
        self.sheet = Sheet::new(self.decoded(before)?);
        self.sheet.def = def;
        self.sheet.set_layer_cache(cache);
        self.rotation = None;
        Ok(())
    }

    /// Whether the paper an operation left is exact: every spring within
    /// `SETTLE.accepted` once settled within the settling's budget (a rigid
    /// fold is exact at once; a squash or a fold the springs carry is
    /// settled on a copy, so that the paper goes on settling in the
    /// worker's slices as it always has). Paper that stays stretched
    /// (creases given angles that do not fit together, a face turned
    /// against the creases that hold it) is refused, never committed.
    fn exact(&self) -> Result<(), OperationError> {
        if self.sheet.max_spring_error() <= SETTLE.tolerance {
            return Ok(());
        }
        let mut copy = self.sheet.clone();
        let mut settling = Settling::start(SETTLE, copy.max_spring_error());
        if settling.finish(&mut copy).max_error <= SETTLE.accepted {
            Ok(())
        } else {
            Err(SheetError::Stretches.into())
        }
    }

    // ---------------------------------------------------------- settling

    /// One call into the solver (none when at rest).
    pub fn settle_step(&mut self) -> SettleReport {
        self.settling.step(&mut self.sheet)
    }

    /// Settles what is still settling, at once: a gesture starts from the
    /// settled state a replay starts from, however fast the user was.
    pub fn settle_finish(&mut self) -> SettleReport {
        self.settling.finish(&mut self.sheet)
    }

    pub fn settle_report(&self) -> SettleReport {
        self.settling.report()
    }

    // ---------------------------------------------------------- live operations

    /// A fold line on the live paper, not recorded; returns the faces split.
    pub fn crease(&mut self, wedge: &Wedge) -> Result<u32, OperationError> {
        self.last_creases = self.sheet.crease(wedge)?;
        Ok(self.last_creases.len() as u32)
    }

    /// Creases along crease-pattern segments, live; returns the faces split.
    pub fn crease_along(&mut self, segments: &[[DVec2; 2]]) -> Result<u32, OperationError> {
        self.last_creases = self.sheet.crease_along(segments)?;
        Ok(self.last_creases.len() as u32)
    }

    /// Records a fold without making it (what `commit` would record).
    pub fn record_fold(&self, face: FaceId, edge: EdgeId, angle: f64) -> Result<Operation, OperationError> {
        record_fold(&self.sheet.paper, face, edge, angle)
    }

    /// Applies a recorded operation to the live paper (not settled, not
    /// counted as a change for settling: a replay settles it fully).
    pub fn apply(&mut self, op: &Operation) -> Result<Applied, OperationError> {
        let applied = apply_with(&mut self.sheet, op, Some(self.flaps.get_mut()))?;
        if matches!(op, Operation::Crease { .. } | Operation::Precrease { .. } | Operation::CreasePattern { .. }) {
            self.last_creases.clone_from(&applied.creases);
        }
        Ok(applied)
    }

    /// Records a gesture on the live paper (a fold line is made live to
    /// learn its creases: the paper is left changed).
    fn record(&mut self, gesture: &Gesture) -> Result<Option<Operation>, OperationError> {
        Ok(match *gesture {
            Gesture::Crease(ref wedge) => {
                (self.crease(wedge)? > 0).then(|| record_crease(&self.sheet.paper, &self.last_creases))
            }
            Gesture::Precrease { ref wedge, valley } => (self.crease(wedge)? > 0)
                .then(|| Operation::Precrease { segments: grid_segments(&self.sheet.paper, &self.last_creases), valley }),
            Gesture::Creases(ref wedges) => {
                // Each line's segments as it made them: a later line that cuts one of them replays after it.
                let (mut segments, mut creases) = (Vec::new(), Vec::new());
                for wedge in wedges {
                    self.crease(wedge)?;
                    segments.extend(grid_segments(&self.sheet.paper, &self.last_creases));
                    creases.extend_from_slice(&self.last_creases);
                }
                self.last_creases = creases;
                (!segments.is_empty()).then_some(Operation::Crease { segments })
            }
            Gesture::CreaseAlong(ref segments) => {
                (self.crease_along(segments)? > 0).then(|| Operation::Crease { segments: grid_segments(&self.sheet.paper, &self.last_creases) })
            }
            Gesture::Rotate { face, edge, angle } => Some(record_fold(&self.sheet.paper, face, edge, angle)?),
            Gesture::Squash { direction, point, factor } => Some(record_squash(direction, point, factor)),
            Gesture::Collapse { face, ref segments, ref angles } => Some(record_collapse(face, segments, angles)),
            Gesture::TurnOver => Some(Operation::TurnOver),
            Gesture::Recorded(ref op) => Some(op.clone()),
        })
    }

    /// Commits a gesture: settled first, recorded on the live paper, the
    /// paper back to its state before, the recorded operation applied.
    pub fn commit(&mut self, gesture: &Gesture) -> Result<Commit, OperationError> {
        self.settle_finish();
        let before = self.encode_live();
        let Some(recorded) = self.record(gesture)? else {
            return Ok(Commit { faces_split: 0, recorded: None });
        };
        let faces_split = self.commit_recorded(&before, &recorded)?;
        Ok(Commit { faces_split, recorded: Some(recorded) })
    }

    /// The paper back to `before`, the recorded operation applied; refused
    /// (the paper left as `before`) when it cannot be applied.
    fn commit_recorded(&mut self, before: &[u8], recorded: &Operation) -> Result<u32, OperationError> {
        self.restore(before)?;
        let applied = self.apply(recorded).and_then(|applied| self.exact().map(|()| applied));
        if applied.is_err() {
            self.restore(before)?;
        }
        self.changed();
        Ok(applied?.faces_split)
    }

    /// Opens a rotation gesture of face `face` about its crease `edge`.
    pub fn begin_rotation(&mut self, face: FaceId, edge: EdgeId) -> Result<(), OperationError> {
        self.settle_finish();
        let before = self.encode_live();
        self.sheet.begin_rotation(face, edge)?;
        self.rotation = Some(OpenRotation { before, face, edge, hinge: None });
        Ok(())
    }

    /// The lines face `face` can turn about, pressed at `press` (world),
    /// with their flaps, and which of them the paper's axis rule names (the
    /// line of the face's crease opposite the press), if any.
    /// With `own`, the lines of the face's own creases instead, for a
    /// compound fold (`hinges::face_lines`).
    pub fn hinges(&self, face: FaceId, press: DVec3, own: bool) -> (Vec<Hinge>, Option<usize>) {
        let hinges = if own { face_lines(&self.sheet.paper, face, press) } else { self.flaps.borrow_mut().hinges_of(&self.sheet.paper, face, press) };
        let axis = self.sheet.axis_for(face, press);
        let preferred = axis.and_then(|e| hinges.iter().position(|h| h.line.creases.contains(&e)));
        (hinges, preferred)
    }

    /// The faces that would turn with face `face` about the line of crease
    /// `edge`: the flap and the layers `layers` takes along, turning
    /// towards the viewer (`upward`) or behind.
    pub fn moving_faces(&self, face: FaceId, edge: EdgeId, layers: Layers, upward: bool) -> Result<Vec<FaceId>, OperationError> {
        let paper = &self.sheet.paper;
        if face as usize >= paper.faces.len() {
            return Err(OperationError::new("not-there", format!("no face {face}")));
        }
        let line = line_of(paper, edge).ok_or_else(|| OperationError::new("not-an-axis", "the edge is not a crease"))?;
        self.flaps.borrow_mut().moving_faces(paper, face, &line, layers, upward).map_err(|e| OperationError::new(e.reason(), e.to_string()))
    }

    /// Opens a rotation gesture of the flap of face `face` about the line of
    /// its crease `edge` (see `moving_faces`); committed as a hinge fold.
    pub fn begin_hinge_rotation(&mut self, face: FaceId, edge: EdgeId, layers: Layers, upward: bool) -> Result<(), OperationError> {
        self.settle_finish();
        let moving = self.moving_faces(face, edge, layers, upward)?;
        let before = self.encode_live();
        self.sheet.begin_flap_rotation(face, edge, &moving)?;
        self.sheet.stop_at_contact();
        self.rotation = Some(OpenRotation { before, face, edge, hinge: Some(layers) });
        Ok(())
    }

    /// Opens a rotation gesture for a recorded fold (to animate it);
    /// returns the angle it turns by, in the gesture's sense.
    pub fn begin_fold(&mut self, op: &Operation) -> Result<f64, OperationError> {
        if let &Operation::HingeFold { face, axis, angle, layers } = op {
            self.settle_finish();
            let hinge = locate_hinge_fold(&self.sheet.paper, face, axis, angle, layers)?;
            let before = self.encode_live();
            self.sheet.begin_flap_rotation(hinge.face, hinge.edge, &hinge.moving)?;
            let layers = Layers::from_code(layers).unwrap_or(Layers::Lifted);
            self.rotation = Some(OpenRotation { before, face: hinge.face, edge: hinge.edge, hinge: Some(layers) });
            return Ok(hinge.angle);
        }
        let &Operation::Fold { face, axis, angle } = op else {
            return Err(OperationError::new("not-a-fold", "the operation is not a fold"));
        };
        self.settle_finish();
        let fold = locate_fold(&self.sheet.paper, face, axis, angle)?;
        self.begin_rotation(fold.face, fold.edge)?;
        Ok(fold.angle)
    }

    /// Whether the faces' layers changed (`Sheet::set_rotation`).
    pub fn set_rotation(&mut self, angle: f64) -> Result<bool, OperationError> {
        let layers_changed = self.sheet.set_rotation(angle)?;
        self.changed();
        Ok(layers_changed)
    }

    /// Ends the rotation gesture and commits it as a recorded fold.
    /// Refused, the paper as it was before the gesture, when the fold leaves
    /// it flat with no valid order of its layers (`SheetError::Blocked`).
    pub fn end_rotation(&mut self) -> Result<Operation, OperationError> {
        let angle = self.sheet.rotation_axis().map_or(0.0, |(_, _, angle)| angle);
        if self.rotation.is_none() {
            self.sheet.end_rotation()?;
            return Err(OperationError::new("no-gesture", "no rotation to end"));
        }
        // A flap turned by hand is recorded from the paper before it, and the
        // record applied to that paper is the commit: the live turn's own end
        // (its landing, its layers solved) would be worked out only to be
        // thrown away — unless the flap met paper where it starts, which only
        // the live turn knows (refused there, naming the two faces).
        let hinge = self.rotation.as_ref().is_some_and(|open| open.hinge.is_some());
        let met_at_start = self.sheet.rotation_contact().is_some() && angle == 0.0;
        if !hinge || met_at_start {
            if let Err(error) = self.sheet.end_rotation() {
                if let Some(open) = self.rotation.take() {
                    self.restore(&open.before)?;
                    self.changed();
                }
                return Err(error.into());
            }
        }
        let open = self
            .rotation
            .take()
            .ok_or_else(|| OperationError::new("no-gesture", "no rotation to end"))?;
        let recorded = match open.hinge {
            // Which way is towards the viewer is read from the paper before the turn.
            Some(layers) => self.decoded(&open.before).and_then(|before| record_hinge_fold(&before, open.face, open.edge, angle, layers)),
            None => record_fold(&self.sheet.paper, open.face, open.edge, angle),
        };
        // A turn that cannot be recorded is not kept: the log is the paper's whole story.
        let recorded = match recorded {
            Ok(recorded) => recorded,
            Err(error) => {
                self.restore(&open.before)?;
                self.changed();
                return Err(error);
            }
        };
        self.commit_recorded(&open.before, &recorded)?;
        Ok(recorded)
    }

    /// Drops the rotation gesture: the paper as it was before it. Whether one was open.
    pub fn cancel_rotation(&mut self) -> Result<bool, OperationError> {
        let Some(open) = self.rotation.take() else { return Ok(false) };
        self.restore(&open.before)?;
        self.changed();
        Ok(true)
    }

    /// The positions `t` (0–1) of the way through a recorded collapse or
    /// reverse fold, without making it: a frame of its animation (or of its
    /// preview while the hand drags it).
    pub fn collapse_frame(&mut self, op: &Operation, t: f64) -> Result<Vec<DVec3>, OperationError> {
        self.settle_finish();
        let (f, targets) = match *op {
            Operation::Collapse { face, ref segments, ref angles } => locate_collapse(&self.sheet.paper, face, segments, angles)?,
            // Planned folds (a search, layer solves) are located once per paper, not per frame.
            Operation::ReverseFold { .. } | Operation::CompoundFold { .. } => match &self.preview {
                Some(p) if p.op == *op && p.pos == self.sheet.paper.pos => (p.fixed, p.targets.clone()),
                _ => {
                    let (fixed, targets) = match *op {
                        Operation::ReverseFold { face, axis, outside } => locate_reverse_fold(&self.sheet.paper, face, axis, outside)?,
                        Operation::CompoundFold { kind, face, axis } => {
                            let (fixed, layered) = locate_compound_fold(&self.sheet.paper, kind, face, axis)?;
                            (fixed, layered.targets)
                        }
                        _ => unreachable!("matched above"),
                    };
                    let pos = self.sheet.paper.pos.clone();
                    self.preview = Some(PreviewPlan { op: op.clone(), pos, fixed, targets: targets.clone(), layers: None });
                    (fixed, targets)
                }
            },
            _ => return Err(OperationError::new("not-a-collapse", "the operation is not a collapse")),
        };
        Ok(self.sheet.collapse_frame(f, &targets, t)?)
    }

    /// Every face's layer once the planned fold `op` (a reverse or compound
    /// fold being previewed) is made: past half of its way, its preview is
    /// drawn at them, so that its faces coming down onto the stack never lie
    /// in one plane with the layer beneath at one height. Worked out once per
    /// paper (the fold made on a copy); None when it cannot be made or is
    /// not a planned fold.
    pub fn preview_layers(&mut self, op: &Operation) -> Option<Vec<i32>> {
        if !matches!(op, Operation::ReverseFold { .. } | Operation::CompoundFold { .. }) {
            return None;
        }
        if let Some(plan) = self.preview.as_ref().filter(|p| p.op == *op && p.pos == self.sheet.paper.pos) {
            if let Some(layers) = &plan.layers {
                return Some(layers.clone());
            }
        }
        let mut made = self.sheet.clone();
        apply(&mut made, op).ok()?;
        let layers: Vec<i32> = made.paper.faces.iter().map(|f| f.layer).collect();
        if let Some(plan) = self.preview.as_mut().filter(|p| p.op == *op && p.pos == self.sheet.paper.pos) {
            plan.layers = Some(layers.clone());
        }
        Some(layers)
    }

    /// Plans the collapses of the sheet's precreases that move the point
    /// `press` of face `face` (`crate::collapses`), each as the recorded
    /// collapse to preview and commit, with where it lands the press.
    pub fn plan_collapses(&self, face: FaceId, press: DVec3) -> Vec<(Operation, DVec3)> {
        let paper = &self.sheet.paper;
        crate::collapses::collapses(paper, face, press)
            .into_iter()
            .filter_map(|c| {
                let fixed = paper.face_cp_centroid(c.fixed);
                let inside = point_inside(paper, c.fixed, fixed)?;
                let segments: Vec<[DVec2; 2]> = c
                    .targets
                    .iter()
                    .map(|&(e, _)| {
                        let edge = &paper.edges[e as usize];
                        [paper.cp[edge.a as usize], paper.cp[edge.b as usize]]
                    })
                    .collect();
                let angles: Vec<f64> = c.targets.iter().map(|t| t.1).collect();
                Some((record_collapse(inside, &segments, &angles), c.landing))
            })
            .collect()
    }

    /// Plans a reverse fold of the tip of face `face`'s flap beyond the line
    /// of its hinge crease `edge` (inside, or `outside`): the operation to
    /// preview with `collapse_frame` and commit as `Gesture::Recorded`.
    /// Refused (nothing planned) when it cannot be made there.
    pub fn plan_reverse_fold(&self, face: FaceId, edge: EdgeId, outside: bool) -> Result<Operation, OperationError> {
        let (inside, axis) = line_fold_points(&self.sheet.paper, face, edge)?;
        // Planned only when it can be made: found again and flat.
        locate_reverse_fold(&self.sheet.paper, grid_point(inside), grid_point(axis), outside)?;
        Ok(Operation::ReverseFold { face: grid_point(inside), axis: grid_point(axis), outside })
    }

    /// The fold lines a petal fold pressed on face `face` at the world
    /// point `press` takes first, as one gesture: the kite lines and the
    /// line across their ends (`crate::petal_lines`), each through every
    /// layer under it; None when the flap has creases of its own already
    /// (or no point to lift).
    pub fn petal_lines(&self, face: FaceId, press: DVec3) -> Option<Gesture> {
        crate::petal_lines::petal_lines(&self.sheet.paper, face, press.truncate()).map(|lines| lines_from_above(&lines))
    }

    /// The creases a squash fold of face `face`'s flap over the line of its
    /// crease `edge`, pressed at the world point `press`, takes first, as
    /// one gesture: the lines halving the angle between the flap's spine and
    /// its hinge, through the flap's own layers (`crate::squash_lines`);
    /// None when the flap has them already (or no spine on the hinge).
    pub fn squash_lines(&self, face: FaceId, edge: EdgeId, press: DVec3) -> Option<Gesture> {
        crate::squash_lines::squash_lines(&self.sheet.paper, face, edge, press.truncate()).map(Gesture::CreaseAlong)
    }

    /// The fold lines a rabbit ear pressed on face `face` at the world point
    /// `press` and dragged towards `towards` takes first, as one gesture:
    /// the ear's spine on to the base, and the two lines halving the angles
    /// at the base's ends (`crate::rabbit_ear_lines`), each through every
    /// layer under it. None when the triangle has its lines (the fold is
    /// made on them); refused when its sides beside the ear differ.
    pub fn rabbit_ear_lines(&self, face: FaceId, press: DVec3, towards: DVec3) -> Result<Option<Gesture>, OperationError> {
        use crate::rabbit_ear_lines::RabbitEarLines;
        match crate::rabbit_ear_lines::rabbit_ear_lines(&self.sheet.paper, face, press.truncate(), towards.truncate()) {
            Ok(lines) => Ok(Some(lines_from_above(&lines))),
            Err(RabbitEarLines::NoneNeeded) => Ok(None),
            Err(RabbitEarLines::Unequal) => Err(OperationError::new(
                "unequal-sides",
                "a rabbit ear is made here on a triangle whose two sides beside the ear are equal (as a square's half): this one's differ",
            )),
        }
    }

    /// Plans a compound fold (`crate::compound_folds`) turning face `face`
    /// over its crease `edge`: the operation to preview with
    /// `collapse_frame` and commit as `Gesture::Recorded`. Refused (nothing
    /// planned) when the paper cannot fold flat that way.
    /// A squash fold may be pressed on any face of the flap's top layer and
    /// given any crease of its hinge's line (`crate::squash_lines::squash_press`).
    pub fn plan_compound_fold(&self, kind: CompoundKind, face: FaceId, edge: EdgeId) -> Result<Operation, OperationError> {
        let (face, edge) = match kind {
            CompoundKind::Squash => crate::squash_lines::squash_press(&self.sheet.paper, face, edge)
                .ok_or_else(|| OperationError::new("not-a-hinge", "the pressed layer does not reach the line it would turn over"))?,
            _ => (face, edge),
        };
        let (inside, axis) = line_fold_points(&self.sheet.paper, face, edge)?;
        locate_compound_fold(&self.sheet.paper, kind, grid_point(inside), grid_point(axis))?;
        Ok(Operation::CompoundFold { kind, face: grid_point(inside), axis: grid_point(axis) })
    }
}

/// Fold lines between world points of the table, each drawn from above
/// (through every layer under it), made as one step.
fn lines_from_above(lines: &[[DVec2; 2]]) -> Gesture {
    let above = |p: DVec2| DVec3::new(p.x, p.y, 1.0);
    Gesture::Creases(lines.iter().map(|&[a, b]| Wedge::Orthographic { a: above(a), b: above(b), view: DVec3::NEG_Z }).collect())
}

pub fn decode_snapshot(bytes: &[u8]) -> Result<Paper, OperationError> {
    snapshot::decode(bytes).map_err(|e| OperationError::new("bad-snapshot", e))
}
