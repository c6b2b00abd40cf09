// The paper's spring integrator (Furuta, Mitani, Fukui, eqs. 2–4), in plain
// TypeScript over typed arrays: the baseline the WASM production solver is
// measured against in `npm run bench`.
//
//   Fᵢ = Σⱼ (L/|rᵢⱼ| − 1) rᵢⱼ        k = 1, D = 0, m = 1, g = 0, rᵢⱼ = pᵢ − pⱼ
//   vᵢ ← d (vᵢ + Fᵢ dt / m)           d = 0.2, dt = 1
//   pᵢ ← pᵢ + vᵢ dt
//
// d attenuates the whole velocity: read literally (d scaling only the force,
// explicit Euler) the equations diverge, and semi-implicit Euler without
// attenuation oscillates for thousands of steps. This is the same reading as
// `reference_relax` in solver-rs/core/src/springs.rs.

export interface SpringModel {
  /** Stride 3: x, y, z per vertex; updated in place. */
  positions: Float64Array;
  /** Stride 2: the two vertex indices of each spring. */
  springs: Uint32Array;
  /** One rest length per spring. */
  rest: Float64Array;
  /** One per vertex: true for kinematic vertices, which never move. */
  pinned: Uint8Array;
}

export interface ReferenceDef {
  /** Attenuation d, in [0, 1] (dimensionless). */
  attenuation: number;
  /** Time step (time units). */
  dt: number;
  /** Stop once every spring is within this relative length error. */
  tolerance: number;
  /** Give up after this many steps. */
  maxSteps: number;
  /** Give up after this much wall-clock time (ms); for benchmarks only. */
  maxMilliseconds: number;
}

export const referenceDefaults: ReferenceDef = {
  attenuation: 0.2,
  dt: 1,
  tolerance: 1e-4,
  maxSteps: 10_000_000,
  maxMilliseconds: Number.POSITIVE_INFINITY,
};

export function maxRelativeError(model: SpringModel): number {
  const { positions: p, springs, rest } = model;
  let worst = 0;
  for (let s = 0; s < rest.length; s++) {
    const i = 3 * springs[2 * s]!, j = 3 * springs[2 * s + 1]!;
    const dx = p[i]! - p[j]!, dy = p[i + 1]! - p[j + 1]!, dz = p[i + 2]! - p[j + 2]!;
    const error = Math.abs(Math.hypot(dx, dy, dz) - rest[s]!) / rest[s]!;
    if (error > worst) worst = error;
  }
  return worst;
}

export interface ReferenceReport {
  steps: number;
  maxError: number;
  settled: boolean;
}

export function referenceRelax(model: SpringModel, def: ReferenceDef = referenceDefaults): ReferenceReport {
  const { positions: p, springs, rest, pinned } = model;
  const n = pinned.length;
  const velocity = new Float64Array(3 * n);
  const force = new Float64Array(3 * n);
  const start = performance.now();
  let error = maxRelativeError(model);
  let steps = 0;
  while (error > def.tolerance && steps < def.maxSteps) {
    force.fill(0);
    for (let s = 0; s < rest.length; s++) {
      const i = 3 * springs[2 * s]!, j = 3 * springs[2 * s + 1]!;
      const dx = p[i]! - p[j]!, dy = p[i + 1]! - p[j + 1]!, dz = p[i + 2]! - p[j + 2]!;
      const length = Math.hypot(dx, dy, dz);
      if (length <= 1e-12) continue;
      const k = rest[s]! / length - 1;
      force[i]! += k * dx; force[i + 1]! += k * dy; force[i + 2]! += k * dz;
      force[j]! -= k * dx; force[j + 1]! -= k * dy; force[j + 2]! -= k * dz;
    }
    for (let v = 0; v < n; v++) {
      if (pinned[v]) continue;
      for (let c = 3 * v; c < 3 * v + 3; c++) {
        const v = def.attenuation * (velocity[c]! + force[c]! * def.dt);
        velocity[c] = v;
        p[c]! += v * def.dt;
      }
    }
    steps++;
    error = maxRelativeError(model);
    if ((steps & 255) === 0 && performance.now() - start > def.maxMilliseconds) break;
  }
  return { steps, maxError: error, settled: error <= def.tolerance };
}
