//! The layer order of a flat folded state, solved exactly: for every two
//! faces that overlap, which one is above.
//!
//! The method is Flat-Folder's (Jason Ku, "Flat-Folder: a flat-folded state
//! solver"), written anew here over flat arrays:
//!
//! 1. **Variables** are the pairs of faces that overlap in the folded state
//!    in more than a border. A variable is a Boolean: the lower-numbered face
//!    of the pair is above (+z), or the other one is.
//! 2. **Constraints**, each on a few variables and checked through a table of
//!    its valid assignments (Flat-Folder's four kinds):
//!    - *taco-taco*: two folded creases ("tacos") along one segment, their four
//!      faces on the same side of it: the two folds nest or lie apart; they
//!      never interleave, as two U's of paper joined at one line cannot.
//!    - *taco-tortilla*: a face that continues across a folded crease's line
//!      (the crease's segment runs through its interior, or it is joined flat
//!      to a neighbour along the line) does not lie between the crease's two
//!      faces.
//!    - *tortilla-tortilla*: two flat joints ("tortillas") along one segment,
//!      or a flat joint through the interior of a face: the sheets on either
//!      side of the line keep one relation.
//!    - *transitivity*: three faces with a common region are not ordered in a
//!      cycle. Three faces that overlap pairwise but share no point may be
//!      (three cards in a pinwheel), so only common regions count.
//! 3. **Forced values**: a folded crease of known sense orders its two faces
//!    (a valley puts their fronts together, a mountain their backs), as do
//!    pairs the caller already knows. Unit propagation spreads them.
//! 4. **Components**: the variables still free, split where no live
//!    constraint joins them; each is searched on its own (backtracking with
//!    propagation), so the number of orders is the product of the components'.
//!
//! Geometry is in the folding plane with one tolerance, a fraction of the
//! state's bounding box ([`LayerDef::tolerance`]); points closer than it are
//! made one first. Faces are general simple
//! polygons: a non-convex face is cut into triangles, whose cut edges are
//! not the face's border and so are not eroded (see [`Piece`]). Candidate
//! pairs come from a sweep over bounding boxes, candidate triples and
//! crossings from the intersection of two faces' sorted neighbour lists:
//! the work grows with the number of overlaps, not with the square of the
//! faces.
//!
//! glam and std only; nothing here knows [`Paper`] but the adapters at the
//! end ([`flat_state_of`], [`order_of_layers`]).

use std::sync::OnceLock;

use glam::DVec2;

use crate::model::Paper;
use crate::plain::MinMax;

/// A flat folded state seen from +z.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FlatState {
    /// Each face's polygon in the folding plane (world x, y), either winding.
    pub polygons: Vec<Vec<DVec2>>,
    /// Whether the face is turned over: its front normal points to −z.
    pub flipped: Vec<bool>,
    pub hinges: Vec<Hinge>,
}

/// Two faces that share an edge, the edge's two world ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hinge {
    pub f: usize,
    pub g: usize,
    pub a: DVec2,
    pub b: DVec2,
    /// Folded (the faces stack, a "taco") or flat (they lie side by side, a
    /// "tortilla"). The constraints read which it is from the geometry; the
    /// flag says whether `sense` applies.
    pub folded: bool,
    /// For a folded hinge: +1 valley (the two faces' fronts come together),
    /// −1 mountain, 0 free (the solver chooses). `Edge::sense`'s convention.
    pub sense: i8,
}

/// A solved order.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LayerOrder {
    /// (upper, lower) for every pair of overlapping faces, upper being nearer
    /// +z; sorted by the pair (min, max), so [`LayerOrder::upper_of`] can
    /// search it.
    pub above: Vec<(usize, usize)>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LayerError {
    /// No valid order exists; `faces` is a pair of faces (smaller first)
    /// whose relation the constraints cannot settle.
    NoOrder { faces: (usize, usize) },
    /// The search ran past [`LayerDef::max_guesses`].
    TooHard,
    /// More faces overlap than [`LayerDef::max_pairs`] allows (at least
    /// `pairs` candidate pairs, of at most `budget`): not worked out.
    TooLarge { pairs: usize, budget: usize },
}

/// The solver's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LayerDef {
    /// Geometric tolerance as a fraction of the larger side of the state's
    /// bounding box (dimensionless). Points closer than it are one point;
    /// two faces overlap when their common region holds a disk of about
    /// this radius; a crease runs through a face when it does so for more
    /// than this length; two hinges lie along one segment when each end of
    /// one is this close to the other's line. 10⁻⁵: ten times Tsuru's
    /// noise — its creases end on the 2⁻²⁰ grid (about 10⁻⁶), and a vertex
    /// shared by several layers lies up to that far apart in each, so at
    /// 10⁻⁶ a tortilla along a taco of the crane's petal fold was seen or
    /// not as the noise fell (`tests/bird_base_e2e.rs`). At 10⁻⁵ as at
    /// 10⁻⁶, 155 of Flat-Folder's 156 corpus patterns get its published
    /// counts (the 156th, an imprecise crease pattern with two folds
    /// 4·10⁻⁷ apart that it holds distinct, needs 10⁻⁷, at which three
    /// others with coarser imprecision fail).
    pub tolerance: f64,
    /// What `tolerance` is a fraction of (world units): None, the larger
    /// side of the state's bounding box; Some(side), a fixed length. Tsuru
    /// gives its sheet's side ([`solved_layers_cached`]): its noise is a
    /// fraction of the sheet, not of the folded model (a square folded in
    /// half eight times is 1/16 across), and a tolerance that does not
    /// change as a fold moves the model's outline lets the memo
    /// ([`LayerCache`]) keep what it knows of the faces that did not move.
    pub scale: Option<f64>,
    /// The most guesses (branching decisions, count) one solve or count may
    /// make before it gives up with [`LayerError::TooHard`].
    pub max_guesses: u64,
    /// The most pairs of faces whose boxes meet (candidates for an overlap:
    /// the problem's size) a build works out; past it the problem is not
    /// built and every solve says [`LayerError::TooLarge`]. None: no limit.
    /// Tsuru's paper gives [`PAIRS_PER_FACE`] per face ([`solved_layers_cached`]).
    pub max_pairs: Option<usize>,
}

/// The layer solve's budget for Tsuru's paper, per face of the model: as
/// many candidate pairs as 256 layers over every face. The square folded in
/// half 9 times through every layer (512 faces, every pair overlapping) is
/// within it, the 10th fold is not; of Flat-Folder's 156 designer patterns
/// the densest has 246 overlapping pairs per face.
pub const PAIRS_PER_FACE: usize = 256;

impl Default for LayerDef {
    fn default() -> Self {
        LayerDef { tolerance: 1e-5, scale: None, max_guesses: 1_000_000, max_pairs: None }
    }
}

/// The size of the problem, in Flat-Folder's terms (its `instagram_data.csv`
/// columns of the same names).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LayerStats {
    pub faces: usize,
    pub variables: usize,
    pub taco_taco: usize,
    pub taco_tortilla: usize,
    pub tortilla_tortilla: usize,
    pub transitivity: usize,
    /// Independent components left after the forced values, and the part
    /// they fixed counted as one (Flat-Folder's count); set by a solve or count.
    pub components: usize,
}

/// Solves with the default [`LayerDef`]: an order in which every pair of
/// `known` (upper, lower) holds (pairs of faces that do not overlap are
/// ignored), or why there is none.
pub fn solve(state: &FlatState, known: &[(usize, usize)]) -> Result<LayerOrder, LayerError> {
    LayerProblem::new(state, &LayerDef::default()).solve(known)
}

/// The number of valid orders, counted up to `limit` (saturating: `limit`
/// means "at least that many"); 0 when there is none.
pub fn count_orders(state: &FlatState, limit: u64) -> Result<u64, LayerError> {
    let counts = LayerProblem::new(state, &LayerDef::default()).component_counts(limit)?;
    Ok(counts.iter().fold(1u64, |total, &c| total.saturating_mul(c).min(limit)))
}

impl LayerOrder {
    /// The upper face of the pair f, g, if they overlap.
    pub fn upper_of(&self, f: usize, g: usize) -> Option<usize> {
        let key = (f.min(g), f.max(g));
        self.above
            .binary_search_by_key(&key, |&(u, l)| (u.min(l), u.max(l)))
            .ok()
            .map(|k| self.above[k].0)
    }

    /// A height per face, from 0 at the bottom of each stack, with
    /// heights[upper] > heights[lower] for every pair of `above` (the longest
    /// path from below): draw a face at `ε · height` along +z and no two
    /// overlapping faces z-fight. A face that overlaps none is at 0. Pairwise
    /// relations may form a cycle among faces that share no common region
    /// (three faces in a pinwheel); no heights satisfy such a cycle, and the
    /// lowest-numbered face still waiting is taken as the cycle's bottom.
    pub fn heights(&self, face_count: usize) -> Vec<i32> {
        let mut uppers: Vec<Vec<usize>> = vec![Vec::new(); face_count];
        let mut waiting = vec![0usize; face_count];
        for &(u, l) in &self.above {
            uppers[l].push(u);
            waiting[u] += 1;
        }
        let mut height = vec![0i32; face_count];
        let mut done = vec![false; face_count];
        let mut ready: Vec<usize> = (0..face_count).rev().filter(|&f| waiting[f] == 0).collect();
        let mut next_stuck = 0;
        for _ in 0..face_count {
            let f = match ready.pop() {
                Some(f) => f,
                None => {
                    while done[next_stuck] {
                        next_stuck += 1;
                    }
                    next_stuck
                }
            };
            if done[f] {
                continue;
            }
            done[f] = true;
            for &u in &uppers[f] {
                height[u] = height[u].max(height[f] + 1);
                if !done[u] {
                    waiting[u] = waiting[u].saturating_sub(1);
                    if waiting[u] == 0 {
                        ready.push(u);
                    }
                }
            }
        }
        height
    }

    /// The sense this order gives folded hinge `hinge`: +1 valley (the faces'
    /// fronts together), −1 mountain; 0 when its faces do not overlap.
    pub fn sense_of(&self, state: &FlatState, hinge: usize) -> i8 {
        let h = &state.hinges[hinge];
        match self.upper_of(h.f, h.g) {
            // g above f is a valley when f's front faces +z (towards g).
            Some(upper) => {
                if (upper == h.g) != state.flipped[h.f] {
                    1
                } else {
                    -1
                }
            }
            None => 0,
        }
    }
}

// ---------------------------------------------------------------- geometry

/// A convex part of a face, counter-clockwise. `border[i]` tells whether the
/// edge from `points[i]` to `points[i + 1]` is the face's border (eroded by
/// the tolerance in every overlap test) or a cut inside a non-convex face
/// (kept where it is: a region astride a cut has a part in each piece).
#[derive(Clone, Debug)]
struct Piece {
    points: Vec<DVec2>,
    border: Vec<bool>,
    /// The piece eroded by the tolerance (its box clipped by its own
    /// half-planes, [`Clipper::clip_by`]), and that polygon's box: worked
    /// out once, not once per pair it is tested against. Empty when the
    /// erosion leaves nothing.
    eroded: Vec<DVec2>,
    eroded_box: (DVec2, DVec2),
}

impl Piece {
    fn new(points: Vec<DVec2>, border: Vec<bool>, tol: f64, clipper: &mut Clipper) -> Self {
        let mut piece = Piece { points, border, eroded: Vec::new(), eroded_box: (DVec2::INFINITY, DVec2::NEG_INFINITY) };
        clipper.start(&piece, tol);
        if clipper.clip_by(&piece, tol) {
            piece.eroded = clipper.a.clone();
            piece.eroded_box = bounds(&piece.eroded);
        }
        piece
    }
}

fn signed_area(points: &[DVec2]) -> f64 {
    let n = points.len();
    0.5 * (0..n).map(|i| points[i].perp_dot(points[(i + 1) % n])).sum::<f64>()
}

fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    crate::model::distance_to_segment(p, a, b)
}

/// The state with every point (polygon corners, hinge ends) moved onto the
/// first point, in order of x then y, within `tol` of it: points the
/// tolerance cannot tell apart become one, so that two hinges meeting at a
/// vertex share it exactly and a face's corner on a hinge's end is on it.
/// A grid of cells `tol` wide finds the neighbours.
fn snap_points(state: &FlatState, tol: f64) -> FlatState {
    let mut points: Vec<DVec2> = state.polygons.iter().flatten().copied().collect();
    for h in &state.hinges {
        points.push(h.a);
        points.push(h.b);
    }
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_unstable_by(|&i, &j| points[i].x.total_cmp(&points[j].x).then(points[i].y.total_cmp(&points[j].y)).then(i.cmp(&j)));
    let cell_of = |p: DVec2| ((p.x / tol).floor() as i64, (p.y / tol).floor() as i64);
    let mut representatives: MixMap<(i64, i64), Vec<DVec2>> = MixMap::default();
    let mut snapped = points.clone();
    if tol > 0.0 && tol.is_finite() {
        let mut previous: Option<usize> = None;
        for &i in &order {
            let p = points[i];
            if !p.is_finite() {
                continue;
            }
            // A point met again (a vertex of several faces, or of layers over one
            // another) goes where it went the first time: nothing since was nearer.
            if let Some(j) = previous.filter(|&j| points[j] == p) {
                snapped[i] = snapped[j];
                continue;
            }
            previous = Some(i);
            let (cx, cy) = cell_of(p);
            let mut found: Option<DVec2> = None;
            'cells: for dx in -1..=1 {
                for dy in -1..=1 {
                    if let Some(list) = representatives.get(&(cx + dx, cy + dy)) {
                        if let Some(&r) = list.iter().find(|r| r.distance(p) <= tol) {
                            found = Some(r);
                            break 'cells;
                        }
                    }
                }
            }
            match found {
                Some(r) => snapped[i] = r,
                None => representatives.entry((cx, cy)).or_default().push(p),
            }
        }
    }
    let mut next = snapped.into_iter();
    let polygons = state.polygons.iter().map(|p| p.iter().map(|_| next.next().expect("a point")).collect()).collect();
    let hinges = state
        .hinges
        .iter()
        .map(|h| Hinge { a: next.next().expect("a point"), b: next.next().expect("a point"), ..*h })
        .collect();
    FlatState { polygons, flipped: state.flipped.clone(), hinges }
}

/// The loop counter-clockwise, without repeated points (closer than `tol`).
fn normalised_loop(polygon: &[DVec2], tol: f64) -> Vec<DVec2> {
    let mut points: Vec<DVec2> = Vec::with_capacity(polygon.len());
    for &p in polygon {
        if points.last().is_none_or(|q: &DVec2| q.distance(p) > tol) {
            points.push(p);
        }
    }
    while points.len() > 1 && points[0].distance(*points.last().unwrap()) <= tol {
        points.pop();
    }
    if signed_area(&points) < 0.0 {
        points.reverse();
    }
    points
}

/// A counter-clockwise loop cut into convex pieces: itself when convex,
/// else triangles by ear clipping.
fn convex_pieces(points: &[DVec2], tol: f64) -> Vec<Piece> {
    let clipper = &mut Clipper::default();
    let n = points.len();
    if n < 3 {
        return Vec::new();
    }
    let turn = |a: DVec2, b: DVec2, c: DVec2| (b - a).perp_dot(c - b);
    let convex = (0..n).all(|i| {
        let (a, b, c) = (points[i], points[(i + 1) % n], points[(i + 2) % n]);
        turn(a, b, c) >= -tol * (b - a).length().most((c - b).length())
    });
    if convex {
        return vec![Piece::new(points.to_vec(), vec![true; n], tol, clipper)];
    }
    let mut ring: Vec<usize> = (0..n).collect();
    let mut triangles: Vec<[DVec2; 3]> = Vec::new();
    let mut guard = 0;
    while ring.len() > 3 && guard < 4 * n * n {
        guard += 1;
        let m = ring.len();
        let mut clipped = false;
        for k in 0..m {
            let (ia, ib, ic) = (ring[(k + m - 1) % m], ring[k], ring[(k + 1) % m]);
            let (a, b, c) = (points[ia], points[ib], points[ic]);
            let t = turn(a, b, c);
            if t <= 0.0 {
                continue;
            }
            let inside = ring.iter().any(|&j| {
                if j == ia || j == ib || j == ic {
                    return false;
                }
                let p = points[j];
                (b - a).perp_dot(p - a) >= 0.0 && (c - b).perp_dot(p - b) >= 0.0 && (a - c).perp_dot(p - c) >= 0.0
            });
            if !inside {
                triangles.push([a, b, c]);
                ring.remove(k);
                clipped = true;
                break;
            }
        }
        if !clipped {
            // Degenerate (collinear) remains: drop the flattest vertex.
            let k = (0..m)
                .min_by(|&x, &y| {
                    let t = |k: usize| turn(points[ring[(k + m - 1) % m]], points[ring[k]], points[ring[(k + 1) % m]]).abs();
                    t(x).total_cmp(&t(y))
                })
                .unwrap_or(0);
            ring.remove(k);
        }
    }
    if ring.len() == 3 {
        triangles.push([points[ring[0]], points[ring[1]], points[ring[2]]]);
    }
    let on_border = |p: DVec2, q: DVec2| {
        let middle = 0.5 * (p + q);
        (0..n).any(|i| distance_to_segment(middle, points[i], points[(i + 1) % n]) <= tol)
    };
    triangles
        .into_iter()
        .filter(|t| signed_area(t) > tol * tol)
        .map(|t| Piece::new(t.to_vec(), (0..3).map(|i| on_border(t[i], t[(i + 1) % 3])).collect(), tol, clipper))
        .collect()
}

/// The part of convex `polygon` where `(b − a) × (x − a) ≥ offset · |b − a|`:
/// left of the directed line a → b, moved `offset` to its left.
fn clip_half_plane(polygon: &[DVec2], a: DVec2, b: DVec2, offset: f64, out: &mut Vec<DVec2>) {
    out.clear();
    let direction = b - a;
    let length = direction.length();
    if length == 0.0 {
        out.extend_from_slice(polygon);
        return;
    }
    let n = polygon.len();
    let side = |x: DVec2| direction.perp_dot(x - a) / length - offset;
    for i in 0..n {
        let (p, q) = (polygon[i], polygon[(i + 1) % n]);
        let (sp, sq) = (side(p), side(q));
        if sp >= 0.0 {
            out.push(p);
        }
        if (sp >= 0.0) != (sq >= 0.0) {
            out.push(p + (q - p) * (sp / (sp - sq)));
        }
    }
}

/// How far a piece's half-plane is moved inwards: a border by the
/// tolerance; a cut outwards by a thousandth of it, so that a segment or
/// region lying on the cut is found in one of its two pieces despite
/// rounding, while a thin piece's cut, widened, does not reach past the
/// face's border by anything near the tolerance.
fn piece_offset(border: bool, tol: f64) -> f64 {
    if border {
        tol
    } else {
        -1e-3 * tol
    }
}

/// Scratch polygons for clipping, reused across tests (no allocation per pair).
#[derive(Default)]
struct Clipper {
    a: Vec<DVec2>,
    b: Vec<DVec2>,
}

impl Clipper {
    /// Clips `self.a` by every half-plane of `piece`: borders moved inwards by
    /// `tol`, cuts outwards. False as soon as nothing is left.
    fn clip_by(&mut self, piece: &Piece, tol: f64) -> bool {
        let n = piece.points.len();
        for i in 0..n {
            let offset = piece_offset(piece.border[i], tol);
            clip_half_plane(&self.a, piece.points[i], piece.points[(i + 1) % n], offset, &mut self.b);
            std::mem::swap(&mut self.a, &mut self.b);
            if self.a.len() < 3 {
                return false;
            }
        }
        true
    }

    /// Starts from `piece`'s box, grown past its (slightly widened) cuts.
    fn start(&mut self, piece: &Piece, tol: f64) {
        let (lo, hi) = bounds(&piece.points);
        let (lo, hi) = (lo - 2.0 * tol, hi + 2.0 * tol);
        self.a.clear();
        self.a.extend_from_slice(&[lo, DVec2::new(hi.x, lo.y), hi, DVec2::new(lo.x, hi.y)]);
    }

    fn has_area(&self, tol: f64) -> bool {
        self.a.len() >= 3 && signed_area(&self.a) > tol * tol
    }

    /// Whether the eroded pieces `p` and `q` have a common region (left in
    /// `self.a`): `p`'s eroded polygon clipped by `q`'s half-planes. The
    /// same polygon as clipping `p`'s box by both pieces' half-planes.
    fn meet(&mut self, p: &Piece, q: &Piece, tol: f64) -> bool {
        let ((plo, phi), (qlo, qhi)) = (p.eroded_box, q.eroded_box);
        if p.eroded.is_empty() || q.eroded.is_empty() || plo.x > qhi.x || qlo.x > phi.x || plo.y > qhi.y || qlo.y > phi.y {
            return false;
        }
        self.a.clear();
        self.a.extend_from_slice(&p.eroded);
        self.clip_by(q, tol) && self.has_area(tol)
    }
}

fn bounds(points: &[DVec2]) -> (DVec2, DVec2) {
    points.iter().fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), &p| (lo.least(p), hi.most(p)))
}

/// The common regions of two faces, eroded by the tolerance: one convex
/// polygon per pair of their pieces that overlap. Empty when the faces
/// meet only along a border (or not at all).
fn common_regions(pf: &[Piece], pg: &[Piece], tol: f64, clipper: &mut Clipper) -> Vec<Vec<DVec2>> {
    let mut regions = Vec::new();
    for p in pf {
        for q in pg {
            if clipper.meet(p, q, tol) {
                regions.push(clipper.a.clone());
            }
        }
    }
    regions
}

/// Whether [`common_regions`] has any: stops at the first.
fn have_common_region(pf: &[Piece], pg: &[Piece], tol: f64, clipper: &mut Clipper) -> bool {
    pf.iter().any(|p| pg.iter().any(|q| clipper.meet(p, q, tol)))
}

/// Does one of `regions` (eroded common regions, with their boxes) reach
/// into the eroded face `pieces` (its box `face_box`)?
fn regions_meet(
    regions: &[Vec<DVec2>],
    region_boxes: &[(DVec2, DVec2)],
    face_box: (DVec2, DVec2),
    pieces: &[Piece],
    tol: f64,
    clipper: &mut Clipper,
) -> bool {
    regions.iter().zip(region_boxes).any(|(region, &(lo, hi))| {
        let apart = lo.x >= face_box.1.x || face_box.0.x >= hi.x || lo.y >= face_box.1.y || face_box.0.y >= hi.y;
        !apart
            && pieces.iter().any(|piece| {
                clipper.a.clear();
                clipper.a.extend_from_slice(region);
                clipper.clip_by(piece, tol) && clipper.has_area(tol)
            })
    })
}

/// Does the segment a–b run through the interior of the face (for more than
/// `tol`, at more than `tol` from its border)?
fn crosses_interior(a: DVec2, b: DVec2, pieces: &[Piece], tol: f64) -> bool {
    let length = a.distance(b);
    pieces.iter().any(|piece| {
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        let n = piece.points.len();
        for i in 0..n {
            let (p, q) = (piece.points[i], piece.points[(i + 1) % n]);
            let direction = q - p;
            let l = direction.length();
            if l == 0.0 {
                continue;
            }
            let offset = piece_offset(piece.border[i], tol);
            let (sa, sb) = (direction.perp_dot(a - p) / l - offset, direction.perp_dot(b - p) / l - offset);
            if sa < 0.0 && sb < 0.0 {
                return false;
            }
            if sa < 0.0 {
                t0 = t0.most(sa / (sa - sb));
            } else if sb < 0.0 {
                t1 = t1.least(sa / (sa - sb));
            }
        }
        (t1 - t0) * length > tol
    })
}

/// Do segments a–b and c–d lie on one line and share more than a point?
fn collinear_overlap(a: DVec2, b: DVec2, c: DVec2, d: DVec2, tol: f64) -> bool {
    let direction = b - a;
    let length = direction.length();
    if length <= tol || c.distance(d) <= tol {
        return false;
    }
    let off_line = |p: DVec2| (direction.perp_dot(p - a) / length).abs() > tol;
    if off_line(c) || off_line(d) {
        return false;
    }
    let along = |p: DVec2| direction.dot(p - a) / length;
    let (lo, hi) = (along(c).least(along(d)), along(c).most(along(d)));
    hi.least(length) - lo.most(0.0) > tol
}

/// Which side of the directed line a → b face `loop_` (counter-clockwise)
/// lies on near its edge along that segment: +1 left, −1 right.
fn side_of_hinge(loop_: &[DVec2], a: DVec2, b: DVec2, tol: f64) -> i8 {
    let n = loop_.len();
    let direction = b - a;
    for i in 0..n {
        let (p, q) = (loop_[i], loop_[(i + 1) % n]);
        if collinear_overlap(a, b, p, q, tol) {
            // The face lies left of its own counter-clockwise edge p → q.
            return if (q - p).dot(direction) > 0.0 { 1 } else { -1 };
        }
    }
    let centroid = loop_.iter().sum::<DVec2>() / n.max(1) as f64;
    if direction.perp_dot(centroid - a) >= 0.0 {
        1
    } else {
        -1
    }
}

// ------------------------------------------------------------- constraints

/// A literal: variable `lit >> 1`, negated when `lit & 1`. Variable v is true
/// when its pair's lower-numbered face is above the other.
type Lit = u32;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
enum Kind {
    /// Two literals equal (taco-tortilla, tortilla-tortilla).
    Equal = 0,
    /// r(a,b), r(b,c), r(c,a) not all equal: no cycle (transitivity).
    NotCyclic = 1,
    /// r(A,B), r(C,D), r(C,B), r(A,D), r(A,C), r(B,D): the heights of A, B,
    /// C, D are a linear order in which {A,B} and {C,D} do not interleave.
    TacoTaco = 2,
}

impl Kind {
    fn arity(self) -> usize {
        match self {
            Kind::Equal => 2,
            Kind::NotCyclic => 3,
            Kind::TacoTaco => 6,
        }
    }
}

#[derive(Clone, Copy, Debug)]
struct Constraint {
    kind: Kind,
    lits: [Lit; 6],
}

/// What a constraint says of a partial assignment of its literals.
#[derive(Clone, Copy, Debug, Default)]
struct Entry {
    /// No completion is valid.
    conflict: bool,
    /// Every completion is valid (the constraint no longer binds anything).
    satisfied: bool,
    /// Literals not yet assigned that every valid completion gives one value.
    forced_mask: u8,
    forced_values: u8,
}

/// One table per kind, indexed by `known_mask | known_values << arity`.
struct Tables {
    entries: [Vec<Entry>; 3],
}

fn tables() -> &'static Tables {
    static TABLES: OnceLock<Tables> = OnceLock::new();
    TABLES.get_or_init(|| {
        let equal: Vec<bool> = (0..4u32).map(|x| x == 0 || x == 3).collect();
        let not_cyclic: Vec<bool> = (0..8u32).map(|x| x != 0 && x != 7).collect();
        // Taco-taco: every linear order of A, B, C, D (0..4) with the two
        // tacos not interleaved, as literal bits.
        let pairs = [(0, 1), (2, 3), (2, 1), (0, 3), (0, 2), (1, 3)];
        let mut taco_taco = vec![false; 64];
        for order in permutations4() {
            // order[k] = height of face k.
            let between = |x: usize, lo: usize, hi: usize| {
                let (lo, hi) = (order[lo].min(order[hi]), order[lo].max(order[hi]));
                order[x] > lo && order[x] < hi
            };
            if between(2, 0, 1) != between(3, 0, 1) {
                continue;
            }
            let bits = pairs
                .iter()
                .enumerate()
                .fold(0usize, |bits, (i, &(x, y))| bits | (usize::from(order[x] > order[y]) << i));
            taco_taco[bits] = true;
        }
        Tables { entries: [build_table(&equal), build_table(&not_cyclic), build_table(&taco_taco)] }
    })
}

fn permutations4() -> Vec<[usize; 4]> {
    let mut out = Vec::new();
    for a in 0..4 {
        for b in 0..4 {
            for c in 0..4 {
                for d in 0..4 {
                    let p = [a, b, c, d];
                    if (0..4).all(|i| (0..4).all(|j| i == j || p[i] != p[j])) {
                        out.push(p);
                    }
                }
            }
        }
    }
    out
}

fn build_table(valid: &[bool]) -> Vec<Entry> {
    let full = valid.len();
    let arity = full.trailing_zeros() as usize;
    let mut entries = vec![Entry::default(); full * full];
    for mask in 0..full {
        for values in 0..full {
            if values & !mask != 0 {
                continue;
            }
            let compatible: Vec<usize> = (0..full).filter(|&x| x & mask == values).collect();
            let good: Vec<usize> = compatible.iter().copied().filter(|&x| valid[x]).collect();
            let mut entry = Entry { conflict: good.is_empty(), satisfied: good.len() == compatible.len(), ..Entry::default() };
            if !good.is_empty() {
                for bit in 0..arity {
                    if mask & (1 << bit) != 0 {
                        continue;
                    }
                    let ones = good.iter().filter(|&&x| x & (1 << bit) != 0).count();
                    if ones == 0 || ones == good.len() {
                        entry.forced_mask |= 1 << bit;
                        if ones > 0 {
                            entry.forced_values |= 1 << bit;
                        }
                    }
                }
            }
            entries[mask | values << arity] = entry;
        }
    }
    entries
}

// ------------------------------------------------------------------ problem

/// A flat state's variables and constraints, built once; solve or count it
/// as often as needed (with different known pairs).
pub struct LayerProblem {
    /// The variables: pairs of overlapping faces, smaller first, sorted.
    pub pairs: Vec<(u32, u32)>,
    /// Per face, (other face, variable) for each face it overlaps, sorted.
    neighbours: Vec<Vec<(u32, u32)>>,
    constraints: Vec<Constraint>,
    /// Constraints on each variable: `watch[watch_start[v]..watch_start[v + 1]]`.
    watch_start: Vec<u32>,
    watch: Vec<u32>,
    /// Literals the hinges' senses make true.
    forced: Vec<Lit>,
    pub stats: LayerStats,
    max_guesses: u64,
    /// Past [`LayerDef::max_pairs`]: the candidates counted when the build
    /// stopped, and the budget. Every solve then fails with `TooLarge`.
    too_large: Option<(usize, usize)>,
}

/// What one [`LayerProblem::new_cached`] learnt of its faces' geometry, for
/// the next: whether two faces overlap, and whether three share a region,
/// each keyed by the faces' polygons (as the solver sees them, snapped), so
/// that after a fold only the pairs and triples with a face that moved are
/// worked out again. A memo of pure functions of the polygons (and the
/// tolerance): its answers are the ones the work would give. It keeps only
/// what the latest state used.
#[derive(Clone, Default)]
pub struct LayerCache {
    tol: f64,
    overlaps: MixMap<(u64, u64), bool>,
    /// Per pair of faces, every third face checked against their common
    /// regions and whether it meets them, sorted by the third's key.
    meets: MixMap<(u64, u64), Vec<(u64, bool)>>,
    /// The order of the last flat paper solved ([`solved_layers_cached`]),
    /// per pair of faces by their identities ([`face_identities`]: the
    /// piece of paper, where it lies, which way up; the smaller first):
    /// whether the first is above. A pair of faces neither of which has
    /// moved since keeps it: paper that does not move does not pass through
    /// itself.
    order: MixMap<(u64, u64), bool>,
    /// Faces made or moved since that solve, by identity: what they were
    /// at the solve ([`Was`]). A crease cuts a face in two, and each half
    /// keeps the place of the face in the order; a flap turned rigidly
    /// keeps its own order, reversed when it turned over.
    was: MixMap<u64, Was>,
    /// Rigid turns noted since the cache was made ([`LayerCache::note_turn`]):
    /// each names the group of faces it moved.
    turns: u64,
    /// Whether two faces overlap, per candidate pair of the latest build, by
    /// the faces' identities (smaller first) — with [`Was`], the memo of a
    /// flap that turned rigidly: two faces moved by one isometry overlap as
    /// they did.
    overlaps_by_identity: MixMap<(u64, u64), bool>,
    /// Look-ups answered from the memo and worked out, in the latest build.
    pub hits: u64,
    pub misses: u64,
    /// In the latest [`solved_layers_cached`]: pairs whose order was carried
    /// over from the paper solved before (neither face moved), and pairs
    /// decided anew (a face moved, or was made by a crease).
    pub carried: usize,
    pub decided: usize,
}

impl std::fmt::Debug for LayerCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LayerCache")
            .field("overlaps", &self.overlaps.len())
            .field("meets", &self.meets.len())
            .field("order", &self.order.len())
            .field("was", &self.was.len())
            .field("hits", &self.hits)
            .field("misses", &self.misses)
            .field("carried", &self.carried)
            .field("decided", &self.decided)
            .finish()
    }
}

/// What a face was at the last solve ([`LayerCache`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Was {
    /// Its identity then, or that of the face it was cut from.
    id: u64,
    /// Which rigid motion since moved it: 0 none, else a mix of the turns
    /// (two faces of one group moved together).
    group: u64,
    /// Whether that motion turned it over.
    flipped: bool,
    /// The same polygon as then (not a half cut from it).
    whole: bool,
}

impl Was {
    fn unchanged(id: u64) -> Self {
        Was { id, group: 0, flipped: false, whole: true }
    }
}

/// Per face, what the memo by identity knows it as: its identity now and
/// what it was ([`LayerProblem::build`]).
struct Identities<'a> {
    now: &'a [u64],
    was: &'a [Was],
}

/// Common regions of two faces, with their boxes.
type Regions = (Vec<Vec<DVec2>>, Vec<(DVec2, DVec2)>);

/// The memo's maps: keys that are already hashes, in `crate::fast_hash`'s map.
type MixMap<K, V> = crate::fast_hash::FastMap<K, V>;

/// A face's key in the memo: a hash of its loop's coordinates, bit for bit.
fn loop_key(points: &[DVec2]) -> u64 {
    use crate::fast_hash::hash_in;
    points.iter().fold(points.len() as u64, |h, p| hash_in(hash_in(h, p.x.to_bits()), p.y.to_bits()))
}

impl LayerProblem {
    pub fn new(state: &FlatState, def: &LayerDef) -> Self {
        Self::build(state, def, None, true, None)
    }

    /// [`LayerProblem::new`], reusing what `cache` learnt of the faces that
    /// have not moved since it was last used, and leaving in it what this
    /// state's faces teach.
    pub fn new_cached(state: &FlatState, def: &LayerDef, cache: &mut LayerCache) -> Self {
        Self::build(state, def, Some(cache), true, None)
    }

    /// [`LayerProblem::new_cached`] without the transitivity constraints
    /// (one per three faces with a common region: cubic in a stack's depth):
    /// enough to check an order read from heights, which no three faces can
    /// contradict. What the memo knew of three faces is kept for the next.
    fn new_without_transitivity(state: &FlatState, def: &LayerDef, cache: &mut LayerCache, identities: &Identities) -> Self {
        Self::build(state, def, Some(cache), false, Some(identities))
    }

    /// The whole problem, its overlaps memoised by the faces' identities.
    fn new_with_identities(state: &FlatState, def: &LayerDef, cache: &mut LayerCache, identities: &Identities) -> Self {
        Self::build(state, def, Some(cache), true, Some(identities))
    }

    /// With `identities`, whether two faces overlap is memoised by them (a
    /// pair of faces that did not move, or moved together, overlaps as it
    /// did), else by their polygons.
    fn build(
        state: &FlatState,
        def: &LayerDef,
        mut cache: Option<&mut LayerCache>,
        transitivity: bool,
        identities: Option<&Identities>,
    ) -> Self {
        let face_count = state.polygons.len();
        let (lo, hi) = state
            .polygons
            .iter()
            .flatten()
            .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), &p| (lo.least(p), hi.most(p)));
        let size = def.scale.unwrap_or((hi - lo).max_element());
        let tol = def.tolerance * if size.is_finite() && size > 0.0 { size } else { 1.0 };

        // Stage 0: points closer than the tolerance made one (faces' corners
        // and hinges' ends alike), so that every test below sees one point
        // where the state's noise left several (Tsuru's creases end on a grid,
        // and a vertex shared by several layers lies a little apart in each).
        let snapped = snap_points(state, tol);
        let state = &snapped;

        // Stage 1: faces as counter-clockwise loops cut into convex pieces.
        let loops: Vec<Vec<DVec2>> = state.polygons.iter().map(|p| normalised_loop(p, tol)).collect();
        let pieces: Vec<Vec<Piece>> = loops.iter().map(|l| convex_pieces(l, tol)).collect();
        let boxes: Vec<(DVec2, DVec2)> = loops.iter().map(|l| bounds(l)).collect();
        // The memo's keys, and what this state learns (only with a cache).
        let keys: Vec<u64> = loops.iter().map(|l| loop_key(l)).collect();
        if let Some(cache) = cache.as_deref_mut() {
            if cache.tol != tol {
                *cache = LayerCache { tol, ..LayerCache::default() };
            }
        }
        let mut learnt = LayerCache { tol, ..LayerCache::default() };
        if let Some(cache) = cache.as_deref() {
            learnt.overlaps.reserve(cache.overlaps.len());
            learnt.meets.reserve(cache.meets.len());
            learnt.overlaps_by_identity.reserve(cache.overlaps_by_identity.len());
        }
        let ordered = |a: u64, b: u64| if a <= b { (a, b) } else { (b, a) };
        // The two faces in the order their geometry is worked in: by key, so
        // that the answer is the same whichever way round they come (and
        // with a cache or without).
        let canonical = |f: usize, g: usize| if (keys[f], f) <= (keys[g], g) { (f, g) } else { (g, f) };

        // Stage 2: overlapping pairs, by a sweep over the boxes' low x — of
        // shapes: faces lying exactly over one another (one loop: the layers
        // of a flap folded together) are one shape, tested once for all of
        // its faces, and every pair of its faces overlaps as the shape does
        // with itself.
        let mut clipper = Clipper::default();
        let mut shape_members: Vec<Vec<usize>> = Vec::new();
        {
            let mut shapes_of_key: MixMap<u64, Vec<u32>> = MixMap::default();
            for f in (0..face_count).filter(|&f| !pieces[f].is_empty()) {
                let shapes = shapes_of_key.entry(keys[f]).or_default();
                // One key is one loop but for a collision of the hash: compared.
                match shapes.iter().find(|&&s| loops[shape_members[s as usize][0]] == loops[f]) {
                    Some(&s) => shape_members[s as usize].push(f),
                    None => {
                        shapes.push(shape_members.len() as u32);
                        shape_members.push(vec![f]);
                    }
                }
            }
        }
        let mut by_low_x: Vec<usize> = (0..shape_members.len()).collect();
        let first = |s: usize| shape_members[s][0];
        by_low_x.sort_unstable_by(|&a, &b| boxes[first(a)].0.x.total_cmp(&boxes[first(b)].0.x).then(first(a).cmp(&first(b))));
        let mut pairs: Vec<(u32, u32)> = Vec::new();
        let budget = def.max_pairs.unwrap_or(usize::MAX);
        let mut candidates = 0usize;
        // Whether faces f and g (of two shapes, or two of one shape) overlap:
        // from the memo when it knows, else from their pieces.
        let mut overlap_of = |f: usize, g: usize, learnt: &mut LayerCache, clipper: &mut Clipper| -> bool {
            let (a, b) = canonical(f, g);
            match (cache.as_deref_mut(), identities) {
                (None, _) => have_common_region(&pieces[a], &pieces[b], tol, clipper),
                (Some(cache), Some(Identities { now, was })) => {
                    let (wa, wb) = (was[a], was[b]);
                    // Two faces as they were (not moved, or moved together) overlap as they did;
                    // pieces cut from faces that did not overlap do not either (a piece lies within
                    // its face), nor do two pieces of one face (side by side).
                    let known = if wa.group != wb.group {
                        None
                    } else if wa.whole && wb.whole {
                        cache.overlaps_by_identity.get(&ordered(wa.id, wb.id)).copied()
                    } else if wa.id == wb.id {
                        Some(false)
                    } else {
                        cache.overlaps_by_identity.get(&ordered(wa.id, wb.id)).copied().filter(|&overlap| !overlap)
                    };
                    let overlap = match known {
                        Some(known) => {
                            learnt.hits += 1;
                            known
                        }
                        None => {
                            learnt.misses += 1;
                            have_common_region(&pieces[a], &pieces[b], tol, clipper)
                        }
                    };
                    learnt.overlaps_by_identity.insert(ordered(now[a], now[b]), overlap);
                    overlap
                }
                (Some(cache), None) => {
                    let key = (keys[a], keys[b]);
                    let overlap = match cache.overlaps.get(&key) {
                        Some(&known) => {
                            learnt.hits += 1;
                            known
                        }
                        None => {
                            learnt.misses += 1;
                            have_common_region(&pieces[a], &pieces[b], tol, clipper)
                        }
                    };
                    learnt.overlaps.insert(key, overlap);
                    overlap
                }
            }
        };
        for (k, &s) in by_low_x.iter().enumerate() {
            let members = &shape_members[s];
            let (flo, fhi) = boxes[members[0]];
            // The shape's own faces (over one another, when its box is wider than the tolerance), then the
            // shapes after it whose boxes meet its box.
            let own = members.len() > 1 && flo.x < fhi.x - tol && flo.y < fhi.y - tol;
            let after = by_low_x[k + 1..].iter().take_while(|&&t| boxes[first(t)].0.x < fhi.x - tol);
            for t in own.then_some(s).into_iter().chain(after.copied()) {
                let (glo, ghi) = boxes[first(t)];
                if t != s && (glo.y >= fhi.y - tol || flo.y >= ghi.y - tol) {
                    continue;
                }
                let others = &shape_members[t];
                candidates += if t == s { members.len() * (members.len() - 1) / 2 } else { members.len() * others.len() };
                if candidates > budget {
                    // Too large to work out: nothing learnt, the memo left as it was.
                    return LayerProblem {
                        pairs: Vec::new(),
                        neighbours: Vec::new(),
                        constraints: Vec::new(),
                        watch_start: vec![0],
                        watch: Vec::new(),
                        forced: Vec::new(),
                        stats: LayerStats { faces: face_count, ..LayerStats::default() },
                        max_guesses: def.max_guesses,
                        too_large: Some((candidates, budget)),
                    };
                }
                let overlap = overlap_of(members[0], others[if t == s { 1 } else { 0 }], &mut learnt, &mut clipper);
                if overlap {
                    for (i, &f) in members.iter().enumerate() {
                        let from = if t == s { i + 1 } else { 0 };
                        for &g in &others[from..] {
                            pairs.push((f.min(g) as u32, f.max(g) as u32));
                        }
                    }
                }
            }
        }
        pairs.sort_unstable();
        let mut neighbours: Vec<Vec<(u32, u32)>> = vec![Vec::new(); face_count];
        for (v, &(f, g)) in pairs.iter().enumerate() {
            neighbours[f as usize].push((g, v as u32));
            neighbours[g as usize].push((f, v as u32));
        }
        for list in &mut neighbours {
            list.sort_unstable();
        }
        let var_of = |f: usize, g: usize| -> Option<u32> {
            let list = &neighbours[f];
            list.binary_search_by_key(&(g as u32), |&(h, _)| h).ok().map(|k| list[k].1)
        };
        // The literal "x above y".
        let above = |x: usize, y: usize| -> Option<Lit> { var_of(x, y).map(|v| v << 1 | u32::from(x > y)) };

        let mut stats = LayerStats { faces: face_count, variables: pairs.len(), ..LayerStats::default() };
        let mut constraints: Vec<Constraint> = Vec::new();
        let mut push = |kind: Kind, lits: &[Option<Lit>]| -> bool {
            let mut array = [0; 6];
            for (slot, lit) in array.iter_mut().zip(lits) {
                let Some(lit) = *lit else { return false };
                *slot = lit;
            }
            // A variable twice would tie a pair to itself: not a constraint of a real state.
            let n = lits.len();
            if (0..n).any(|i| (0..i).any(|j| array[i] >> 1 == array[j] >> 1)) {
                return false;
            }
            constraints.push(Constraint { kind, lits: array });
            true
        };
        let valid = |f: usize| f < face_count && !pieces[f].is_empty();

        // Stage 3: hinges. Each face's side of its hinge's line decides taco
        // (both on one side) or tortilla.
        let hinges: Vec<(usize, &Hinge)> =
            state.hinges.iter().enumerate().filter(|(_, h)| valid(h.f) && valid(h.g) && h.f != h.g).collect();
        let sides: Vec<(i8, i8)> = hinges
            .iter()
            .map(|(_, h)| (side_of_hinge(&loops[h.f], h.a, h.b, tol), side_of_hinge(&loops[h.g], h.a, h.b, tol)))
            .collect();
        let mut face_hinges: Vec<Vec<u32>> = vec![Vec::new(); face_count];
        for (k, (_, h)) in hinges.iter().enumerate() {
            face_hinges[h.f].push(k as u32);
            face_hinges[h.g].push(k as u32);
        }
        // The faces x that overlap both f and g, with the variables of (f, x)
        // and (g, x): a merge of the two sorted neighbour lists.
        let common_into = |f: usize, g: usize, out: &mut Vec<(u32, u32, u32)>| {
            out.clear();
            let (a, b) = (&neighbours[f], &neighbours[g]);
            let (mut i, mut j) = (0, 0);
            while i < a.len() && j < b.len() {
                match a[i].0.cmp(&b[j].0) {
                    std::cmp::Ordering::Less => i += 1,
                    std::cmp::Ordering::Greater => j += 1,
                    std::cmp::Ordering::Equal => {
                        out.push((a[i].0, a[i].1, b[j].1));
                        i += 1;
                        j += 1;
                    }
                }
            }
        };
        let common = |f: usize, g: usize| -> Vec<(u32, u32, u32)> {
            let mut out = Vec::new();
            common_into(f, g, &mut out);
            out
        };
        // The literal "x above y" of their variable v.
        let literal = |x: usize, y: usize, v: u32| -> Option<Lit> { Some(v << 1 | u32::from(x > y)) };

        // A hinge through a face's interior: that face is above both of the
        // hinge's faces or below both (taco-tortilla when the hinge is folded,
        // tortilla-tortilla when flat).
        // A segment crosses a face as it crosses the face's shape: worked out
        // once per segment (the layers of a fold share theirs) and shape.
        let mut shape_of = vec![u32::MAX; face_count];
        for (s, members) in shape_members.iter().enumerate() {
            for &f in members {
                shape_of[f] = s as u32;
            }
        }
        let mut segments: MixMap<[u64; 4], u32> = MixMap::default();
        let segment_of: Vec<u32> = hinges
            .iter()
            .map(|(_, h)| {
                let next = segments.len() as u32;
                *segments.entry([h.a.x.to_bits(), h.a.y.to_bits(), h.b.x.to_bits(), h.b.y.to_bits()]).or_insert(next)
            })
            .collect();
        // Per segment, the shapes it was tested against (few: a segment's faces' neighbours).
        let mut crossings: Vec<Vec<(u32, bool)>> = vec![Vec::new(); segments.len()];
        let mut shared: Vec<(u32, u32, u32)> = Vec::new();
        for (k, (_, h)) in hinges.iter().enumerate() {
            let taco = sides[k].0 == sides[k].1;
            common_into(h.f, h.g, &mut shared);
            for &(x, fx, gx) in &shared {
                let x = x as usize;
                let tested = &mut crossings[segment_of[k] as usize];
                let crosses = match tested.iter().find(|&&(shape, _)| shape == shape_of[x]) {
                    Some(&(_, crosses)) => crosses,
                    None => {
                        let crosses = crosses_interior(h.a, h.b, &pieces[x], tol);
                        tested.push((shape_of[x], crosses));
                        crosses
                    }
                };
                if crosses
                    && push(Kind::Equal, &[literal(h.f, x, fx), literal(h.g, x, gx)])
                {
                    if taco {
                        stats.taco_tortilla += 1;
                    } else {
                        stats.tortilla_tortilla += 1;
                    }
                }
            }
        }

        // Two hinges along one segment. Candidates: the segments (hinges of
        // the layers of one fold share theirs) whose boxes meet, by a sweep,
        // then on one line; their pairs of hinges are looked at in the order
        // the hinges of the faces that overlap the first hinge's faces list
        // them (a face on either side of the shared segment overlaps one of
        // them) — the constraints' order, which the search follows.
        let mut segment_members: Vec<Vec<u32>> = vec![Vec::new(); segments.len()];
        for (k, &segment) in segment_of.iter().enumerate() {
            segment_members[segment as usize].push(k as u32);
        }
        // Each segment's box (grown by twice the tolerance), by low x.
        let mut by_low_x: Vec<(DVec2, DVec2, usize)> = segment_members
            .iter()
            .enumerate()
            .map(|(segment, members)| {
                let h = hinges[members[0] as usize].1;
                (h.a.least(h.b) - 2.0 * tol, h.a.most(h.b) + 2.0 * tol, segment)
            })
            .collect();
        by_low_x.sort_unstable_by(|a, b| a.0.x.total_cmp(&b.0.x).then(a.2.cmp(&b.2)));
        // Where the first hinge's faces' neighbours list the second: (which face, the neighbour, its place among the neighbour's hinges).
        let rank = |k1: usize, k2: usize| -> Option<u64> {
            let (h1, h2) = (hinges[k1].1, hinges[k2].1);
            let mut best: Option<u64> = None;
            for (which, face) in [h1.f, h1.g].into_iter().enumerate() {
                for x in [h2.f, h2.g] {
                    if x != face && var_of(face, x).is_some() {
                        let place = face_hinges[x].binary_search(&(k2 as u32)).expect("a hinge of its face") as u64;
                        let key = (which as u64) << 62 | (x as u64) << 31 | place;
                        best = Some(best.map_or(key, |b| b.min(key)));
                    }
                }
            }
            best
        };
        let mut along: Vec<(u32, u64, u32)> = Vec::new();
        let pair_up = |one: usize, other: usize, along: &mut Vec<(u32, u64, u32)>| {
            let (r1, r2) = (hinges[segment_members[one][0] as usize].1, hinges[segment_members[other][0] as usize].1);
            let forwards = collinear_overlap(r1.a, r1.b, r2.a, r2.b, tol);
            let backwards = if one == other { forwards } else { collinear_overlap(r2.a, r2.b, r1.a, r1.b, tol) };
            if !forwards && !backwards {
                return;
            }
            for &k1 in &segment_members[one] {
                for &k2 in &segment_members[other] {
                    if one == other && k2 <= k1 {
                        continue;
                    }
                    // On one line as the first hinge's line has it (its segment is its segment's, bit for bit),
                    // and four faces: a hinge sharing a face with the other is no pair.
                    let (k1, k2, on_line) = if k1 < k2 { (k1, k2, forwards) } else { (k2, k1, backwards) };
                    let (h1, h2) = (hinges[k1 as usize].1, hinges[k2 as usize].1);
                    let faces = [h1.f, h1.g, h2.f, h2.g];
                    if !on_line || (0..4).any(|i| (0..i).any(|j| faces[i] == faces[j])) {
                        continue;
                    }
                    if let Some(rank) = rank(k1 as usize, k2 as usize) {
                        along.push((k1, rank, k2));
                    }
                }
            }
        };
        for (i, &(lo, hi, one)) in by_low_x.iter().enumerate() {
            if segment_members[one].len() > 1 {
                pair_up(one, one, &mut along);
            }
            for &(olo, ohi, other) in &by_low_x[i + 1..] {
                if olo.x > hi.x {
                    break;
                }
                if olo.y <= hi.y && lo.y <= ohi.y {
                    pair_up(one, other, &mut along);
                }
            }
        }
        along.sort_unstable();
        for &(k1, _, k2) in &along {
            let (k1, k2) = (k1 as usize, k2 as usize);
            let h1 = hinges[k1].1;
            let h2 = hinges[k2].1;
            // Sides of h2's faces in h1's direction.
            let turn: i8 = if (h2.b - h2.a).dot(h1.b - h1.a) > 0.0 { 1 } else { -1 };
            let (s1, s2) = sides[k1];
            let (s3, s4) = (sides[k2].0 * turn, sides[k2].1 * turn);
            let (taco1, taco2) = (s1 == s2, s3 == s4);
            let (a, b, c, d) = (h1.f, h1.g, h2.f, h2.g);
            match (taco1, taco2) {
                (true, true) => {
                    if s1 == s3
                        && push(
                            Kind::TacoTaco,
                            &[above(a, b), above(c, d), above(c, b), above(a, d), above(a, c), above(b, d)],
                        )
                    {
                        stats.taco_taco += 1;
                    }
                }
                (true, false) => {
                    let x = if s3 == s1 { c } else { d };
                    if push(Kind::Equal, &[above(a, x), above(b, x)]) {
                        stats.taco_tortilla += 1;
                    }
                }
                (false, true) => {
                    let x = if s1 == s3 { a } else { b };
                    if push(Kind::Equal, &[above(c, x), above(d, x)]) {
                        stats.taco_tortilla += 1;
                    }
                }
                (false, false) => {
                    let (with_a, with_b) = if s3 == s1 { (c, d) } else { (d, c) };
                    if push(Kind::Equal, &[above(a, with_a), above(b, with_b)]) {
                        stats.tortilla_tortilla += 1;
                    }
                }
            }
        }

        // Transitivity: triples f < g < x with a common region.
        if let Some(cache) = cache.as_deref_mut() {
            if !transitivity {
                learnt.meets = std::mem::take(&mut cache.meets);
            }
            // The memo not consulted is kept for the next build that does.
            if identities.is_some() {
                learnt.overlaps = std::mem::take(&mut cache.overlaps);
            } else {
                learnt.overlaps_by_identity = std::mem::take(&mut cache.overlaps_by_identity);
            }
            learnt.was = std::mem::take(&mut cache.was);
            learnt.turns = cache.turns;
        }
        for (fg, &(f, g)) in pairs.iter().enumerate().filter(|_| transitivity) {
            let (f, g) = (f as usize, g as usize);
            let third: Vec<(u32, u32, u32)> = common(f, g).into_iter().filter(|&(x, _, _)| x as usize > g).collect();
            if third.is_empty() {
                continue;
            }
            let (a, b) = canonical(f, g);
            // Worked out when a triple needs them (not when the memo knows every one).
            let mut regions: Option<Regions> = None;
            let known: Option<&Vec<(u64, bool)>> = cache.as_deref().and_then(|c| c.meets.get(&(keys[a], keys[b])));
            let mut checked: Vec<(u64, bool)> = Vec::new();
            for (x, fx, gx) in third {
                let x = x as usize;
                let remembered = known.and_then(|list| list.binary_search_by_key(&keys[x], |&(k, _)| k).ok().map(|i| list[i].1));
                let meets = match remembered {
                    Some(meets) => meets,
                    None => {
                        let (regions, region_boxes) = regions.get_or_insert_with(|| {
                            let regions = common_regions(&pieces[a], &pieces[b], tol, &mut clipper);
                            let region_boxes = regions.iter().map(|r| bounds(r)).collect();
                            (regions, region_boxes)
                        });
                        regions_meet(regions, region_boxes, boxes[x], &pieces[x], tol, &mut clipper)
                    }
                };
                if cache.is_some() {
                    checked.push((keys[x], meets));
                    if remembered.is_some() {
                        learnt.hits += 1;
                    } else {
                        learnt.misses += 1;
                    }
                }
                if meets && push(Kind::NotCyclic, &[literal(f, g, fg as u32), literal(g, x, gx), literal(x, f, fx)]) {
                    stats.transitivity += 1;
                }
            }
            if cache.is_some() {
                // Faces with one polygon share a key (and every answer): their
                // lists are merged.
                let list = learnt.meets.entry((keys[a], keys[b])).or_default();
                list.extend(checked);
                list.sort_unstable_by_key(|&(k, _)| k);
                list.dedup_by_key(|&mut (k, _)| k);
            }
        }

        // Forced values: a folded hinge with a sense. Valley: the faces'
        // fronts together, so g is above f when f's front faces +z.
        let mut forced = Vec::new();
        for (_, h) in &hinges {
            if h.folded && h.sense != 0 {
                let g_above = (h.sense > 0) != state.flipped[h.f];
                let lit = if g_above { above(h.g, h.f) } else { above(h.f, h.g) };
                forced.extend(lit);
            }
        }

        // Watch lists, compressed.
        let mut watch_start = vec![0u32; pairs.len() + 1];
        for c in &constraints {
            for &lit in &c.lits[..c.kind.arity()] {
                watch_start[(lit >> 1) as usize + 1] += 1;
            }
        }
        for v in 0..pairs.len() {
            watch_start[v + 1] += watch_start[v];
        }
        let mut fill = watch_start.clone();
        let mut watch = vec![0u32; watch_start[pairs.len()] as usize];
        for (k, c) in constraints.iter().enumerate() {
            for &lit in &c.lits[..c.kind.arity()] {
                let v = (lit >> 1) as usize;
                watch[fill[v] as usize] = k as u32;
                fill[v] += 1;
            }
        }

        if let Some(cache) = cache {
            *cache = learnt;
        }
        LayerProblem { pairs, neighbours, constraints, watch_start, watch, forced, stats, max_guesses: def.max_guesses, too_large: None }
    }

    /// The variable of faces f and g, if they overlap.
    pub fn variable(&self, f: usize, g: usize) -> Option<usize> {
        let list = self.neighbours.get(f)?;
        list.binary_search_by_key(&(g as u32), |&(h, _)| h).ok().map(|k| list[k].1 as usize)
    }

    /// An order in which every known (upper, lower) pair holds.
    pub fn solve(&mut self, known: &[(usize, usize)]) -> Result<LayerOrder, LayerError> {
        if let Some((pairs, budget)) = self.too_large {
            return Err(LayerError::TooLarge { pairs, budget });
        }
        let mut search = Search::new(self);
        search.start(known)?;
        let components = search.components();
        for component in &components {
            if search.explore(component, 1, false)? == 0 {
                return Err(search.no_order(component[0]));
            }
        }
        let mut above: Vec<(usize, usize)> = self
            .pairs
            .iter()
            .zip(&search.value)
            .map(|(&(f, g), &value)| if value == TRUE { (f as usize, g as usize) } else { (g as usize, f as usize) })
            .collect();
        // Already sorted by pair (pairs are), kept so for `upper_of`.
        above.shrink_to_fit();
        self.stats.components = components.len() + 1;
        Ok(LayerOrder { above })
    }

    /// The number of valid orders of each independent component, each counted
    /// up to `limit` (Flat-Folder's `component_assignments`, without its
    /// leading 1 for the forced part). Their product is the number of
    /// orders; an empty list means exactly one (everything forced), a 0 in
    /// it none.
    pub fn component_counts(&mut self, limit: u64) -> Result<Vec<u64>, LayerError> {
        if let Some((pairs, budget)) = self.too_large {
            return Err(LayerError::TooLarge { pairs, budget });
        }
        let mut search = Search::new(self);
        match search.start(&[]) {
            Ok(()) => {}
            Err(LayerError::NoOrder { .. }) => return Ok(vec![0]),
            Err(e) => return Err(e),
        }
        let components = search.components();
        let mut counts = Vec::with_capacity(components.len());
        for component in &components {
            let count = search.explore(component, limit.max(1), true)?;
            counts.push(count);
            if count == 0 {
                break;
            }
        }
        self.stats.components = components.len() + 1;
        Ok(counts)
    }
}

// ------------------------------------------------------------------- search

const UNKNOWN: u8 = 0;
const TRUE: u8 = 1;
const FALSE: u8 = 2;

/// Assignment with a trail: unit propagation, undo, and a backtracking
/// enumeration of one component at a time.
struct Search<'p> {
    problem: &'p LayerProblem,
    value: Vec<u8>,
    trail: Vec<u32>,
    /// Trail entries up to here have been propagated.
    propagated: usize,
    guesses: u64,
}

impl<'p> Search<'p> {
    fn new(problem: &'p LayerProblem) -> Self {
        Search { problem, value: vec![UNKNOWN; problem.pairs.len()], trail: Vec::new(), propagated: 0, guesses: 0 }
    }

    fn no_order(&self, v: u32) -> LayerError {
        let (f, g) = self.problem.pairs[v as usize];
        LayerError::NoOrder { faces: (f as usize, g as usize) }
    }

    /// Makes `lit` true; Err(variable) when it is already false.
    fn assign(&mut self, lit: Lit) -> Result<(), u32> {
        let v = lit >> 1;
        let wanted = if lit & 1 == 0 { TRUE } else { FALSE };
        match self.value[v as usize] {
            UNKNOWN => {
                self.value[v as usize] = wanted;
                self.trail.push(v);
                Ok(())
            }
            x if x == wanted => Ok(()),
            _ => Err(v),
        }
    }

    /// The table entry of constraint `c` under the current assignment.
    fn entry(&self, c: &Constraint) -> Entry {
        let arity = c.kind.arity();
        let (mut mask, mut values) = (0usize, 0usize);
        for (i, &lit) in c.lits[..arity].iter().enumerate() {
            let value = self.value[(lit >> 1) as usize];
            if value != UNKNOWN {
                mask |= 1 << i;
                if (value == TRUE) != (lit & 1 == 1) {
                    values |= 1 << i;
                }
            }
        }
        tables().entries[c.kind as usize][mask | values << arity]
    }

    /// Unit propagation of everything assigned since the last call; Err(the
    /// variable whose constraints clash).
    fn propagate(&mut self) -> Result<(), u32> {
        let problem = self.problem;
        while self.propagated < self.trail.len() {
            let v = self.trail[self.propagated] as usize;
            self.propagated += 1;
            let (start, end) = (problem.watch_start[v] as usize, problem.watch_start[v + 1] as usize);
            for &c in &problem.watch[start..end] {
                let constraint = &problem.constraints[c as usize];
                let entry = self.entry(constraint);
                if entry.conflict {
                    return Err(v as u32);
                }
                if entry.forced_mask != 0 {
                    for (i, &lit) in constraint.lits[..constraint.kind.arity()].iter().enumerate() {
                        if entry.forced_mask & (1 << i) != 0 {
                            let lit = if entry.forced_values & (1 << i) != 0 { lit } else { lit ^ 1 };
                            self.assign(lit).map_err(|_| v as u32)?;
                        }
                    }
                }
            }
        }
        Ok(())
    }

    fn undo_to(&mut self, length: usize) {
        for &v in &self.trail[length..] {
            self.value[v as usize] = UNKNOWN;
        }
        self.trail.truncate(length);
        self.propagated = length;
    }

    /// The hinges' senses and the known pairs, propagated.
    fn start(&mut self, known: &[(usize, usize)]) -> Result<(), LayerError> {
        let problem = self.problem;
        for &lit in &problem.forced {
            self.assign(lit).map_err(|v| self.no_order(v))?;
        }
        for &(upper, lower) in known {
            if let Some(v) = problem.variable(upper, lower) {
                let lit = (v as u32) << 1 | u32::from(upper > lower);
                self.assign(lit).map_err(|v| self.no_order(v))?;
            }
        }
        self.propagate().map_err(|v| self.no_order(v))
    }

    /// The free variables, grouped where a live constraint joins them, each
    /// group in breadth-first order (so each guess propagates into the next);
    /// smallest groups first.
    fn components(&self) -> Vec<Vec<u32>> {
        let problem = self.problem;
        let mut seen = vec![false; problem.pairs.len()];
        let mut components = Vec::new();
        for first in 0..problem.pairs.len() {
            if seen[first] || self.value[first] != UNKNOWN {
                continue;
            }
            seen[first] = true;
            let mut group = vec![first as u32];
            let mut k = 0;
            while k < group.len() {
                let v = group[k] as usize;
                k += 1;
                for &c in &problem.watch[problem.watch_start[v] as usize..problem.watch_start[v + 1] as usize] {
                    let constraint = &problem.constraints[c as usize];
                    if self.entry(constraint).satisfied {
                        continue;
                    }
                    for &lit in &constraint.lits[..constraint.kind.arity()] {
                        let w = (lit >> 1) as usize;
                        if !seen[w] && self.value[w] == UNKNOWN {
                            seen[w] = true;
                            group.push(w as u32);
                        }
                    }
                }
            }
            components.push(group);
        }
        components.sort_by_key(Vec::len);
        components
    }

    /// Enumerates the valid assignments of `component` up to `limit`, by
    /// depth-first search with propagation. With `undo`, the assignment is
    /// left as it was; without, the first solution found stays.
    fn explore(&mut self, component: &[u32], limit: u64, undo: bool) -> Result<u64, LayerError> {
        struct Frame {
            /// Index in `component` of the variable guessed.
            index: usize,
            trail: usize,
            second: bool,
        }
        let base = self.trail.len();
        let mut frames: Vec<Frame> = Vec::new();
        let mut count = 0u64;
        let mut next = 0usize;
        'descend: loop {
            while next < component.len() && self.value[component[next] as usize] != UNKNOWN {
                next += 1;
            }
            if next == component.len() {
                count += 1;
                if count >= limit {
                    if undo {
                        self.undo_to(base);
                    }
                    return Ok(count);
                }
            } else {
                self.guesses += 1;
                if self.guesses > self.problem.max_guesses {
                    self.undo_to(base);
                    return Err(LayerError::TooHard);
                }
                let trail = self.trail.len();
                let v = component[next];
                frames.push(Frame { index: next, trail, second: false });
                if self.assign(v << 1).is_ok() && self.propagate().is_ok() {
                    next += 1;
                    continue 'descend;
                }
                self.undo_to(trail);
                frames.last_mut().expect("just pushed").second = true;
                if self.assign(v << 1 | 1).is_ok() && self.propagate().is_ok() {
                    next += 1;
                    continue 'descend;
                }
                self.undo_to(trail);
                frames.pop();
            }
            // Backtrack to the latest guess with its second value untried.
            loop {
                let Some(frame) = frames.last_mut() else {
                    self.undo_to(base);
                    return Ok(count);
                };
                self.undo_to(frame.trail);
                if !frame.second {
                    frame.second = true;
                    let v = component[frame.index];
                    if self.assign(v << 1 | 1).is_ok() && self.propagate().is_ok() {
                        next = frame.index + 1;
                        continue 'descend;
                    }
                    self.undo_to(frame.trail);
                }
                frames.pop();
            }
        }
    }
}

// ---------------------------------------------------- crease patterns, Paper

/// The flat state of a crease pattern folded by reflection ("x-ray"
/// folding). `vertices` are the crease pattern's points, `faces` their
/// loops, `edges` the edges with FOLD's assignment letters (`M`, `V`, `U`
/// fold; `F` stays flat; `B` and edges used by one face are the border).
/// Face 0 keeps its place, front up; M/V senses as assigned, U free.
///
/// The walk crosses the longest edges first (a maximum spanning tree of the
/// faces by edge length) and gives every vertex one folded point, from the
/// first face that reaches it: each face is placed by the folded ends of
/// the edge it is entered through, so a crease pattern flat-foldable only
/// to its printed precision keeps its faces joined (each a little off its
/// exact shape) instead of opening gaps where two walks meet, and long
/// edges carry its directions with the least error. Faces not reached stay
/// where the crease pattern has them.
pub fn fold_crease_pattern(vertices: &[DVec2], faces: &[Vec<usize>], edges: &[[usize; 2]], assignments: &[u8]) -> FlatState {
    use std::collections::{BinaryHeap, HashMap};
    let key = |u: usize, v: usize| (u.min(v), u.max(v));
    let assignment: HashMap<(usize, usize), u8> =
        edges.iter().zip(assignments).map(|(e, &a)| (key(e[0], e[1]), a.to_ascii_uppercase())).collect();
    // The face on the left of each directed edge of a loop.
    let mut face_of: HashMap<(usize, usize), usize> = HashMap::new();
    for (f, loop_) in faces.iter().enumerate() {
        for i in 0..loop_.len() {
            face_of.insert((loop_[i], loop_[(i + 1) % loop_.len()]), f);
        }
    }
    let mut folded: Vec<Option<DVec2>> = vec![None; vertices.len()];
    let mut flipped = vec![false; faces.len()];
    let mut reached = vec![false; faces.len()];
    let mut hinges = Vec::new();
    // (squared length of the entry edge, −sequence: the earliest of equals
    // first, face, entry edge's ends, turned over).
    let mut queue: BinaryHeap<(OrderedLength, std::cmp::Reverse<usize>, usize, usize, usize, bool)> = BinaryHeap::new();
    if let Some(root) = faces.first().filter(|l| l.len() >= 2) {
        let (u, v) = (root[0], root[1]);
        folded[u] = Some(vertices[u]);
        folded[v] = Some(vertices[v]);
        queue.push((OrderedLength(f64::INFINITY), std::cmp::Reverse(0), 0, u, v, false));
    }
    let mut sequence = 1;
    while let Some((_, _, f, u, v, turned)) = queue.pop() {
        if reached[f] {
            continue;
        }
        reached[f] = true;
        flipped[f] = turned;
        // The face's frame: the entry edge as it lies in the crease pattern
        // and as it lies folded; a turned face is mirrored across it.
        let (pu, fu) = (vertices[u], folded[u].expect("an entry edge is folded"));
        let x = (vertices[v] - pu).normalize_or_zero();
        let xf = (folded[v].expect("an entry edge is folded") - fu).normalize_or_zero();
        let mirror = if turned { -1.0 } else { 1.0 };
        let loop_ = &faces[f];
        for &w in loop_ {
            if folded[w].is_none() {
                let d = vertices[w] - pu;
                folded[w] = Some(fu + xf * d.dot(x) + xf.perp() * (d.dot(x.perp()) * mirror));
            }
        }
        for i in 0..loop_.len() {
            let (a, b) = (loop_[i], loop_[(i + 1) % loop_.len()]);
            let Some(&g) = face_of.get(&(b, a)) else { continue };
            let letter = assignment.get(&key(a, b)).copied().unwrap_or(b'F');
            if letter == b'B' {
                continue;
            }
            let folds = matches!(letter, b'M' | b'V' | b'U');
            if !reached[g] {
                let length = vertices[a].distance_squared(vertices[b]);
                queue.push((OrderedLength(length), std::cmp::Reverse(sequence), g, a, b, turned != folds));
                sequence += 1;
            }
            if f < g {
                let sense = match letter {
                    b'V' => 1,
                    b'M' => -1,
                    _ => 0,
                };
                hinges.push((Hinge { f, g, a: DVec2::ZERO, b: DVec2::ZERO, folded: folds, sense }, a, b));
            }
        }
    }
    let at = |v: usize| folded[v].unwrap_or(vertices[v]);
    FlatState {
        polygons: faces.iter().map(|loop_| loop_.iter().map(|&v| at(v)).collect()).collect(),
        flipped,
        hinges: hinges.into_iter().map(|(h, a, b)| Hinge { a: at(a), b: at(b), ..h }).collect(),
    }
}

/// A length ordered for the walk's queue (lengths are never NaN).
#[derive(Clone, Copy, PartialEq)]
struct OrderedLength(f64);

impl Eq for OrderedLength {}

impl PartialOrd for OrderedLength {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for OrderedLength {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}

/// How far (world units) a vertex may lie off the plane z = z₀ for the
/// paper to count as flat.
pub const FLAT_PLANE_TOLERANCE: f64 = 1e-6;

/// The flat state of a paper folded flat onto a plane z = const (where
/// Tsuru's folds and turn-overs leave it): each face's world polygon, its
/// turn-over from its normal, and a hinge per crease, folded when its fold
/// angle is at least a right angle, with the angle's sign as its sense.
/// None when some vertex is off the plane.
pub fn flat_state_of(paper: &Paper) -> Option<FlatState> {
    let z0 = paper.pos.first()?.z;
    if paper.pos.iter().any(|p| (p.z - z0).abs() > FLAT_PLANE_TOLERANCE) {
        return None;
    }
    let polygons = paper
        .faces
        .iter()
        .map(|face| face.vertices.iter().map(|&v| paper.pos[v as usize].truncate()).collect())
        .collect();
    let flipped = (0..paper.faces.len() as u32).map(|f| paper.face_normal(f).z < 0.0).collect();
    let hinges = paper
        .edges
        .iter()
        .filter(|e| e.is_crease())
        .map(|e| {
            let folded = e.fold_angle.abs() >= 0.5 * std::f64::consts::PI;
            Hinge {
                f: e.faces[0] as usize,
                g: e.faces[1] as usize,
                a: paper.pos[e.a as usize].truncate(),
                b: paper.pos[e.b as usize].truncate(),
                folded,
                sense: if !folded {
                    0
                } else if e.fold_angle > 0.0 {
                    1
                } else {
                    -1
                },
            }
        })
        .collect();
    Some(FlatState { polygons, flipped, hinges })
}

/// The order Tsuru's `layer` fields give now, as (upper, lower) for every
/// pair of overlapping faces of the flat state whose drawn heights differ
/// (a face is drawn at `layer` along its front normal, so at
/// `layer · sign(normal.z)` along +z; see `layers::face_orders`). Empty
/// when the paper is not flat.
pub fn order_of_layers(paper: &Paper) -> Vec<(usize, usize)> {
    let Some(state) = flat_state_of(paper) else { return Vec::new() };
    let problem = LayerProblem::new(&state, &def_of(paper));
    drawn_order(paper, &state, &problem)
}

/// The solver's settings for a paper: the tolerance a fraction of its
/// sheet's side (the crease pattern's larger extent).
fn def_of(paper: &Paper) -> LayerDef {
    let (lo, hi) = bounds(&paper.cp);
    LayerDef {
        scale: Some((hi - lo).max_element()),
        max_pairs: Some(PAIRS_PER_FACE * paper.faces.len().max(1)),
        ..LayerDef::default()
    }
}

/// [`order_of_layers`] on a problem already built for the paper's flat state.
fn drawn_order(paper: &Paper, state: &FlatState, problem: &LayerProblem) -> Vec<(usize, usize)> {
    let height = |f: u32| {
        let layer = paper.faces[f as usize].layer;
        if state.flipped[f as usize] {
            -layer
        } else {
            layer
        }
    };
    problem
        .pairs
        .iter()
        .filter_map(|&(f, g)| match height(f).cmp(&height(g)) {
            std::cmp::Ordering::Greater => Some((f as usize, g as usize)),
            std::cmp::Ordering::Less => Some((g as usize, f as usize)),
            std::cmp::Ordering::Equal => None,
        })
        .collect()
}

impl LayerOrder {
    /// Each face's `layer` (Tsuru's: along the face's own front normal) for
    /// this order: its [`LayerOrder::heights`], negated for a face turned over.
    pub fn layers(&self, state: &FlatState) -> Vec<i32> {
        self.heights(state.polygons.len())
            .into_iter()
            .zip(&state.flipped)
            .map(|(h, &flipped)| if flipped { -h } else { h })
            .collect()
    }
}

/// The exact layers of a flat paper: a valid order of its flat state, the
/// one its `layer` fields give now where they are valid, otherwise the one
/// that agrees with as much of them as the solver's first choice does —
/// among several valid orders the one the motion suggests (the layers the
/// approach and stacking heuristics set) is kept. None when the paper is not
/// flat; `NoOrder`, naming two faces, when no order exists (a fold the paper
/// cannot make); `TooHard` when the search gave up.
pub fn solved_layers(paper: &Paper) -> Option<Result<Vec<i32>, LayerError>> {
    solved_layers_cached(paper, &mut LayerCache::default())
}

/// [`solved_layers`], incremental: reusing (and updating) what `cache`
/// knows of the faces' geometry — after a fold only the pairs and triples
/// of faces with one that moved are worked out again — and of the order it
/// solved last: a pair of faces neither of which has moved since keeps its
/// order, so that only pairs with a face that moved are decided anew. Every
/// constraint is still checked: the order is valid whatever the memo holds.
///
/// The orders tried, in turn: the carried order, and the layers as they
/// are for the other pairs (the motion's, kept where valid: then nothing is
/// searched); the carried order alone, the rest searched (the motion's
/// layers cannot all hold, as after a collapse); no order known (the
/// carried one cannot hold either: paper moved and came back to where it
/// lay).
pub fn solved_layers_cached(paper: &Paper, cache: &mut LayerCache) -> Option<Result<Vec<i32>, LayerError>> {
    let state = flat_state_of(paper)?;
    // (Taken before the geometry's memo is rebuilt, which replaces the cache.)
    let before = std::mem::take(&mut cache.order);
    let was_map = std::mem::take(&mut cache.was);
    let def = def_of(paper);
    let ids = face_identities(paper);
    let key = |f: usize, g: usize| if ids[f] <= ids[g] { (ids[f], ids[g]) } else { (ids[g], ids[f]) };
    // What a face was at the solve before: itself; the face it was cut
    // from; where it lay before a rigid turn.
    let was: Vec<Was> = ids.iter().map(|&id| was_map.get(&id).copied().unwrap_or(Was::unchanged(id))).collect();
    let identities = Identities { now: &ids, was: &was };
    // Whether face f was above face g at the solve before (None: not known):
    // two faces that did not move, or moved together (the other way up
    // when their turn turned them over).
    let carried_above = |f: usize, g: usize| -> Option<bool> {
        let (wf, wg) = (was[f], was[g]);
        if wf.group != wg.group {
            return None;
        }
        let f_first = wf.id <= wg.id;
        let pair = if f_first { (wf.id, wg.id) } else { (wg.id, wf.id) };
        before.get(&pair).map(|&first_above| (first_above == f_first) != wf.flipped)
    };
    // The first order tried below is the carried pairs, then the drawn
    // layers for the rest. When every pair is drawn apart and the carried
    // ones agree, that order is the drawn heights', which no three faces
    // can contradict: it is checked without the transitivity constraints
    // (cubic in a stack's depth), and taken when it holds — the order the
    // whole problem would take first.
    {
        let mut quick = LayerProblem::new_without_transitivity(&state, &def, cache, &identities);
        if let Some((pairs, budget)) = quick.too_large {
            cache.order = before;
            cache.was = was_map;
            return Some(Err(LayerError::TooLarge { pairs, budget }));
        }
        let drawn = drawn_order(paper, &state, &quick);
        let agrees = drawn.len() == quick.pairs.len()
            && drawn.iter().all(|&(upper, lower)| carried_above(upper, lower) != Some(false));
        if agrees {
            if let Ok(order) = quick.solve(&drawn) {
                let carried = quick.pairs.iter().filter(|&&(f, g)| carried_above(f as usize, g as usize).is_some()).count();
                cache.carried = carried;
                cache.decided = quick.pairs.len() - carried;
                cache.order = order.above.iter().map(|&(upper, lower)| (key(upper, lower), ids[upper] <= ids[lower])).collect();
                return Some(Ok(order.layers(&state)));
            }
        }
    }
    let mut problem = LayerProblem::new_with_identities(&state, &def, cache, &identities);
    let carried: Vec<(usize, usize)> = problem
        .pairs
        .iter()
        .filter_map(|&(f, g)| {
            let (f, g) = (f as usize, g as usize);
            carried_above(f, g).map(|f_above| if f_above { (f, g) } else { (g, f) })
        })
        .collect();
    // The carried pairs, then the motion's layers for the others.
    let mut is_carried = vec![false; problem.pairs.len()];
    for &(f, g) in &carried {
        is_carried[problem.variable(f, g).expect("a pair of the problem")] = true;
    }
    let drawn = drawn_order(paper, &state, &problem);
    let known: Vec<(usize, usize)> = carried
        .iter()
        .copied()
        .chain(drawn.into_iter().filter(|&(u, l)| !problem.variable(u, l).is_some_and(|v| is_carried[v])))
        .collect();
    let order = problem
        .solve(&known)
        // With nothing carried, the carried order alone is no order: one search, not two.
        .or_else(|error| if carried.is_empty() { Err(error) } else { problem.solve(&carried) })
        .or_else(|_| problem.solve(&[]));
    cache.carried = carried.len();
    cache.decided = problem.pairs.len() - carried.len();
    cache.order = match &order {
        Ok(order) => order.above.iter().map(|&(upper, lower)| (key(upper, lower), ids[upper] <= ids[lower])).collect(),
        Err(_) => {
            cache.was = was_map;
            before
        }
    };
    Some(order.map(|order| order.layers(&state)))
}

/// Each face's identity for [`LayerCache`]'s carried order: a hash of the
/// piece of paper it is (its crease-pattern loop: no two faces share one)
/// and of where it lies and which way up (its vertices' positions, to
/// 2⁻²⁸ ≈ 4·10⁻⁹: a vertex on a turning flap's hinge turns with it and comes
/// back a few ulps off). A face that moved, or was made by a crease, has a
/// new one.
const IDENTITY_GRID: f64 = (1u64 << 28) as f64;

pub fn face_identities(paper: &Paper) -> Vec<u64> {
    face_identities_at(paper, &paper.pos)
}

/// [`face_identities`] with the vertices at `pos` (where they were).
pub fn face_identities_at(paper: &Paper, pos: &[glam::DVec3]) -> Vec<u64> {
    use crate::fast_hash::hash_in;
    paper
        .faces
        .iter()
        .map(|face| {
            face.vertices.iter().fold(face.vertices.len() as u64, |h, &v| {
                let (c, p) = (paper.cp[v as usize], pos[v as usize]);
                // (Ties to even: one instruction in WebAssembly, where `round` is a call.)
                [c.x, c.y, p.x, p.y, p.z].into_iter().fold(h, |h, x| hash_in(h, (x * IDENTITY_GRID).round_ties_even() as i64 as u64))
            })
        })
        .collect()
}

impl LayerCache {
    /// Whether there is an order to carry over.
    pub fn has_order(&self) -> bool {
        !self.order.is_empty()
    }

    /// After a crease: each face of `paper` cut from one whose identity was
    /// `before[f]` (a face keeps its handle for one half of a cut and the
    /// other half is appended; `creases` are the cuts' chords, each joining
    /// two halves of one face) is noted as cut from it, so that the halves
    /// keep the order the face had.
    pub fn note_cuts(&mut self, paper: &Paper, before: &[u64], creases: &[u32]) {
        if self.order.is_empty() {
            return;
        }
        // Union-find over the chords: each class holds one face that was there
        // before, its smallest handle.
        let mut root: Vec<usize> = (0..paper.faces.len()).collect();
        fn find(root: &mut [usize], mut x: usize) -> usize {
            while root[x] != x {
                root[x] = root[root[x]];
                x = root[x];
            }
            x
        }
        for &e in creases {
            let [a, b] = paper.edges[e as usize].faces;
            if b == crate::model::NO_FACE {
                continue;
            }
            let (ra, rb) = (find(&mut root, a as usize), find(&mut root, b as usize));
            root[ra.max(rb)] = ra.min(rb);
        }
        for (f, id) in face_identities(paper).into_iter().enumerate() {
            let r = find(&mut root, f);
            let Some(&old) = before.get(r) else { continue };
            if id != old {
                let at_solve = self.was.get(&old).copied().unwrap_or(Was::unchanged(old));
                self.was.insert(id, Was { whole: false, ..at_solve });
            }
        }
    }

    /// After a rigid turn of `moved` faces from a flat state (every vertex
    /// of each turned by one isometry; `before` is every face's identity
    /// when it began, `turned_over` whether the turn reversed the normal
    /// to the folding plane): the faces it moved are noted as one group,
    /// which keeps its own order (reversed when it turned over) and the
    /// overlaps among its faces. Nothing to note when there is no order to
    /// carry.
    pub fn note_turn(&mut self, paper: &Paper, before: &[u64], moved: &[u32], turned_over: bool) {
        if self.order.is_empty() || moved.is_empty() {
            return;
        }
        self.turns += 1;
        let now = face_identities(paper);
        for &f in moved {
            let (Some(&old), Some(&id)) = (before.get(f as usize), now.get(f as usize)) else { continue };
            if id == old {
                continue;
            }
            let then = self.was.get(&old).copied().unwrap_or(Was::unchanged(old));
            let group = (then.group.rotate_left(29) ^ self.turns).wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
            self.was.insert(id, Was { group, flipped: then.flipped != turned_over, ..then });
        }
    }
}

