#!/usr/bin/env node
// `npm run fuzz` (issue 12; not part of `npm test`): the long fuzzing run.
// Writes fuzz-results.json (git-ignored) with, for each part,
// {tried, ok, refused, panics, hangs, over_tolerance, slowest_ms, peak_mb}:
//
//   sequences  random fold sequences through the engine as the worker drives it
//              (solver-rs/core/examples/fuzz_sequences.rs; 10,000 sequences)
//   snapshots  mutated snapshots of real states decoded and used
//              (solver-rs/core/tests/snapshot_fuzz.rs; 10,000)
//   files      mutated .fold files opened as the page opens them, what opens
//              made by the real WASM (tests/fuzz; 10,000)
//   replays    random sequences shared by link and replayed, bit for bit
//              (tests/fuzz; 1,000)
//
// Sizes can be changed: TSURU_FUZZ_SEQUENCES, _SNAPSHOTS, _FILES, _REPLAYS.
// Exits non-zero when a part panics, hangs or commits a state over tolerance.

import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { repoRoot } from './setup.mjs';

const size = (name, fallback) => process.env[`TSURU_FUZZ_${name}`] ?? String(fallback);
const results = {};

function cargoExample(name, args) {
  const run = spawnSync('cargo', ['run', '--quiet', '--release', '-p', 'tsuru-core', '--example', name, ...args], {
    cwd: join(repoRoot, 'solver-rs'),
    encoding: 'utf8',
    stdio: ['ignore', 'pipe', 'inherit'],
    maxBuffer: 1 << 26,
  });
  const last = run.stdout.trim().split('\n').at(-1);
  if (run.status !== 0 || !last) return { error: `${name} exited ${run.status}` };
  return JSON.parse(last);
}

results.sequences = cargoExample('fuzz_sequences', [size('SEQUENCES', 10_000), '1']);
{
  // The snapshot fuzz is a property test (solver-rs/core/tests/snapshot_fuzz.rs); its tally line is read.
  const run = spawnSync('cargo', ['test', '--quiet', '--release', '-p', 'tsuru-core', '--test', 'snapshot_fuzz', '--', '--nocapture', 'no_mutated_snapshot'], {
    cwd: join(repoRoot, 'solver-rs'),
    encoding: 'utf8',
    env: { ...process.env, TSURU_FUZZ_CASES: size('SNAPSHOTS', 10_000), TSURU_FUZZ_TALLY: '1' },
    maxBuffer: 1 << 26,
  });
  const line = `${run.stdout}\n${run.stderr}`.split('\n').find((l) => l.startsWith('fuzz-result '));
  results.snapshots = line ? JSON.parse(line.slice('fuzz-result '.length)) : { error: `snapshot fuzz exited ${run.status}` };
}

const out = mkdtempSync(join(tmpdir(), 'tsuru-fuzz-'));
const web = spawnSync('npx', ['vitest', 'run', '--config', 'vitest.fuzz.config.ts'], {
  cwd: repoRoot,
  stdio: 'inherit',
  env: { ...process.env, TSURU_FUZZ_OUT: out, TSURU_FUZZ_FILES: size('FILES', 10_000), TSURU_FUZZ_REPLAYS: size('REPLAYS', 1_000) },
});
for (const file of readdirSync(out)) results[file.replace(/\.json$/, '')] = JSON.parse(readFileSync(join(out, file), 'utf8'));
if (web.status !== 0) results.web_error = `vitest exited ${web.status}`;

writeFileSync(join(repoRoot, 'fuzz-results.json'), `${JSON.stringify(results, null, 2)}\n`);
console.log(JSON.stringify(results, null, 2));
const bad = Object.values(results).some((r) => typeof r !== 'object' || r.error || r.panics > 0 || r.hangs > 0 || r.over_tolerance > 0);
process.exit(bad || web.status !== 0 ? 1 : 0);
