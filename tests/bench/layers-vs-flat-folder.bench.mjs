// Tsuru's layer solver beside Flat-Folder's own, in one run (run by
// scripts/bench.mjs): the patterns of Flat-Folder's corpus whose published
// solve took at most 0.1 s (60 of the 156 here; the whole corpus, which
// takes Flat-Folder several minutes, is `node tests/bench/flat-folder-side-
// by-side.mjs`). Each pattern's valid orders counted by both from the same
// file, with their times (Tsuru's: the release example; Flat-Folder's: its
// src/batch.js in Node). The solve only, both sides: the pattern is read
// and folded flat by each before its clock starts. Goal (issue 11): ≥ 10×
// over the set, the same counts.

import { execFileSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

const root = join(import.meta.dirname, '..', '..');
const corpus = [join(root, '..', 'shared', 'corpus', 'flat-folder'), process.env.TSURU_CORPUS].find((dir) => dir && existsSync(join(dir, 'instagram_data.csv')));
if (!corpus) {
  console.log(JSON.stringify({ error: 'no corpus: set TSURU_CORPUS to shared/corpus/flat-folder' }));
  process.exit(0);
}
const present = new Set(readdirSync(join(corpus, 'examples')).map((f) => f.slice(0, 3)));
const [header, ...rows] = readFileSync(join(corpus, 'instagram_data.csv'), 'utf8').trim().split('\n');
const column = (name) => header.split(',').indexOf(name);
const [setup, solve] = [column('setup_sec'), column('solve_sec')];
const quick = rows
  .map((row) => row.split(','))
  .filter((cells) => present.has(cells[0]) && +cells[setup] + +cells[solve] <= 0.1)
  .map((cells) => cells[0]);
const out = execFileSync('node', [join(import.meta.dirname, 'flat-folder-side-by-side.mjs'), ...quick], {
  encoding: 'utf8',
  env: { ...process.env, TSURU_CORPUS: corpus },
  maxBuffer: 1 << 26,
});
const lines = out.trim().split('\n');
console.error(lines.slice(0, -1).join('\n'));
const { layers, total } = JSON.parse(lines.at(-1));
console.log(JSON.stringify({ layers_vs_flat_folder: { total, layers } }));
