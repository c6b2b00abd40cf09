import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { runnerImport } from 'vite';
const load = async (path) => (await runnerImport(join(process.cwd(), path), { logLevel: 'silent', configFile: false })).module;
const { Paper, loadSolverSync } = await load('web/solver/paper.ts');
const { readModelBuffers } = await load('web/solver/model-buffers.ts');
loadSolverSync(readFileSync(join(process.cwd(), 'web', 'solver-wasm', 'solver_bg.wasm')));
function random(seed) { let s = seed >>> 0; return () => { s = (Math.imul(s, 1664525) + 1013904223) >>> 0; return s / 2 ** 32; }; }
const time = (fn) => { const s = performance.now(); const r = fn(); return [performance.now() - s, r]; };
function hingeFold(paper, at, press) {
  const f = paper.faceAt(at[0], at[1]);
  const { hinges, preferred } = paper.hinges(f, press);
  const h = hinges[preferred >= 0 ? preferred : 0];
  paper.beginHingeRotation(f, h.edge, 'all', true);
  for (let k = 1; k <= 18; k++) { paper.setRotation(k * Math.PI / 18); }
  paper.endRotation();
  paper.settleFinish();
}
function layered(faces, seed) {
  const paper = new Paper();
  const next = random(seed);
  paper.commitOrthographic([0.5, -1, 5], [0.5, 2, 5], [0, 0, -1]);
  paper.settleFinish();
  hingeFold(paper, [0.9, 0.5], [0.9, 0.5, 0]);
  paper.commitOrthographic([-1, 0.5, 5], [2, 0.5, 5], [0, 0, -1]);
  paper.settleFinish();
  hingeFold(paper, [0.25, 0.9], [0.25, 0.9, 0]);
  while (paper.faceCount() < faces) {
    const x = 0.05 + 0.4 * next(), y = 0.05 + 0.4 * next(), a = Math.PI * next();
    paper.splitOrthographic([x - 3 * Math.cos(a), y - 3 * Math.sin(a), 5], [x + 3 * Math.cos(a), y + 3 * Math.sin(a), 5], [0, 0, -1]);
  }
  paper.settleFinish();
  return paper;
}
for (const n of (process.argv[2] ?? '512,2048').split(',').map(Number)) {
  const paper = layered(n, 3);
  const r = { faces: paper.faceCount() };
  // press on the top face at a point near the sheet's middle of the folded square
  const pos = paper.positions();
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (let i = 0; i < pos.length; i += 3) { x0 = Math.min(x0, pos[i]); x1 = Math.max(x1, pos[i]); y0 = Math.min(y0, pos[i+1]); y1 = Math.max(y1, pos[i+1]); }
  const press = [x0 + 0.8 * (x1 - x0), y0 + 0.8 * (y1 - y0), 0];
  const face = paper.faceAt(0.4, 0.4);
  [r.hinges_ms] = time(() => paper.hinges(face, paper.positions().length ? press : press));
  const { hinges, preferred } = paper.hinges(face, press);
  const h = hinges[preferred >= 0 ? preferred : 0];
  [r.moving_ms] = time(() => paper.movingFaces(face, h.edge, 'lifted', true));
  [r.begin_ms] = time(() => paper.beginHingeRotation(face, h.edge, 'lifted', true));
  [r.post_model_ms] = time(() => readModelBuffers(paper));
  let frames = [];
  for (let k = 1; k <= 10; k++) {
    const [ms] = time(() => { paper.setRotation(k * Math.PI / 10); paper.settleStep(); paper.positions(); paper.faceNormals(); });
    frames.push(ms);
  }
  r.frame_ms = frames.sort((a, b) => a - b)[5];
  [r.end_ms] = time(() => paper.endRotation());
  [r.post_after_end_ms] = time(() => readModelBuffers(paper));
  [r.snapshot_ms] = time(() => paper.snapshot());
  [r.settle_ms] = time(() => paper.settleFinish());
  const before = paper.snapshot();
  [r.crease_ms] = time(() => paper.commitOrthographic([press[0] - 3, press[1] + 0.1, 5], [press[0] + 3, press[1] - 0.2, 5], [0, 0, -1]));
  [r.post_after_crease_ms] = time(() => readModelBuffers(paper));
  [r.undo_ms] = time(() => { const p = Paper.fromSnapshot(before); readModelBuffers(p); p.free(); });
  console.log(JSON.stringify(Object.fromEntries(Object.entries(r).map(([k, v]) => [k, typeof v === 'number' ? +v.toFixed(2) : v]))));
  paper.free();
}
