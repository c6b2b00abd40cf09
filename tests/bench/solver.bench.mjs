// Solver benchmarks, run by scripts/bench.mjs: prints a table on
// stderr and one JSON object as the last line of stdout.
//
// - settle: a randomly creased sheet of about 32 / 512 / 2048 faces, one
//   face rotated 90° at once, then the time until every spring is within
//   1e-4: the paper's integrator in plain TypeScript (tests/bench/
//   reference-integrator.ts) against the WASM production solver, as shipped
//   (the hinged flap predicted rigidly) and with the prediction off (the
//   springs alone, from the same start as the reference).
// - tracking: the same models while the face turns 1.5° per frame: solver
//   milliseconds per frame to hold the error ≤ 1e-3.
// - split: one fold line through every layer of a layered model of about
//   1000 faces.
//
// Goals: ratio ≥ 50 at 2048 faces; 512 faces settle ≤ 16 ms; tracking
// ≤ 4 ms per frame at 2048 faces; split ≤ 1 ms at 1000 faces.

import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { runnerImport } from 'vite';

const load = async (path) => (await runnerImport(join(process.cwd(), path), { logLevel: 'silent', configFile: false })).module;
const { Paper, loadSolverSync } = await load('web/solver/paper.ts');
const { faceLoops } = await load('web/solver/model-buffers.ts');
// The module scripts/bench.mjs built (its glue is web/solver-wasm/solver.js, which paper.ts imports).
loadSolverSync(readFileSync(join(process.env.TSURU_WASM_DIR ?? join(process.cwd(), 'web', 'solver-wasm'), 'solver_bg.wasm')));
const { module: reference } = await runnerImport(join(process.cwd(), 'tests', 'bench', 'reference-integrator.ts'), {
  logLevel: 'silent',
  configFile: false,
});

const REFERENCE_BUDGET_MS = Number(process.env.TSURU_BENCH_REFERENCE_MS ?? 20_000);
const SPRINGS_ONLY_BUDGET_MS = 10_000;

function random(seed) {
  let s = seed >>> 0;
  return () => {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}

/** Lines across the whole model, seen from above, until it has `faces` faces. */
function creaseRandomly(paper, faces, seed) {
  const next = random(seed);
  while (paper.faceCount() < faces) {
    const positions = paper.positions();
    let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
    for (let i = 0; i < positions.length; i += 3) {
      x0 = Math.min(x0, positions[i]); x1 = Math.max(x1, positions[i]);
      y0 = Math.min(y0, positions[i + 1]); y1 = Math.max(y1, positions[i + 1]);
    }
    const x = x0 + (x1 - x0) * next(), y = y0 + (y1 - y0) * next(), a = Math.PI * next();
    const dx = 3 * Math.cos(a), dy = 3 * Math.sin(a);
    paper.splitOrthographic([x - dx, y - dy, 5], [x + dx, y + dy, 5], [0, 0, -1]);
  }
  return paper;
}

/** The face at the sheet's corner (0, 0) and its axis for a press there. */
function cornerFold(paper) {
  const face = paper.faceAt(0.001, 0.001);
  return { face, edge: paper.axisForCreasePattern(face, [0, 0]) };
}

function faceVertexList(paper, face) {
  const loop = faceLoops(paper.faceVertices())[face];
  if (!loop) throw new Error(`no face ${face}`);
  return Array.from(loop);
}

/** Relaxes in calls of one iteration until settled or out of time. */
function settle(paper, tolerance, budgetMs) {
  const start = performance.now();
  let result = paper.relax(1, tolerance);
  let iterations = result.iterations;
  while (!result.settled && performance.now() - start < budgetMs) {
    result = paper.relax(1, tolerance);
    iterations += result.iterations;
  }
  return { ms: performance.now() - start, iterations, error: result.maxError, settled: result.settled };
}

const round = (x, digits = 3) => Number(x.toPrecision(digits));

function settleBenchmark(faces, seed) {
  const model = creaseRandomly(new Paper(), faces, seed);
  const bytes = model.snapshot();
  const { face, edge } = cornerFold(model);
  const faceCount = model.faceCount();

  const shipped = Paper.fromSnapshot(bytes);
  const t0 = performance.now();
  shipped.beginRotation(face, edge);
  shipped.setRotation(Math.PI / 2);
  const beginMs = performance.now() - t0;
  const wasm = settle(shipped, 1e-4, SPRINGS_ONLY_BUDGET_MS);
  const wasmMs = beginMs + wasm.ms;

  const springsOnly = Paper.fromSnapshot(bytes);
  springsOnly.setPredictFlap(false);
  springsOnly.beginRotation(face, edge);
  springsOnly.setRotation(Math.PI / 2);
  const alone = settle(springsOnly, 1e-4, SPRINGS_ONLY_BUDGET_MS);

  const start = Paper.fromSnapshot(bytes);
  start.setPredictFlap(false);
  start.beginRotation(face, edge);
  start.setRotation(Math.PI / 2);
  const pinned = new Uint8Array(start.vertexCount());
  for (const v of faceVertexList(start, face)) pinned[v] = 1;
  const springModel = {
    positions: start.positionsF64(),
    springs: start.springs(),
    rest: start.springRestLengths(),
    pinned,
  };
  const t1 = performance.now();
  const ref = reference.referenceRelax(springModel, {
    ...reference.referenceDefaults,
    tolerance: 1e-4,
    maxMilliseconds: REFERENCE_BUDGET_MS,
  });
  const referenceMs = performance.now() - t1;
  for (const p of [model, shipped, springsOnly, start]) p.free();
  return {
    faces: faceCount,
    springs: springModel.rest.length,
    reference_ms: round(referenceMs),
    reference_settled: ref.settled,
    reference_steps: ref.steps,
    reference_error: round(ref.maxError),
    wasm_ms: round(wasmMs),
    wasm_settled: wasm.settled,
    wasm_iterations: wasm.iterations,
    ratio: round(referenceMs / Math.max(wasmMs, 1e-3)),
    ratio_is_lower_bound: !ref.settled,
    wasm_springs_only_ms: round(alone.ms),
    wasm_springs_only_settled: alone.settled,
    wasm_springs_only_error: round(alone.error),
  };
}

function trackingBenchmark(faces, seed, predict) {
  const paper = creaseRandomly(new Paper(), faces, seed);
  paper.setPredictFlap(predict);
  const { face, edge } = cornerFold(paper);
  paper.beginRotation(face, edge);
  const frames = 60;
  let total = 0, worst = 0, iterations = 0, held = true;
  for (let k = 1; k <= frames; k++) {
    const t = performance.now();
    paper.setRotation((k * 1.5 * Math.PI) / 180);
    const result = paper.relax(50, 1e-3);
    const ms = performance.now() - t;
    total += ms; worst = Math.max(worst, ms); iterations += result.iterations;
    held &&= result.settled;
  }
  const springs = paper.springCount();
  paper.free();
  // Cost per solver iteration, per thousand springs: flat across sizes when
  // an iteration's cost grows linearly with the springs.
  const perIteration = iterations > 0 ? (1000 * total) / iterations : null;
  return {
    faces,
    springs,
    predict_flap: predict,
    wasm_ms_per_frame: round(total / frames),
    worst_frame_ms: round(worst),
    iterations_per_frame: round(iterations / frames),
    us_per_iteration_per_kspring: perIteration === null ? null : round(perIteration / (springs / 1000)),
    error_held: held,
  };
}

function splitBenchmark(faces, seed) {
  // Layers first: the square folded in half twice (4 layers), then creased.
  const paper = new Paper();
  paper.splitOrthographic([-1, -1, 5], [2, 2, 5], [0, 0, -1]);
  let f = paper.faceAt(0.1, 0.9);
  paper.rotateFace(f, paper.axisForCreasePattern(f, [0.1, 0.9]), Math.PI, 0.1);
  paper.splitOrthographic([1.5, -0.5, 5], [-0.5, 1.5, 5], [0, 0, -1]);
  f = paper.faceAt(0.9, 0.8);
  paper.rotateFace(f, paper.axisForCreasePattern(f, [0.95, 0.9]), Math.PI, 0.1);
  creaseRandomly(paper, faces, seed);
  const bytes = paper.snapshot();
  const next = random(seed + 1);
  const times = [];
  let split = 0;
  for (let k = 0; k < 15; k++) {
    const copy = Paper.fromSnapshot(bytes);
    const a = Math.PI * next(), x = 0.25 + 0.3 * next(), y = 0.25 + 0.3 * next();
    const t = performance.now();
    split = copy.splitOrthographic([x - 3 * Math.cos(a), y - 3 * Math.sin(a), 5], [x + 3 * Math.cos(a), y + 3 * Math.sin(a), 5], [0, 0, -1]);
    times.push(performance.now() - t);
    copy.free();
  }
  times.sort((p, q) => p - q);
  const result = { faces: paper.faceCount(), faces_split: split, ms: round(times[Math.floor(times.length / 2)]) };
  paper.free();
  return result;
}

/**
 * The solver's innermost loop (ap += JᵀJ p over the springs, once per
 * conjugate-gradient step) against its scalar ceiling: the same loop and
 * arithmetic over as many springs whose ends are consecutive vertices (no
 * scattered reads and writes), in the same WASM module, interleaved:
 * springs per microsecond, best of five. (A version with each coordinate
 * in an array of its own was slower than the solver's: not a ceiling.)
 */
function innerLoopBenchmark(faces, seed) {
  const paper = creaseRandomly(new Paper(), faces, seed);
  const [springs, made] = [paper.springCount(), paper.faceCount()];
  const rounds = Math.max(10, Math.round(2e6 / springs));
  const rate = (ceiling) => {
    const t = performance.now();
    paper.springLoopProbe(rounds, ceiling);
    return (springs * rounds) / ((performance.now() - t) * 1000);
  };
  rate(false); rate(true); // compiled and warm
  let solver = 0, ceiling = 0;
  for (let k = 0; k < 5; k++) {
    solver = Math.max(solver, rate(false));
    ceiling = Math.max(ceiling, rate(true));
  }
  paper.free();
  return { faces: made, springs, solver_springs_per_us: round(solver), scalar_ceiling_springs_per_us: round(ceiling), ratio: round(solver / ceiling) };
}

const settleResults = [32, 512, 2048].map((faces, k) => settleBenchmark(faces, 7 + k));
const innerLoopResults = [512, 2048].map((faces, k) => innerLoopBenchmark(faces, 8 + k));
const trackingResults = [32, 512, 2048].flatMap((faces, k) => [trackingBenchmark(faces, 7 + k, true), trackingBenchmark(faces, 7 + k, false)]);
const splitResult = splitBenchmark(1000, 99);

console.error('\nsolver.settle (90° at once, to error ≤ 1e-4)');
console.table(settleResults);
console.error('solver.tracking (1.5° per frame, error ≤ 1e-3)');
console.table(trackingResults);
console.error('split (one line through every layer)');
console.table([splitResult]);
console.error('solver.inner_loop (the solver\'s spring loop against a plain scalar loop of the same arithmetic)');
console.table(innerLoopResults);
console.log(JSON.stringify({ 'solver.settle': settleResults, 'solver.tracking': trackingResults, 'solver.inner_loop': innerLoopResults, split: splitResult }));
