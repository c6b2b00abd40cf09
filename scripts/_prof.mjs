import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { runnerImport } from 'vite';
const load = async (path) => (await runnerImport(join(process.cwd(), path), { logLevel: 'silent', configFile: false })).module;
const { Paper, loadSolverSync } = await load('web/solver/paper.ts');
loadSolverSync(readFileSync(join(process.cwd(), 'web', 'solver-wasm', 'solver_bg.wasm')));
function random(seed) { let s = seed >>> 0; return () => { s = (Math.imul(s, 1664525) + 1013904223) >>> 0; return s / 2 ** 32; }; }
// A layered model: folded in half 3 times, then random lines through all layers.
function layered(faces, seed) {
  const paper = new Paper();
  const next = random(seed);
  paper.splitOrthographic([0.5, -1, 5], [0.5, 2, 5], [0, 0, -1]);
  let f = paper.faceAt(0.9, 0.5);
  paper.rotateFace(f, paper.axisForCreasePattern(f, [0.9, 0.5]), Math.PI, 0.1);
  paper.settleFinish?.();
  paper.splitOrthographic([-1, 0.5, 5], [2, 0.5, 5], [0, 0, -1]);
  f = paper.faceAt(0.1, 0.9);
  paper.rotateFace(f, paper.axisForCreasePattern(f, [0.1, 0.9]), Math.PI, 0.1);
  while (paper.faceCount() < faces) {
    const x = 0.05 + 0.4 * next(), y = 0.05 + 0.4 * next(), a = Math.PI * next();
    paper.splitOrthographic([x - 3 * Math.cos(a), y - 3 * Math.sin(a), 5], [x + 3 * Math.cos(a), y + 3 * Math.sin(a), 5], [0, 0, -1]);
  }
  return paper;
}
for (const n of [512, 2048]) {
  const p = layered(n, 3);
  const t = {};
  for (const k of ['positions', 'creasePatternPositions', 'triangles', 'edges', 'edgeSenses', 'edgeFaces', 'foldAngles', 'faceVertices', 'faceNormals', 'faceLayers', 'faceOrders', 'snapshot']) {
    const s = performance.now(); const r = p[k](); t[k] = +(performance.now() - s).toFixed(2); if (k === 'faceOrders') t.orders = r.length / 3;
  }
  console.log(p.faceCount(), JSON.stringify(t));
  p.free();
}
