// Tsuru's layer-order solver and Flat-Folder's own, side by side on
// Flat-Folder's corpus (shared/corpus/flat-folder): each pattern's valid
// orders counted by both in one run, with their times. Tsuru's side is the
// `corpus_layers` example of solver-rs (release build); Flat-Folder's is
// its src/batch.js `process_file`, run here in Node.
//
//   node tests/bench/flat-folder-side-by-side.mjs [NUMBER…]   (e.g. 001 003)
//
// Prints a row per pattern and, as its last line, one JSON object (the
// bench contract): { layers: [{name, faces, tsuru_ms, flat_folder_ms,
// ratio, tsuru_states, flat_folder_states}], total: {…} }. Without numbers
// it runs all 156 patterns, which takes Flat-Folder several minutes.

import { execFileSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const root = join(import.meta.dirname, '..', '..');
const corpus = [join(root, '..', 'shared', 'corpus', 'flat-folder'), process.env.TSURU_CORPUS].find(
  (dir) => dir && existsSync(join(dir, 'instagram_data.csv')),
);
if (!corpus) throw new Error('no corpus: set TSURU_CORPUS to shared/corpus/flat-folder');
const only = process.argv.slice(2);

// Tsuru: one run of the example over the chosen patterns, its table parsed.
const table = execFileSync(
  'cargo',
  ['run', '--quiet', '--release', '-p', 'tsuru-core', '--example', 'corpus_layers', ...only],
  { cwd: join(root, 'solver-rs'), encoding: 'utf8', env: { ...process.env, TSURU_CORPUS: corpus }, maxBuffer: 1 << 26 },
);
const tsuru = new Map();
for (const line of table.split('\n')) {
  const cells = line.trim().split(/\s+/);
  if (cells.length < 10 || !cells[0].endsWith('.fold')) continue;
  const [name, faces, , , , found, setupMs, countMs] = cells;
  tsuru.set(name, { faces: +faces, states: found, ms: +setupMs + +countMs });
}

// Flat-Folder, with the per-component limit its published row used.
const src = (file) => pathToFileURL(join(corpus, 'src', file)).href;
const { BATCH } = await import(src('batch.js'));
const { CON } = await import(src('constraints.js'));
const { NOTE } = await import(src('note.js'));
CON.build();
NOTE.show = false;
const limits = new Map();
const [header, ...rows] = readFileSync(join(corpus, 'instagram_data.csv'), 'utf8').trim().split('\n');
const limitedColumn = header.split(',').indexOf('limited');
for (const row of rows) {
  const cells = row.split(',');
  limits.set(cells[0], cells[limitedColumn] === 'no limit' ? Infinity : +cells[limitedColumn]);
}

const layers = [];
const files = readdirSync(join(corpus, 'examples')).filter((f) => f.endsWith('.fold')).sort();
for (const name of files) {
  const number = name.slice(0, 3);
  if (only.length > 0 && !only.includes(number)) continue;
  const fold = JSON.parse(readFileSync(join(corpus, 'examples', name), 'utf8'));
  fold.number = number;
  const start = performance.now();
  let states;
  try {
    states = String((await BATCH.process_file(fold, limits.get(number) ?? Infinity)).states);
  } catch {
    states = 'error';
  }
  const flatFolderMs = performance.now() - start;
  const ours = tsuru.get(name);
  if (!ours) continue;
  const entry = {
    name,
    faces: ours.faces,
    tsuru_ms: +ours.ms.toFixed(2),
    flat_folder_ms: +flatFolderMs.toFixed(2),
    ratio: +(flatFolderMs / ours.ms).toFixed(1),
    tsuru_states: ours.states,
    flat_folder_states: states,
  };
  layers.push(entry);
  console.log(
    `${name.padEnd(45)} ${String(entry.faces).padStart(5)} tsuru ${entry.tsuru_ms.toFixed(1).padStart(9)} ms  flat-folder ${entry.flat_folder_ms.toFixed(1).padStart(9)} ms  ×${entry.ratio}  ${entry.tsuru_states === states ? 'same count' : `COUNTS DIFFER ${entry.tsuru_states} / ${states}`}`,
  );
}
const tsuruMs = layers.reduce((s, l) => s + l.tsuru_ms, 0);
const flatFolderMs = layers.reduce((s, l) => s + l.flat_folder_ms, 0);
const total = {
  patterns: layers.length,
  same_count: layers.filter((l) => l.tsuru_states === l.flat_folder_states).length,
  tsuru_ms: +tsuruMs.toFixed(1),
  flat_folder_ms: +flatFolderMs.toFixed(1),
  ratio: +(flatFolderMs / tsuruMs).toFixed(1),
};
console.log(JSON.stringify({ layers, total }));
