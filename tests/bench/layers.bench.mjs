// The exact layer solver where a person waits for it, solve only (run by
// scripts/bench.mjs): every operation of a log committed as the page does,
// and at each flat state the solve timed cold and as the app runs it, with
// what it learnt at the state before (solver-rs/core/examples/
// layer_times.rs, release build). Logs: the gallery's crane (folded by
// mouse), and a 22 × 22 grid of creases (484 faces) folded in half once.
//
// Each row also counts, over its flat states, the pairs of faces whose
// order was carried over from the state before (neither face moved) and
// those decided anew.
//
// Goals (issue 11): the crane's states ≤ 3 ms each; a re-solve after one
// fold on a model of about 500 faces ≤ 16 ms. The commit's springs,
// snapshots and posting are not in these numbers (see fold-drag for a
// whole gesture).

import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runnerImport } from 'vite';

const root = join(import.meta.dirname, '..', '..');
const { encodeLog } = (await runnerImport(join(root, 'web', 'sequence', 'share-link.ts'), { logLevel: 'silent', configFile: false })).module;

const dir = mkdtempSync(join(tmpdir(), 'tsuru-layers-'));
const crane = JSON.parse(readFileSync(join(root, 'public', 'gallery', 'crane.json'), 'utf8')).steps.map((s) => s.operation);
const n = 22;
const grid = [];
for (let k = 1; k < n; k++) grid.push({ kind: 'crease', segments: gridLine(k / n, true) }, { kind: 'crease', segments: gridLine(k / n, false) });
grid.push({ kind: 'hingeFold', face: [0.5 + 1 / (2 * n), 1 / (2 * n)], axis: [0.5, 1 / (2 * n)], angle: 18000, layers: 'lifted' });

/** One straight crease across the whole sheet, as the segments it cuts (one per face it crosses: a grid line through the lines across it). */
function gridLine(at, vertical) {
  const segments = [];
  for (let j = 0; j < n; j++) {
    const [a, b] = [j / n, (j + 1) / n];
    // Before the lines across it exist it is one segment; the log replays them in order, so the first lines cut one face each.
    segments.push(...(vertical ? [at, a, at, b] : [a, at, b, at]));
  }
  return segments;
}

const files = { crane: join(dir, 'crane.bin'), grid_484_one_fold: join(dir, 'grid.bin') };
writeFileSync(files.crane, encodeLog(crane));
writeFileSync(files.grid_484_one_fold, encodeLog(grid));
const out = execFileSync('cargo', ['run', '--quiet', '--release', '-p', 'tsuru-core', '--example', 'layer_times', files.crane, files.grid_484_one_fold], {
  cwd: join(root, 'solver-rs'),
  encoding: 'utf8',
});
const rows = out.trim().split('\n').map((line) => JSON.parse(line));
const names = Object.keys(files);
const result = Object.fromEntries(rows.map((row, k) => [names[k], row]));
for (const [name, row] of Object.entries(result)) console.error(`${name}: ${row.faces} faces, ${row.states} flat states, warm ${row.warm_ms} ms total (worst ${row.worst_warm_ms} ms, last ${row.last_warm_ms} ms), cold ${row.cold_ms} ms`);
console.log(JSON.stringify({ 'layers.solve_only': result }));
