//! The recorded operation: what a committed gesture did to the paper, as
//! data that names the paper only by crease-pattern geometry (points and
//! segments on the unfolded sheet), never by handles, on a fixed grid so
//! that it encodes compactly and replays exactly. The operation log, undo,
//! share links and the gallery are all made of these.
//!
//! The binary codec is the share link's log format 1 (`encodeLog` /
//! `decodeLog` in web/sequence/share-link.ts, which reads and writes the
//! very same bytes): a varint count of operations, then each operation as
//! a varint tag and its fields as zigzag varints of grid integers.
//! [`decode_log`] is total: any bytes give a log or a [`DecodeError`],
//! never a panic, and every loop is bounded by the input's length.

/// Crease-pattern coordinates are kept on a grid of 2⁻²⁰ of the sheet's side.
pub const GRID: f64 = (1u64 << 20) as f64;
/// Fold angles are kept in hundredths of a degree.
pub const ANGLE_STEPS_PER_DEGREE: f64 = 100.0;
/// Squash factors are kept in thousandths.
pub const FACTOR_STEPS: f64 = 1000.0;
/// Largest angle step when a recorded fold is applied (radians): 5°.
pub const FOLD_STEP: f64 = (5.0 * std::f64::consts::PI) / 180.0;
/// Most operations a log may hold.
pub const MAX_OPERATIONS: usize = 2_000;
/// Most crease segments a log may hold. Each segment splits one face, so a
/// replay never makes more than 1 + this many faces.
pub const MAX_SEGMENTS: usize = 20_000;

/// x0, y0, x1, y1 of a crease-pattern segment, on the grid.
pub type GridSegment = [i64; 4];

#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Operation {
    /// A crease pattern laid on a fresh sheet (a file from another tool);
    /// only ever the first step of a log.
    CreasePattern { segments: Vec<GridSegment> },
    /// A fold line: one segment per face it cut.
    Crease { segments: Vec<GridSegment> },
    /// A face turned about one of its creases. `face` is a point inside the
    /// face, `axis` a point on the crease; `angle` is in hundredths of a
    /// degree, right-handed about the crease as it runs in the face's
    /// counter-clockwise loop (positive: a valley fold seen from the front).
    Fold { face: [i64; 2], axis: [i64; 2], angle: i64 },
    /// Every vertex moved towards the plane through `point` perpendicular to
    /// `direction` (need not be unit) by `factor` thousandths of its distance.
    Squash { direction: [i64; 3], point: [i64; 3], factor: i64 },
    /// Several creases driven to their fold angles together, the face at
    /// `face` staying still: every crease on `segments[k]` goes to
    /// `angles[k]` (hundredths of a degree, positive valley).
    Collapse { face: [i64; 2], segments: Vec<GridSegment>, angles: Vec<i64> },
    /// A flap turned about a line of creases, as a hand folds it
    /// (`crate::hinges`): `face` a point inside the pressed face, `axis` a
    /// point on a crease of the line (in any layer), `angle` in hundredths
    /// of a degree as the viewer sees it (positive: towards the viewer, a
    /// valley fold; negative: behind, a mountain fold), `layers` the code of
    /// the [`crate::hinges::Layers`] that turn.
    HingeFold { face: [i64; 2], axis: [i64; 2], angle: i64, layers: u64 },
    /// The model turned over, as diagrams do (half a turn about the
    /// vertical line through its middle).
    TurnOver,
    /// A fold line made as paper is precreased, folded and unfolded: one
    /// segment per face it cut (as `Crease`), each crease given the sense
    /// `valley` (towards the viewer) or not (a mountain crease) as the
    /// viewer saw it.
    Precrease { segments: Vec<GridSegment>, valley: bool },
    /// A reverse fold (`crate::hinges::reverse_fold_targets`): the tip of
    /// the pressed face's flap beyond a line of creases turned in between
    /// its layers, or round them (`outside`). `face` is a point inside the
    /// pressed face, `axis` a point on a crease of the line.
    ReverseFold { face: [i64; 2], axis: [i64; 2], outside: bool },
    /// A compound fold by hand (`crate::compound_folds`): the pressed face
    /// turned over a crease flat, the paper round it folding as little as it
    /// must. `face` is a point inside the pressed face, `axis` a point on
    /// the crease; `kind` names what the person chose.
    CompoundFold { kind: CompoundKind, face: [i64; 2], axis: [i64; 2] },
}

/// What a person chose a compound fold as, planned as the least motion
/// (`crate::compound_folds`): a petal fold lifts the pressed face towards
/// the viewer; an open sink turns the paper that moves inside out, in
/// between the layers it lay on; a squash fold opens a flap and presses its
/// spine onto its hinge, on the squash lines (`crate::squash_lines`) that
/// make the opened flap the least motion; a rabbit-ear fold folds two
/// sides of a triangle onto the third, on its lines
/// (`crate::rabbit_ear_lines`), the ear laid to one side.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CompoundKind {
    Petal,
    OpenSink,
    Squash,
    RabbitEar,
}

impl CompoundKind {
    pub fn code(self) -> u64 {
        match self {
            CompoundKind::Petal => 0,
            CompoundKind::OpenSink => 1,
            CompoundKind::Squash => 2,
            CompoundKind::RabbitEar => 3,
        }
    }

    pub fn from_code(code: u64) -> Option<CompoundKind> {
        match code {
            0 => Some(CompoundKind::Petal),
            1 => Some(CompoundKind::OpenSink),
            2 => Some(CompoundKind::Squash),
            3 => Some(CompoundKind::RabbitEar),
            _ => None,
        }
    }
}

/// JavaScript's `Math.round` (halves towards +∞), which the grid has always
/// been rounded with; `f64::round` rounds halves away from zero.
pub fn js_round(x: f64) -> f64 {
    let floor = x.floor();
    if x - floor >= 0.5 {
        floor + 1.0
    } else {
        floor
    }
}

/// The nearest grid integer of a coordinate.
pub fn to_grid(x: f64) -> i64 {
    js_round(x * GRID) as i64
}

/// The coordinate of a grid integer (exact: k / 2²⁰).
pub fn from_grid(k: i64) -> f64 {
    k as f64 / GRID
}

/// A recorded angle (hundredths of a degree) in radians.
pub fn angle_radians(steps: i64) -> f64 {
    (steps as f64 / ANGLE_STEPS_PER_DEGREE) * (std::f64::consts::PI / 180.0)
}

/// An angle in radians as recorded (hundredths of a degree).
pub fn angle_steps(radians: f64) -> i64 {
    js_round(((radians * 180.0) / std::f64::consts::PI) * ANGLE_STEPS_PER_DEGREE) as i64
}

pub fn segment_coordinates(segments: &[GridSegment]) -> Vec<f64> {
    segments.iter().flatten().map(|&k| from_grid(k)).collect()
}

/// Tags are never renumbered: a link keeps its meaning.
mod tag {
    pub const CREASE: u64 = 0;
    pub const FOLD: u64 = 1;
    pub const SQUASH: u64 = 2;
    pub const COLLAPSE: u64 = 3;
    pub const CREASE_PATTERN: u64 = 4;
    pub const HINGE_FOLD: u64 = 5;
    pub const TURN_OVER: u64 = 6;
    pub const PRECREASE: u64 = 7;
    pub const REVERSE_FOLD: u64 = 8;
    pub const COMPOUND_FOLD: u64 = 9;
}

/// Why bytes are not a log.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DecodeError {
    /// Cut short, a number too long, or bytes after the last operation.
    Corrupt(&'static str),
    /// More operations or segments than a log may hold.
    TooLarge,
    /// Well-formed bytes that are no log: an unknown tag, or a field out of bounds.
    Invalid(String),
}

impl DecodeError {
    /// A short stable code.
    pub fn reason(&self) -> &'static str {
        match self {
            DecodeError::Corrupt(_) => "corrupt",
            DecodeError::TooLarge => "too-large",
            DecodeError::Invalid(_) => "invalid",
        }
    }
}

impl std::fmt::Display for DecodeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DecodeError::Corrupt(what) => write!(f, "the log is damaged ({what})"),
            DecodeError::TooLarge => f.write_str("the log holds more than a log may"),
            DecodeError::Invalid(what) => write!(f, "the log holds an operation Tsuru cannot use ({what})"),
        }
    }
}

impl std::error::Error for DecodeError {}

struct Writer(Vec<u8>);

impl Writer {
    fn varint(&mut self, mut n: u64) {
        while n >= 0x80 {
            self.0.push((n % 0x80) as u8 | 0x80);
            n /= 0x80;
        }
        self.0.push(n as u8);
    }
    fn signed(&mut self, n: i64) {
        self.varint(if n >= 0 { 2 * n as u64 } else { (-2 * (n as i128) - 1) as u64 });
    }
    fn count(&mut self, n: usize) {
        self.varint(n as u64);
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    /// Unsigned LEB128 of at most 8 bytes (56 bits), as the TypeScript reader.
    fn varint(&mut self) -> Result<u64, DecodeError> {
        let mut n = 0u64;
        for shift in 0..8 {
            let byte = *self.bytes.get(self.at).ok_or(DecodeError::Corrupt("truncated"))?;
            self.at += 1;
            n |= u64::from(byte & 0x7f) << (7 * shift);
            if byte < 0x80 {
                return Ok(n);
            }
        }
        Err(DecodeError::Corrupt("number too long"))
    }
    fn signed(&mut self) -> Result<i64, DecodeError> {
        let n = self.varint()?;
        // n < 2⁵⁶: both branches fit.
        Ok(if n % 2 == 0 { (n / 2) as i64 } else { -(n.div_ceil(2) as i64) })
    }
    /// A count that the remaining bytes could hold, `each` bytes at least per item.
    fn count(&mut self, max: usize, each: usize) -> Result<usize, DecodeError> {
        let n = self.varint()?;
        if n > max as u64 {
            return Err(DecodeError::TooLarge);
        }
        let n = n as usize;
        if n * each > self.bytes.len() - self.at {
            return Err(DecodeError::Corrupt("truncated"));
        }
        Ok(n)
    }
    fn points<const N: usize>(&mut self) -> Result<[i64; N], DecodeError> {
        let mut out = [0; N];
        for x in &mut out {
            *x = self.signed()?;
        }
        Ok(out)
    }
    fn segments(&mut self) -> Result<Vec<GridSegment>, DecodeError> {
        let n = self.count(MAX_SEGMENTS, 4)?;
        (0..n).map(|_| self.points()).collect()
    }
}

fn write_operation(w: &mut Writer, op: &Operation) {
    let segments = |w: &mut Writer, tag: u64, segments: &[GridSegment]| {
        w.varint(tag);
        w.count(segments.len());
        segments.iter().flatten().for_each(|&x| w.signed(x));
    };
    match op {
        Operation::CreasePattern { segments: s } => segments(w, tag::CREASE_PATTERN, s),
        Operation::Crease { segments: s } => segments(w, tag::CREASE, s),
        Operation::Fold { face, axis, angle } => {
            w.varint(tag::FOLD);
            face.iter().chain(axis).for_each(|&x| w.signed(x));
            w.signed(*angle);
        }
        Operation::Squash { direction, point, factor } => {
            w.varint(tag::SQUASH);
            direction.iter().chain(point).for_each(|&x| w.signed(x));
            w.varint(*factor as u64);
        }
        Operation::Collapse { face, segments, angles } => {
            w.varint(tag::COLLAPSE);
            face.iter().for_each(|&x| w.signed(x));
            w.count(angles.len());
            for (segment, &angle) in segments.iter().zip(angles) {
                segment.iter().for_each(|&x| w.signed(x));
                w.signed(angle);
            }
        }
        Operation::HingeFold { face, axis, angle, layers } => {
            w.varint(tag::HINGE_FOLD);
            face.iter().chain(axis).for_each(|&x| w.signed(x));
            w.signed(*angle);
            w.varint(*layers);
        }
        Operation::TurnOver => w.varint(tag::TURN_OVER),
        Operation::Precrease { segments: s, valley } => {
            segments(w, tag::PRECREASE, s);
            w.varint(u64::from(*valley));
        }
        Operation::ReverseFold { face, axis, outside } => {
            w.varint(tag::REVERSE_FOLD);
            face.iter().chain(axis).for_each(|&x| w.signed(x));
            w.varint(u64::from(*outside));
        }
        Operation::CompoundFold { kind, face, axis } => {
            w.varint(tag::COMPOUND_FOLD);
            w.varint(kind.code());
            face.iter().chain(axis).for_each(|&x| w.signed(x));
        }
    }
}

fn read_operation(r: &mut Reader) -> Result<Operation, DecodeError> {
    match r.varint()? {
        tag::CREASE => Ok(Operation::Crease { segments: r.segments()? }),
        tag::CREASE_PATTERN => Ok(Operation::CreasePattern { segments: r.segments()? }),
        tag::FOLD => Ok(Operation::Fold { face: r.points()?, axis: r.points()?, angle: r.signed()? }),
        tag::SQUASH => Ok(Operation::Squash {
            direction: r.points()?,
            point: r.points()?,
            factor: r.varint()? as i64,
        }),
        tag::COLLAPSE => {
            let face = r.points()?;
            let n = r.count(MAX_SEGMENTS, 5)?;
            let mut segments = Vec::with_capacity(n);
            let mut angles = Vec::with_capacity(n);
            for _ in 0..n {
                segments.push(r.points()?);
                angles.push(r.signed()?);
            }
            Ok(Operation::Collapse { face, segments, angles })
        }
        tag::HINGE_FOLD => Ok(Operation::HingeFold {
            face: r.points()?,
            axis: r.points()?,
            angle: r.signed()?,
            layers: r.varint()?,
        }),
        tag::TURN_OVER => Ok(Operation::TurnOver),
        tag::REVERSE_FOLD => {
            let (face, axis) = (r.points()?, r.points()?);
            match r.varint()? {
                kind @ 0..=1 => Ok(Operation::ReverseFold { face, axis, outside: kind == 1 }),
                other => Err(DecodeError::Invalid(format!("a reverse fold of unknown kind {other}"))),
            }
        }
        tag::COMPOUND_FOLD => {
            let code = r.varint()?;
            let kind = CompoundKind::from_code(code).ok_or_else(|| DecodeError::Invalid(format!("a compound fold of unknown kind {code}")))?;
            Ok(Operation::CompoundFold { kind, face: r.points()?, axis: r.points()? })
        }
        tag::PRECREASE => {
            let segments = r.segments()?;
            match r.varint()? {
                sense @ 0..=1 => Ok(Operation::Precrease { segments, valley: sense == 1 }),
                other => Err(DecodeError::Invalid(format!("a crease of unknown sense {other}"))),
            }
        }
        other => Err(DecodeError::Invalid(format!("unknown operation {other}"))),
    }
}

/// The log's bytes.
pub fn encode_log(ops: &[Operation]) -> Vec<u8> {
    let mut w = Writer(Vec::new());
    w.count(ops.len());
    for op in ops {
        write_operation(&mut w, op);
    }
    w.0
}

/// One operation as a log of one (how an operation crosses into JavaScript).
pub fn encode_operation(op: &Operation) -> Vec<u8> {
    encode_log(std::slice::from_ref(op))
}

/// The operations in the bytes, read as they are written, without
/// [`validate_log`]'s bounds (for logs the engine itself recorded).
pub fn read_log(bytes: &[u8]) -> Result<Vec<Operation>, DecodeError> {
    let mut r = Reader { bytes, at: 0 };
    let n = r.count(MAX_OPERATIONS, 1)?;
    let ops = (0..n).map(|_| read_operation(&mut r)).collect::<Result<Vec<_>, _>>()?;
    if r.at != bytes.len() {
        return Err(DecodeError::Corrupt("trailing bytes"));
    }
    Ok(ops)
}

/// The one operation of a log of one.
pub fn read_operation_bytes(bytes: &[u8]) -> Result<Operation, DecodeError> {
    let mut ops = read_log(bytes)?;
    match ops.len() {
        1 => Ok(ops.remove(0)),
        n => Err(DecodeError::Invalid(format!("{n} operations where one was expected"))),
    }
}

/// A log from untrusted bytes: [`read_log`] and then [`validate_log`], the
/// bounds of the share link's schema.
pub fn decode_log(bytes: &[u8]) -> Result<Vec<Operation>, DecodeError> {
    let ops = read_log(bytes)?;
    validate_log(&ops)?;
    Ok(ops)
}

/// The bounds every field of a shared log keeps (those of the valibot
/// schema in web/sequence/share-link.ts): points of the sheet in [0, 1]²,
/// squash geometry within ±1000 and a direction of some length, angles
/// within ±180°, factors within 0–1000, segments in fours and not too many,
/// a crease pattern only first.
pub fn validate_log(ops: &[Operation]) -> Result<(), DecodeError> {
    let invalid = |what: &str| Err(DecodeError::Invalid(what.to_owned()));
    let unit = |k: &i64| (0..=GRID as i64).contains(k);
    let finite = |k: &i64| (-1000 * GRID as i64..=1000 * GRID as i64).contains(k);
    let angle = |a: &i64| (-180 * ANGLE_STEPS_PER_DEGREE as i64..=180 * ANGLE_STEPS_PER_DEGREE as i64).contains(a);
    let segments_ok = |s: &[GridSegment]| !s.is_empty() && s.iter().flatten().all(unit);
    if ops.len() > MAX_OPERATIONS {
        return Err(DecodeError::TooLarge);
    }
    let mut total_segments = 0;
    for (k, op) in ops.iter().enumerate() {
        match op {
            Operation::CreasePattern { segments } | Operation::Crease { segments } | Operation::Precrease { segments, .. } => {
                if !segments_ok(segments) {
                    return invalid("a segment off the sheet");
                }
                if matches!(op, Operation::CreasePattern { .. }) && k != 0 {
                    return invalid("a crease pattern comes first");
                }
                total_segments += segments.len();
            }
            Operation::Fold { face, axis, angle: a } => {
                if !face.iter().chain(axis).all(unit) || !angle(a) {
                    return invalid("a fold off the sheet or beyond a half turn");
                }
            }
            Operation::Squash { direction, point, factor } => {
                let [x, y, z] = direction.map(from_grid);
                if !direction.iter().chain(point).all(finite) || (x.hypot(y)).hypot(z) <= 1e-3 {
                    return invalid("a squash without a direction");
                }
                if !(0..=FACTOR_STEPS as i64).contains(factor) {
                    return invalid("a squash factor beyond flat");
                }
            }
            Operation::Collapse { face, segments, angles } => {
                if !face.iter().all(unit) || !segments_ok(segments) || !angles.iter().all(angle) {
                    return invalid("a collapse off the sheet or beyond a half turn");
                }
                if angles.len() != segments.len() {
                    return invalid("one angle per segment");
                }
                total_segments += segments.len();
            }
            Operation::HingeFold { face, axis, angle: a, layers } => {
                if !face.iter().chain(axis).all(unit) || !angle(a) {
                    return invalid("a fold off the sheet or beyond a half turn");
                }
                if crate::hinges::Layers::from_code(*layers).is_none() {
                    return invalid("a fold of unknown layers");
                }
            }
            Operation::TurnOver => {}
            Operation::ReverseFold { face, axis, .. } => {
                if !face.iter().chain(axis).all(unit) {
                    return invalid("a reverse fold off the sheet");
                }
            }
            Operation::CompoundFold { face, axis, .. } => {
                if !face.iter().chain(axis).all(unit) {
                    return invalid("a compound fold off the sheet");
                }
            }
        }
    }
    if total_segments > MAX_SEGMENTS {
        return invalid("too many creases");
    }
    Ok(())
}
