//! The spring model of the paper's section 3.1 (Fig. 4): faces are rigid, and
//! rigidity is a spring between every pair of vertices of each face.
//!
//! Two integrators relax the same network to the same rest state:
//! - [`reference_relax`], the paper's equations (2)–(4), kept as the yardstick;
//! - [`relax`], the production solver: Gauss–Newton (Levenberg–Marquardt
//!   with matrix-free conjugate gradients), with Gauss–Seidel projection of
//!   the springs as distance constraints to fall back on.
//!
//! Neither does well on its own at carrying a rotation across a large flat
//! crease pattern (a flat sheet is a singular point of its springs: every
//! out-of-plane motion is free to first order), which is why a rotation
//! also predicts the hinged flap rigidly (`Sheet::begin_rotation`).
#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::needless_range_loop)] // NaN-safe tests; parallel arrays

use glam::DVec3;

use crate::model::Paper;
use crate::plain::MinMax;

/// The springs as flat arrays (structure of arrays: the hot loop reads
/// `ends` and `rest` in order and nothing else).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SpringNetwork {
    /// Vertex pairs, `ends[s] = [i, j]` with i < j.
    pub ends: Vec<[u32; 2]>,
    /// Rest lengths in world units, from the crease-pattern positions.
    pub rest: Vec<f64>,
}

impl SpringNetwork {
    /// Every pair of vertices of every face, each pair once even where faces
    /// share it (a crease's two ends are a pair of both its faces).
    pub fn build(paper: &Paper) -> Self {
        // Pairs packed as i << 32 | j (i < j): one integer sort and dedup.
        let mut keys: Vec<u64> = Vec::with_capacity(paper.faces.len() * 8);
        for face in &paper.faces {
            let v = &face.vertices;
            for a in 0..v.len() {
                for b in a + 1..v.len() {
                    let (i, j) = (v[a].min(v[b]), v[a].max(v[b]));
                    keys.push(u64::from(i) << 32 | u64::from(j));
                }
            }
        }
        keys.sort_unstable();
        keys.dedup();
        let ends: Vec<[u32; 2]> = keys.iter().map(|&k| [(k >> 32) as u32, k as u32]).collect();
        let rest = ends
            .iter()
            .map(|&[i, j]| paper.cp[i as usize].distance(paper.cp[j as usize]))
            .collect();
        SpringNetwork { ends, rest }
    }

    pub fn len(&self) -> usize {
        self.ends.len()
    }

    pub fn is_empty(&self) -> bool {
        self.ends.is_empty()
    }

    /// max over springs of | |pᵢ − pⱼ| − L | / L.
    pub fn max_relative_error(&self, pos: &[DVec3]) -> f64 {
        self.ends
            .iter()
            .zip(&self.rest)
            .map(|(&[i, j], &rest)| relative_error(pos[i as usize].distance(pos[j as usize]), rest))
            .fold(0.0, f64::most)
    }

    /// Puts the springs back in their canonical order (by vertex pair), the
    /// order `build` gives: a function of the model alone, so that a model
    /// restored from a snapshot relaxes exactly as the live one does.
    pub fn order_canonically(&mut self) {
        let mut order: Vec<usize> = (0..self.ends.len()).collect();
        order.sort_unstable_by_key(|&s| self.ends[s]);
        self.ends = order.iter().map(|&s| self.ends[s]).collect();
        self.rest = order.iter().map(|&s| self.rest[s]).collect();
    }

    /// Reorders the springs by graph distance from the `seed` vertices (ties
    /// by vertex pair), so that a forward Gauss–Seidel sweep carries a
    /// kinematic motion outward through the whole sheet in one pass. Without
    /// seeds the order starts from vertex 0. Deterministic.
    pub fn order_outward_from(&mut self, seeds: &[bool]) {
        let n = seeds.len();
        // Each vertex's neighbours by springs, in one array (`start[v]..start[v + 1]`), in spring order.
        let mut start = vec![0u32; n + 1];
        for &[i, j] in &self.ends {
            start[i as usize + 1] += 1;
            start[j as usize + 1] += 1;
        }
        for v in 0..n {
            start[v + 1] += start[v];
        }
        let mut fill = start.clone();
        let mut adjacent = vec![0u32; start[n] as usize];
        for &[i, j] in &self.ends {
            adjacent[fill[i as usize] as usize] = j;
            fill[i as usize] += 1;
            adjacent[fill[j as usize] as usize] = i;
            fill[j as usize] += 1;
        }
        let mut distance = vec![u32::MAX; n];
        let mut queue = std::collections::VecDeque::new();
        for (v, &seed) in seeds.iter().enumerate() {
            if seed {
                distance[v] = 0;
                queue.push_back(v);
            }
        }
        if queue.is_empty() && n > 0 {
            distance[0] = 0;
            queue.push_back(0);
        }
        while let Some(v) = queue.pop_front() {
            for &w in &adjacent[start[v] as usize..start[v + 1] as usize] {
                if distance[w as usize] == u32::MAX {
                    distance[w as usize] = distance[v] + 1;
                    queue.push_back(w as usize);
                }
            }
        }
        // By (nearer end's distance, farther end's, ends, place): the keys
        // worked out once, each spring's place breaking ties as a stable sort would.
        let mut keyed: Vec<(u32, u32, [u32; 2], u32)> = self
            .ends
            .iter()
            .enumerate()
            .map(|(s, &[i, j])| {
                let near = distance[i as usize].min(distance[j as usize]);
                let far = distance[i as usize].max(distance[j as usize]);
                (near, far, [i, j], s as u32)
            })
            .collect();
        keyed.sort_unstable();
        self.ends = keyed.iter().map(|k| self.ends[k.3 as usize]).collect();
        self.rest = keyed.iter().map(|k| self.rest[k.3 as usize]).collect();
    }
}

fn relative_error(length: f64, rest: f64) -> f64 {
    (length - rest).abs() / rest.most(f64::MIN_POSITIVE)
}

/// Configuration of the production solver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolverDef {
    /// Iteration budget of one increment of a fold (`Sheet::rotate_face`):
    /// one iteration is a Gauss–Newton step or a forward and a backward
    /// sweep over every spring, so its time grows with the springs. A fold
    /// the springs can follow settles an increment in a handful (the flap
    /// moves rigidly); one that would stretch the paper used all of the
    /// 10,000 this was at every increment (1.3 s on 8 faces, 18.8 s seen on
    /// 7) and is now refused when an increment runs out of it. [iterations]
    pub max_iterations: u32,
    /// Stop once every spring is within this relative error. [1]
    pub tolerance: f64,
    /// Successive over-relaxation factor for each Gauss–Seidel projection;
    /// 1 is plain Gauss–Seidel. [1]
    pub over_relaxation: f64,
    /// When a face starts rotating, move the flap hinged with it rigidly
    /// along (see `Sheet::begin_rotation`); off, only the face moves and
    /// the springs alone carry the motion to the rest, as in the paper.
    pub predict_flap: bool,
}

impl Default for SolverDef {
    fn default() -> Self {
        SolverDef {
            max_iterations: 400,
            tolerance: 1e-4,
            over_relaxation: 1.0,
            predict_flap: true,
        }
    }
}

/// What a relaxation did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolveReport {
    pub iterations: u32,
    /// Max relative spring error of the returned positions.
    pub max_error: f64,
    /// True when `max_error <= tolerance`.
    pub settled: bool,
}

/// The production solver: Gauss–Newton ([`relax_newton`]) for its fast,
/// global convergence; should it stall (a configuration where no damped
/// Gauss–Newton step lowers the energy), Gauss–Seidel projection
/// ([`relax_gauss_seidel`]) takes the rest of the iteration budget, since
/// each of its projections always makes progress on its own spring.
pub fn relax(
    network: &SpringNetwork,
    pos: &mut [DVec3],
    inverse_mass: &[f64],
    def: &SolverDef,
    scratch: &mut NewtonScratch,
) -> SolveReport {
    let newton = relax_newton(network, pos, inverse_mass, def, &NewtonDef::default(), scratch);
    if newton.settled || newton.iterations >= def.max_iterations {
        return newton;
    }
    let rest = SolverDef {
        max_iterations: def.max_iterations - newton.iterations,
        ..*def
    };
    let projection = relax_gauss_seidel(network, pos, inverse_mass, &rest);
    SolveReport {
        iterations: newton.iterations + projection.iterations,
        ..projection
    }
}

/// Gauss–Seidel projection of every spring as a distance constraint
/// (position-based dynamics with infinite stiffness).
///
/// For the spring (i, j) with d = pᵢ − pⱼ and C = |d| − L, the smallest move
/// of the two ends, weighted by their inverse masses w, that makes C = 0 is
///   Δpᵢ = −wᵢ/(wᵢ+wⱼ) · C · d/|d|,   Δpⱼ = +wⱼ/(wᵢ+wⱼ) · C · d/|d|.
/// Kinematic vertices have w = 0 and are never moved, so they are honoured
/// exactly. Each projection only ever shortens the violation of its own
/// spring, which makes the method unconditionally stable (with ω ≤ 1; the
/// default is 1): positions stay finite whatever the input. The sweep order
/// is fixed, so the result is bit-identical for the same input, and the stop
/// test depends only on the error, never on time.
pub fn relax_gauss_seidel(network: &SpringNetwork, pos: &mut [DVec3], inverse_mass: &[f64], def: &SolverDef) -> SolveReport {
    let mut error = network.max_relative_error(pos);
    let mut iterations = 0;
    while error > def.tolerance && iterations < def.max_iterations {
        sweep(network, pos, inverse_mass, def.over_relaxation, false);
        sweep(network, pos, inverse_mass, def.over_relaxation, true);
        iterations += 1;
        error = network.max_relative_error(pos);
    }
    SolveReport {
        iterations,
        max_error: error,
        settled: error <= def.tolerance,
    }
}

fn sweep(network: &SpringNetwork, pos: &mut [DVec3], inverse_mass: &[f64], omega: f64, backward: bool) {
    let count = network.ends.len();
    for k in 0..count {
        let s = if backward { count - 1 - k } else { k };
        let [i, j] = network.ends[s];
        let (i, j) = (i as usize, j as usize);
        let (wi, wj) = (inverse_mass[i], inverse_mass[j]);
        let w = wi + wj;
        if w == 0.0 {
            continue;
        }
        let d = pos[i] - pos[j];
        let length = d.length();
        // Coincident ends have no direction to push along; push along x,
        // deterministically, so that they separate on the next projection.
        let direction = if length > 1e-12 { d / length } else { DVec3::X };
        let correction = direction * (omega * (length - network.rest[s]) / w);
        pos[i] -= correction * wi;
        pos[j] += correction * wj;
    }
}


/// Configuration of the Gauss–Newton stage of the production solver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NewtonDef {
    /// Conjugate-gradient iterations allowed per Gauss–Newton step. [1]
    pub max_cg_iterations: u32,
    /// Levenberg–Marquardt damping to start from (relative to the diagonal). [1]
    pub initial_damping: f64,
}

impl Default for NewtonDef {
    fn default() -> Self {
        NewtonDef {
            max_cg_iterations: 300,
            initial_damping: 1e-3,
        }
    }
}

/// Scratch space of [`relax_newton`], kept between calls so that a solver
/// stepping every frame does not allocate.
#[derive(Clone, Debug, Default)]
pub struct NewtonScratch {
    direction: Vec<DVec3>,
    residual: Vec<f64>,
    gradient: Vec<DVec3>,
    block: Vec<[DVec3; 3]>,
    preconditioner: Vec<[DVec3; 3]>,
    step: Vec<DVec3>,
    cg_r: Vec<DVec3>,
    cg_z: Vec<DVec3>,
    cg_p: Vec<DVec3>,
    cg_ap: Vec<DVec3>,
    trial: Vec<DVec3>,
    damping: f64,
}

/// Levenberg–Marquardt on the relative
/// spring errors rₛ = (|pᵢ − pⱼ| − Lₛ)/Lₛ, minimising ½ Σ rₛ².
///
/// The Jacobian row of spring s is nₛᵀ/Lₛ on vertex i and −nₛᵀ/Lₛ on j, with
/// nₛ the unit direction from j to i. Each step solves
///   (JᵀJ + λ·blockdiag(JᵀJ) + μI) δ = −Jᵀr
/// by conjugate gradients, matrix-free (two passes over the springs per CG
/// iteration), preconditioned by the inverse 3×3 vertex blocks. A step that
/// does not lower Σ r² is refused and λ grows; one that does is taken and λ
/// shrinks. Kinematic vertices (inverse mass 0) are no unknowns, so they
/// stay exactly where they are put. CG from δ = 0 stays in the range of
/// JᵀJ, so the floppy modes of a folding sheet (its mechanisms) get the
/// smallest move that satisfies the springs: the sheet moves no more than
/// it must. Everything runs in a fixed order: bit-identical results.
pub fn relax_newton(
    network: &SpringNetwork,
    pos: &mut [DVec3],
    inverse_mass: &[f64],
    def: &SolverDef,
    newton: &NewtonDef,
    scratch: &mut NewtonScratch,
) -> SolveReport {
    let n = pos.len();
    let m = network.len();
    let s = scratch;
    for v in [&mut s.gradient, &mut s.step, &mut s.cg_r, &mut s.cg_z, &mut s.cg_p, &mut s.cg_ap, &mut s.trial] {
        v.resize(n, DVec3::ZERO);
    }
    s.direction.resize(m, DVec3::ZERO);
    s.residual.resize(m, 0.0);
    s.block.resize(n, [DVec3::ZERO; 3]);
    s.preconditioner.resize(n, [DVec3::ZERO; 3]);
    // Each call starts afresh: its result is a function of its inputs alone,
    // however a caller slices its iterations into calls.
    s.damping = newton.initial_damping;
    let free: Vec<bool> = inverse_mass.iter().map(|&w| w > 0.0).collect();
    let mut energy = spring_energy(network, pos);
    let mut error = network.max_relative_error(pos);
    let mut iterations = 0;
    while error > def.tolerance && iterations < def.max_iterations {
        iterations += 1;
        // Linearise at the current positions.
        for v in 0..n {
            s.gradient[v] = DVec3::ZERO;
            s.block[v] = [DVec3::ZERO; 3];
        }
        for (k, (&[i, j], &rest)) in network.ends.iter().zip(&network.rest).enumerate() {
            let (i, j) = (i as usize, j as usize);
            let d = pos[i] - pos[j];
            let length = d.length();
            let unit = if length > 1e-12 { d / length } else { DVec3::X };
            let inverse_rest = 1.0 / rest.most(1e-12);
            s.direction[k] = unit * inverse_rest;
            s.residual[k] = (length - rest) * inverse_rest;
            let g = s.direction[k] * s.residual[k];
            s.gradient[i] += g;
            s.gradient[j] -= g;
            let a = s.direction[k];
            let outer = [a * a.x, a * a.y, a * a.z];
            for c in 0..3 {
                s.block[i][c] += outer[c];
                s.block[j][c] += outer[c];
            }
        }
        // Try steps with growing damping until one lowers the energy.
        loop {
            let lambda = s.damping;
            let mu = 1e-9;
            for v in 0..n {
                let b = s.block[v];
                let damped = [
                    b[0] * (1.0 + lambda) + DVec3::X * mu,
                    b[1] * (1.0 + lambda) + DVec3::Y * mu,
                    b[2] * (1.0 + lambda) + DVec3::Z * mu,
                ];
                s.preconditioner[v] = invert_symmetric(damped);
            }
            conjugate_gradient(network, &free, lambda, mu, newton.max_cg_iterations, s);
            for v in 0..n {
                s.trial[v] = if free[v] { pos[v] + s.step[v] } else { pos[v] };
            }
            let trial_energy = spring_energy(network, &s.trial);
            if trial_energy.is_finite() && trial_energy < energy {
                pos.copy_from_slice(&s.trial);
                energy = trial_energy;
                s.damping = (lambda / 3.0).max(1e-7);
                break;
            }
            s.damping = lambda * 4.0;
            if s.damping > 1e12 {
                // No descent left at this linearisation: stop here.
                s.damping = newton.initial_damping;
                return SolveReport {
                    iterations,
                    max_error: error,
                    settled: error <= def.tolerance,
                };
            }
        }
        error = network.max_relative_error(pos);
    }
    SolveReport {
        iterations,
        max_error: error,
        settled: error <= def.tolerance,
    }
}

fn spring_energy(network: &SpringNetwork, pos: &[DVec3]) -> f64 {
    network
        .ends
        .iter()
        .zip(&network.rest)
        .map(|(&[i, j], &rest)| {
            let r = (pos[i as usize].distance(pos[j as usize]) - rest) / rest.most(1e-12);
            r * r
        })
        .sum()
}

/// Solves (JᵀJ + λ·blockdiag(JᵀJ) + μI) step = −gradient by preconditioned
/// conjugate gradients, from step = 0, to a relative residual of 1e-3.
fn conjugate_gradient(network: &SpringNetwork, free: &[bool], lambda: f64, mu: f64, max_iterations: u32, s: &mut NewtonScratch) {
    let n = free.len();
    let apply_preconditioner = |m: &[DVec3; 3], v: DVec3| m[0] * v.x + m[1] * v.y + m[2] * v.z;
    let mut rz = 0.0;
    let mut r0 = 0.0;
    for v in 0..n {
        s.step[v] = DVec3::ZERO;
        s.cg_r[v] = if free[v] { -s.gradient[v] } else { DVec3::ZERO };
        s.cg_z[v] = apply_preconditioner(&s.preconditioner[v], s.cg_r[v]);
        s.cg_p[v] = s.cg_z[v];
        rz += s.cg_r[v].dot(s.cg_z[v]);
        r0 += s.cg_r[v].length_squared();
    }
    if r0 == 0.0 {
        return;
    }
    for _ in 0..max_iterations {
        // ap = (JᵀJ + λ B + μ I) p, over free vertices only.
        for v in 0..n {
            let b = s.block[v];
            let p = s.cg_p[v];
            s.cg_ap[v] = (b[0] * p.x + b[1] * p.y + b[2] * p.z) * lambda + p * mu;
        }
        add_spring_products(&network.ends, &s.direction, &s.cg_p, &mut s.cg_ap);
        let mut pap = 0.0;
        for v in 0..n {
            if !free[v] {
                s.cg_ap[v] = DVec3::ZERO;
            }
            pap += s.cg_p[v].dot(s.cg_ap[v]);
        }
        if !(pap > 0.0) {
            break;
        }
        let alpha = rz / pap;
        let mut rr = 0.0;
        let mut rz_next = 0.0;
        for v in 0..n {
            s.step[v] += s.cg_p[v] * alpha;
            s.cg_r[v] -= s.cg_ap[v] * alpha;
            s.cg_z[v] = apply_preconditioner(&s.preconditioner[v], s.cg_r[v]);
            rr += s.cg_r[v].length_squared();
            rz_next += s.cg_r[v].dot(s.cg_z[v]);
        }
        if rr <= 1e-6 * r0 {
            break;
        }
        let beta = rz_next / rz;
        rz = rz_next;
        for v in 0..n {
            s.cg_p[v] = s.cg_z[v] + s.cg_p[v] * beta;
        }
    }
}

/// `ap += JᵀJ p` over the springs (`directions`: each spring's unit
/// direction): the innermost loop of the solver, once per conjugate
/// gradient step.
#[inline]
fn add_spring_products(ends: &[[u32; 2]], directions: &[DVec3], p: &[DVec3], ap: &mut [DVec3]) {
    for (&[i, j], &a) in ends.iter().zip(directions) {
        let (i, j) = (i as usize, j as usize);
        let w = a.dot(p[i] - p[j]);
        ap[i] += a * w;
        ap[j] -= a * w;
    }
}

/// A measurement of the solver's innermost loop against a scalar ceiling
/// (`npm run bench`, issue 13): `rounds` passes of `ap += JᵀJ p` over the
/// network's springs as the solver makes them ([`add_spring_products`];
/// `ceiling` false), or the same loop, the same arithmetic per spring, over
/// as many springs whose ends are consecutive vertices (`ceiling` true: no
/// scattered reads or writes, the most this scalar loop does on this
/// machine). The directions are the springs' own (from `pos`), `p` a fixed
/// vector. Returns a weighted sum of `ap` (its plain sum is zero), so that
/// the work is not optimised away and can be checked.
pub fn spring_products_probe(network: &SpringNetwork, pos: &[DVec3], rounds: u32, ceiling: bool) -> f64 {
    let n = pos.len();
    let directions: Vec<DVec3> = network.ends.iter().map(|&[i, j]| (pos[i as usize] - pos[j as usize]).normalize_or_zero()).collect();
    let p: Vec<DVec3> = (0..n).map(|v| DVec3::new(1.0, 0.5, 0.25) * (v as f64 + 1.0).recip()).collect();
    let consecutive: Vec<[u32; 2]>;
    let ends = if ceiling && n > 1 {
        consecutive = (0..network.ends.len()).map(|k| [(k % (n - 1)) as u32, (k % (n - 1) + 1) as u32]).collect();
        &consecutive
    } else {
        &network.ends
    };
    let mut ap = vec![DVec3::ZERO; n];
    for _ in 0..rounds {
        add_spring_products(ends, &directions, &p, &mut ap);
    }
    ap.iter().enumerate().map(|(v, a)| (v as f64 + 1.0) * (a.x + 2.0 * a.y + 3.0 * a.z)).sum()
}

/// Inverse of a symmetric positive definite 3×3 matrix given by columns;
/// zero if singular.
fn invert_symmetric(m: [DVec3; 3]) -> [DVec3; 3] {
    let matrix = glam::DMat3::from_cols(m[0], m[1], m[2]);
    let det = matrix.determinant();
    if det.abs() < 1e-300 || !det.is_finite() {
        return [DVec3::ZERO; 3];
    }
    let inverse = matrix.inverse();
    [inverse.x_axis, inverse.y_axis, inverse.z_axis]
}

/// Constants of the paper's equations (1)–(4), with the values it uses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceDef {
    /// Spring constant k. [force / length]
    pub stiffness: f64,
    /// Mass m of every vertex. [mass]
    pub mass: f64,
    /// Attenuation d, in [0, 1]. [1]
    pub attenuation: f64,
    /// Time step. [time]
    pub dt: f64,
    pub max_steps: u32,
    /// Stop once every spring is within this relative error. [1]
    pub tolerance: f64,
}

impl Default for ReferenceDef {
    fn default() -> Self {
        ReferenceDef {
            stiffness: 1.0,
            mass: 1.0,
            attenuation: 0.2,
            dt: 1.0,
            max_steps: 1_000_000,
            tolerance: 1e-4,
        }
    }
}

/// The paper's integrator, equations (2)–(4), with D = 0 and g = 0:
///
///   Fᵢ = Σⱼ k (L/|rᵢⱼ| − 1) rᵢⱼ           (restoring: rᵢⱼ = pᵢ − pⱼ)
///   vᵢ ← d (vᵢ + Fᵢ dt / m)
///   pᵢ ← pᵢ + vᵢ dt
///
/// Which reading: the paper writes v(t+dt) = v(t) + d F dt/m and
/// r(t+dt) = r(t) + v(t) dt. Taken literally (explicit Euler, d scaling only
/// the force) it diverges with k = 1, dt = 1; with the new velocity in the
/// position update (semi-implicit Euler) it oscillates for thousands of
/// steps, since nothing removes energy. Applying d to the whole velocity —
/// attenuation, as the paper names it — removes 80% of the kinetic energy
/// each step and converges; so d multiplies v + F dt/m, and the position
/// update uses the new velocity. Kinematic vertices (inverse mass 0) neither
/// move nor gather velocity.
pub fn reference_relax(
    network: &SpringNetwork,
    pos: &mut [DVec3],
    inverse_mass: &[f64],
    def: &ReferenceDef,
) -> SolveReport {
    let mut velocity = vec![DVec3::ZERO; pos.len()];
    let mut force = vec![DVec3::ZERO; pos.len()];
    let mut error = network.max_relative_error(pos);
    let mut steps = 0;
    while error > def.tolerance && steps < def.max_steps {
        force.iter_mut().for_each(|f| *f = DVec3::ZERO);
        for (&[i, j], &rest) in network.ends.iter().zip(&network.rest) {
            let r = pos[i as usize] - pos[j as usize];
            let length = r.length();
            if length <= 1e-12 {
                continue;
            }
            let f = r * (def.stiffness * (rest / length - 1.0));
            force[i as usize] += f;
            force[j as usize] -= f;
        }
        for v in 0..pos.len() {
            if inverse_mass[v] == 0.0 {
                continue;
            }
            velocity[v] = (velocity[v] + force[v] * (def.dt / def.mass)) * def.attenuation;
            pos[v] += velocity[v] * def.dt;
        }
        steps += 1;
        error = network.max_relative_error(pos);
    }
    SolveReport {
        iterations: steps,
        max_error: error,
        settled: error <= def.tolerance,
    }
}
