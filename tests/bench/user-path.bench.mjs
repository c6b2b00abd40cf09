// What a person waits for, through the worker's own calls (run by
// scripts/bench.mjs): the real WASM in Node, each step as the worker's
// request handler makes it — the solver call, the model or positions it
// posts (readModelBuffers), the snapshot it answers with. No page: drawing
// and the message hop are not in these numbers (fold-drag times those, in
// Chromium, at one size).
//
// path: models of about 128 … 16,384 faces that are real folded states —
// flat, and 3D (the same with a strip at each end stood up square) —
// the square folded in half twice (four layers), then lines through every
// layer until it has that many faces — and on each:
//   press_ms     a flap pressed: its hinges, the turn begun (the model posted),
//                nothing asked of this paper before (as a touch presses)
//   press_after_hover_ms  the same press again, as a mouse makes it: the
//                page's hover asked for the same lines of the same paper,
//                whose flaps the worker keeps (hinges::FlapMemo)
//   frame_ms     one drag frame: the turn set, one slice of settling, the
//                positions and normals posted (median of the gesture's frames)
//   commit_ms    release: the turn ended and committed (made again from its
//                record, its layers solved), the model posted, the snapshot
//   crease_ms    a line through every layer across the model's middle
//                committed, posted, snapshot (the flap beyond it is then turned)
//   undo_ms      the state before them loaded from its snapshot and posted
//   replay100_ms a 100-step log (the model's own first steps) replayed
// The flap turn: every layer on the pressed side of that line turned with
// it, by a half turn in 18 frames.
//
// folds: the square folded in half through every layer again and again
// (alternately across x and y), Tsuru's whole path per fold (the line, the
// press, 18 frames, the release, as above) against Rabbit Ear's `flatFold`
// (a dev dependency) of the same line on its graph of the same folded form:
// each fold's milliseconds and their ratio.
//
// exponents: the slope of log(ms) against log(faces) over the path's sizes.
// The first size is made once more before them, unmeasured: the engine's
// code compiled and warm before anything is timed.

import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import { runnerImport } from 'vite';

const load = async (path) => (await runnerImport(join(process.cwd(), path), { logLevel: 'silent', configFile: false })).module;
const { Paper, LogReplay, loadSolverSync } = await load('web/solver/paper.ts');
const { readModelBuffers, faceLoops } = await load('web/solver/model-buffers.ts');
const { encodeLog, readLog } = await load('web/sequence/share-link.ts');
loadSolverSync(readFileSync(join(process.env.TSURU_WASM_DIR ?? join(process.cwd(), 'web', 'solver-wasm'), 'solver_bg.wasm')));
const ear = createRequire(import.meta.url)('rabbit-ear');

const SIZES = (process.env.TSURU_BENCH_PATH_SIZES ?? '128,512,2048,8192,16384').split(',').map(Number);
const SLICE_MS = 12; // the worker's relaxation slice
const FRAMES = 18;
const round = (x) => Number(x.toPrecision(3));
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const time = (run) => {
  const start = performance.now();
  const value = run();
  return [performance.now() - start, value];
};

function random(seed) {
  let s = seed >>> 0;
  return () => {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}

/** The model's extent in world x, y. */
function extent(paper) {
  const p = paper.positions();
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i += 3) {
    x0 = Math.min(x0, p[i]); x1 = Math.max(x1, p[i]);
    y0 = Math.min(y0, p[i + 1]); y1 = Math.max(y1, p[i + 1]);
  }
  return { x0, y0, x1, y1 };
}

/** The top face under a world point (x, y), seen from above, from the posted model. */
function topFaceAt(model, [x, y]) {
  const loops = faceLoops(model.faceVertices);
  let best = -1;
  let height = -Infinity;
  loops.forEach((loop, f) => {
    const n = loop.length;
    let inside = true;
    let sign = 0;
    for (let k = 0; k < n && inside; k++) {
      const a = loop[k], b = loop[(k + 1) % n];
      const [ax, ay, bx, by] = [model.positions[3 * a], model.positions[3 * a + 1], model.positions[3 * b], model.positions[3 * b + 1]];
      const cross = (bx - ax) * (y - ay) - (by - ay) * (x - ax);
      if (Math.abs(cross) < 1e-12) continue;
      if (sign === 0) sign = Math.sign(cross);
      else if (Math.sign(cross) !== sign) inside = false;
    }
    const h = model.faceLayers[f] * Math.sign(model.faceNormals[3 * f + 2] || 1);
    if (inside && h > height) [best, height] = [f, h];
  });
  return best;
}

/**
 * The worker's path of one flap turn: the press (hinges, begin, model
 * posted), `FRAMES` frames to a half turn, the release (end, model posted,
 * snapshot). The hinge: the line through `through` along `direction`.
 */
function turnFlap(paper, press, through, alongX) {
  // The face under the cursor, picked from the model the page already holds (not timed: the page picks it on screen).
  const face = topFaceAt(readModelBuffers(paper), press);
  const onLine = (p) => (alongX ? Math.abs(p[0] - through) : Math.abs(p[1] - through)) < 1e-6;
  const pressOnce = () => {
    const t0 = performance.now();
    const { hinges } = paper.hinges(face, [press[0], press[1], 0]);
    const hinge = hinges.find((h) => onLine(h.ends[0]) && onLine(h.ends[1]));
    if (!hinge) throw new Error(`no hinge on the line ${alongX ? 'x' : 'y'} = ${through}`);
    paper.beginHingeRotation(face, hinge.edge, 'all', true);
    readModelBuffers(paper);
    return performance.now() - t0;
  };
  // First as a touch makes it (nothing asked of this paper before), then
  // again after letting go unturned, as a mouse makes it: the page's hover
  // has asked for the same hinges and moving faces of the same paper.
  const press_ms = pressOnce();
  paper.cancelRotation();
  const press_after_hover_ms = pressOnce();
  const frames = [];
  for (let k = 1; k <= FRAMES; k++) {
    const [ms] = time(() => {
      if (paper.setRotation((k * Math.PI) / FRAMES)) readModelBuffers(paper);
      const start = performance.now();
      let report = paper.settleStep();
      while (!report.atRest && performance.now() - start < SLICE_MS) report = paper.settleStep();
      paper.positions();
      paper.faceNormals();
    });
    frames.push(ms);
  }
  const stopped = paper.rotationStopped();
  const [commit_ms] = time(() => {
    paper.endRotation();
    readModelBuffers(paper);
    paper.snapshot();
  });
  paper.settleFinish();
  return { press_ms, press_after_hover_ms, frame_ms: median(frames), frames_ms: frames.reduce((a, b) => a + b, 0), commit_ms, stopped };
}

/**
 * The line that halves the model across x (`alongX`) or y — its ends `a`,
 * `b` beyond the model, its place `middle` — and a press on the half beyond it.
 */
function halving(paper, alongX) {
  const box = extent(paper);
  const middle = alongX ? 0.5 * (box.x0 + box.x1) : 0.5 * (box.y0 + box.y1);
  const [a, b] = alongX ? [[middle, box.y0 - 0.1], [middle, box.y1 + 0.1]] : [[box.x0 - 0.1, middle], [box.x1 + 0.1, middle]];
  const press = alongX ? [0.5 * (middle + box.x1), 0.5 * (box.y0 + box.y1)] : [0.5 * (box.x0 + box.x1), 0.5 * (middle + box.y1)];
  return { a, b, press, middle };
}

/** A line through every layer, committed as the worker commits it. */
function crease(paper, a, b) {
  return time(() => {
    paper.commitOrthographic([a[0], a[1], 5], [b[0], b[1], 5], [0, 0, -1]);
    readModelBuffers(paper);
    paper.snapshot();
  })[0];
}

const MODELS = {
  flat: 'square folded in half twice, then lines through every layer',
  '3d': 'the same, then a strip at each end stood up square (a 3D state of three flaps)',
};
const pathRows = [];
for (const [run, faces, kind] of [[SIZES[0], 'flat'], ...SIZES.flatMap((n) => [[n, 'flat'], [n, '3d']])].map(([n, k], i) => [i, n, k])) {
  const next = random(7 + faces);
  // Built with the engine's commits, so that its log is real.
  const paper = new Paper();
  const log = [];
  const commit = (operation) => {
    const { recorded } = paper.commitOperation(encodeLog([operation]));
    if (recorded) log.push(...readLog(recorded));
    paper.settleFinish();
  };
  commit({ kind: 'crease', segments: [0.5, 0, 0.5, 1] });
  commit({ kind: 'hingeFold', face: [0.75, 0.5], axis: [0.5, 0.5], angle: 18000, layers: 'all' });
  commit({ kind: 'crease', segments: [0, 0.5, 0.5, 0.5, 0.5, 0.5, 1, 0.5] });
  commit({ kind: 'hingeFold', face: [0.25, 0.75], axis: [0.25, 0.5], angle: -18000, layers: 'all' });
  while (paper.faceCount() < faces) {
    const x = 0.5 * next(), y = 0.5 * next(), angle = Math.PI * next();
    const [dx, dy] = [Math.cos(angle), Math.sin(angle)];
    const { recorded } = paper.commitOrthographic([x - dx, y - dy, 5], [x + dx, y + dy, 5], [0, 0, -1]);
    if (recorded) log.push(...readLog(recorded));
    paper.settleFinish();
  }
  if (kind === '3d') {
    // A strip at each end of the model (x < 0.05, x > 0.45) stood up towards the viewer, every layer.
    for (const x of [0.05, 0.45]) {
      const { recorded } = paper.commitOrthographic([x, -1, 5], [x, 2, 5], [0, 0, -1]);
      if (recorded) log.push(...readLog(recorded));
      paper.settleFinish();
    }
    commit({ kind: 'hingeFold', face: [0.48, 0.25], axis: [0.45, 0.25], angle: 9000, layers: 'all' });
    commit({ kind: 'hingeFold', face: [0.02, 0.25], axis: [0.05, 0.25], angle: -9000, layers: 'all' });
  }
  const before = paper.snapshot();
  // A line through every layer across the model's middle, then the flap beyond it turned over.
  const { a, b, press, middle } = halving(paper, true);
  const crease_ms = crease(paper, a, b);
  const turn = turnFlap(paper, press, middle, true);
  const [undo_ms] = time(() => {
    const restored = Paper.fromSnapshot(before);
    readModelBuffers(restored);
    restored.free();
  });
  const steps = log.slice(0, 100);
  const [replay100_ms] = time(() => {
    const replay = new LogReplay(encodeLog(steps));
    while (replay.step()) replay.snapshot();
    replay.free();
  });
  const row = {
    faces: paper.faceCount(),
    model: MODELS[kind],
    stopped_on_contact: turn.stopped,
    press_ms: round(turn.press_ms),
    press_after_hover_ms: round(turn.press_after_hover_ms),
    frame_ms: round(turn.frame_ms),
    commit_ms: round(turn.commit_ms),
    crease_ms: round(crease_ms),
    undo_ms: round(undo_ms),
    replay100_ms: round(replay100_ms),
    replay_steps: steps.length,
  };
  if (run > 0) pathRows.push(row);
  paper.free();
}

/** Rabbit Ear's graph of the square, folded flat along world lines as Tsuru folds it. */
function rabbitEarFolds(lines) {
  const graph = ear.graph.square();
  return lines.map(({ vector, origin }) => time(() => ear.graph.flatFold(graph, vector, origin, 'V'))[0]);
}

// The square folded in half again and again through every layer.
const foldRows = [];
{
  const paper = new Paper();
  const lines = [];
  const tsuru = [];
  for (let k = 0; k < Number(process.env.TSURU_BENCH_FOLDS ?? 9); k++) {
    const alongX = k % 2 === 0;
    const { a, b, press, middle } = halving(paper, alongX);
    const crease_ms = crease(paper, a, b);
    const turn = turnFlap(paper, press, middle, alongX);
    tsuru.push({ faces: paper.faceCount(), ms: crease_ms + turn.press_ms + turn.frames_ms + turn.commit_ms });
    lines.push({ vector: alongX ? [0, 1] : [1, 0], origin: alongX ? [middle, 0] : [0, middle] });
  }
  paper.free();
  const rabbit = rabbitEarFolds(lines);
  tsuru.forEach(({ faces, ms }, k) =>
    foldRows.push({ fold: k + 1, faces, tsuru_ms: round(ms), rabbit_ear_ms: round(rabbit[k]), ratio: round(rabbit[k] / ms) }),
  );
}

/** Least-squares slope of log(ms) on log(faces). */
function exponent(rows, key) {
  const points = rows.filter((r) => r[key] > 0).map((r) => [Math.log(r.faces), Math.log(r[key])]);
  if (points.length < 2) return null;
  const mx = points.reduce((s, p) => s + p[0], 0) / points.length;
  const my = points.reduce((s, p) => s + p[1], 0) / points.length;
  const sxy = points.reduce((s, p) => s + (p[0] - mx) * (p[1] - my), 0);
  const sxx = points.reduce((s, p) => s + (p[0] - mx) ** 2, 0);
  return round(sxy / sxx);
}
const exponents = Object.fromEntries(['press_ms', 'frame_ms', 'commit_ms', 'crease_ms', 'undo_ms'].map((k) => [k.replace('_ms', ''), exponent(pathRows, k)]));

console.error('\nuser path (the worker\'s calls, real WASM in Node)');
console.table(pathRows);
console.error('folding in half through every layer: Tsuru\'s whole path per fold against Rabbit Ear flatFold');
console.table(foldRows);
console.error('exponents', exponents);
console.log(JSON.stringify({ path: pathRows, folds: foldRows, exponents }));
