#!/usr/bin/env node
// `npm run bench`: measures the app and runs every solver benchmark, then
// writes bench-results.json (git-ignored) and prints a short table.
//
// App part (here):
//   - gzip size of the production build's JavaScript and of its WASM;
//   - time from navigation to the first frame with the paper on it, in
//     Debian's Chromium against `vite preview` (median of several loads;
//     read from the app's `tsuru:first-paper-frame` performance mark).
//
// Solver part (tests/bench/): every `tests/bench/*.bench.mjs` is run as its
// own `node` process, from the repository root, with TSURU_WASM_DIR set to the
// generated glue (web/solver-wasm/). It prints one JSON object as the last
// line of its stdout; that object is stored under `benchmarks.<name>` (name =
// file name without `.bench.mjs`). A benchmark that exits non-zero or prints
// no JSON is recorded with an `error` and makes the run exit non-zero.
//
// Goals of the app's size and start: JS ≤ 250 KB gz, WASM ≤ 150 KB gz, first frame ≤ 1 s.
// They are reported, not enforced: timings on a shared 2-core machine vary.

import { spawnSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { basename, join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { repoRoot, wasmOutDir } from './setup.mjs';

const goals = { jsGzipKB: 250, wasmGzipKB: 150, firstPaperFrameMs: 1000 };
const pageLoads = 5;

function gzipKB(files) {
  const bytes = files.reduce((n, file) => n + gzipSync(readFileSync(file), { level: 9 }).length, 0);
  return Math.round((bytes / 1024) * 10) / 10;
}

function buildSizes() {
  const assets = join(repoRoot, 'dist', 'assets');
  const files = readdirSync(assets).map((f) => join(assets, f));
  return {
    jsGzipKB: gzipKB(files.filter((f) => f.endsWith('.js'))),
    wasmGzipKB: gzipKB(files.filter((f) => f.endsWith('.wasm'))),
  };
}

async function firstPaperFrame() {
  const { launchChromium, startPreview } = await import('./lib/browser.mjs');
  const server = await startPreview();
  const browser = await launchChromium();
  const times = [];
  try {
    for (let i = 0; i < pageLoads; i++) {
      // A fresh context each time: no HTTP cache, as a first visit.
      const context = await browser.newContext({ viewport: { width: 1000, height: 700 } });
      const page = await context.newPage();
      await page.goto(server.url);
      const ms = await page.waitForFunction(
        () => performance.getEntriesByName('tsuru:first-paper-frame')[0]?.startTime ?? false,
        undefined,
        { timeout: 30_000 },
      );
      times.push(await ms.jsonValue());
      await context.close();
    }
  } finally {
    await browser.close();
    await server.close();
  }
  times.sort((a, b) => a - b);
  return { firstPaperFrameMs: Math.round(times[Math.floor(times.length / 2)]), samplesMs: times.map(Math.round) };
}

function solverBenchmarks({ wasmDir = wasmOutDir, only = null, suffix = '' } = {}) {
  const dir = join(repoRoot, 'tests', 'bench');
  if (!existsSync(dir)) return {};
  const results = {};
  for (const file of readdirSync(dir).filter((f) => f.endsWith('.bench.mjs')).sort()) {
    const name = basename(file, '.bench.mjs');
    if (only && !only.includes(name)) continue;
    console.log(`[bench] ${name}${suffix}`);
    const run = spawnSync(process.execPath, [join(dir, file)], {
      cwd: repoRoot,
      encoding: 'utf8',
      env: { ...process.env, TSURU_WASM_DIR: wasmDir },
      stdio: ['ignore', 'pipe', 'inherit'],
      maxBuffer: 64 * 1024 * 1024,
    });
    const lastLine = (run.stdout ?? '').trim().split('\n').at(-1) ?? '';
    try {
      if (run.status !== 0) throw new Error(`exited with ${run.status}`);
      results[name + suffix] = JSON.parse(lastLine);
    } catch (error) {
      results[name + suffix] = { error: `${error.message}`, output: (run.stdout ?? '').slice(-2000) };
    }
  }
  return results;
}

/** Least-squares slope of log(value) on log(faces) over the rows that have both. */
function exponent(rows, key) {
  const points = rows.filter((r) => r[key] > 0 && r.faces > 0).map((r) => [Math.log(r.faces), Math.log(r[key])]);
  if (points.length < 2) return null;
  const mx = points.reduce((s, p) => s + p[0], 0) / points.length;
  const my = points.reduce((s, p) => s + p[1], 0) / points.length;
  const sxy = points.reduce((s, p) => s + (p[0] - mx) * (p[1] - my), 0);
  const sxx = points.reduce((s, p) => s + (p[0] - mx) ** 2, 0);
  return Math.round((sxy / sxx) * 100) / 100;
}

/**
 * The user's path at the top of the results, as issue 13 asks: `path` (the
 * worker's calls per size, from user-path), `folds` (folding in half through
 * every layer, against Rabbit Ear's flatFold on the same folds: the only
 * sequence both tools make), `springs` (the springs alone from the same
 * unpredicted start as the paper's integrator, from solver) and `exponents`
 * (fits over the sizes), `inner_loop` (the solver's spring loop against its
 * scalar ceiling, from solver).
 */
function userPathSummary(benchmarks) {
  const userPath = benchmarks['user-path'];
  const settle = benchmarks.solver?.['solver.settle'];
  if (!userPath?.path || !settle) return {};
  const springs = settle.map((row) => ({
    faces: row.faces,
    tsuru_ms: row.wasm_springs_only_ms,
    tsuru_settled: row.wasm_springs_only_settled,
    tsuru_error: row.wasm_springs_only_error,
    reference_ms: row.reference_ms,
    reference_settled: row.reference_settled,
    reference_error: row.reference_error,
  }));
  const simdPath = benchmarks['user-path+simd128']?.path;
  // Per row of the path, the SIMD build's time over the shipped one's (below 1: SIMD is faster).
  const simd = simdPath
    ? userPath.path.map((row, k) => ({
        faces: row.faces,
        model: row.model,
        ...Object.fromEntries(
          ['press_ms', 'frame_ms', 'commit_ms', 'crease_ms', 'undo_ms', 'replay100_ms'].map((key) => [
            key.replace('_ms', '_ratio'),
            simdPath[k] && row[key] > 0 ? Math.round((simdPath[k][key] / row[key]) * 100) / 100 : null,
          ]),
        ),
      }))
    : undefined;
  return {
    path: userPath.path,
    folds: userPath.folds,
    springs,
    // Over the sizes the springs settled at (a row out of time says nothing of growth).
    exponents: { ...userPath.exponents, springs: exponent(springs.filter((row) => row.tsuru_settled), 'tsuru_ms') },
    ...(simd ? { simd } : {}),
    // The solver's innermost loop against the same loop over consecutive ends (from solver).
    ...(benchmarks.solver?.['solver.inner_loop'] ? { inner_loop: benchmarks.solver['solver.inner_loop'] } : {}),
  };
}

// Always measure the current sources.
const build = spawnSync(process.execPath, [join(repoRoot, 'node_modules', 'vite', 'bin', 'vite.js'), 'build'], {
  cwd: repoRoot,
  stdio: 'inherit',
});
if (build.status !== 0) process.exit(1);

const sizes = buildSizes();
const frame = await firstPaperFrame();
const benchmarks = solverBenchmarks();
// The same solver built with WebAssembly SIMD (simd128), its user path
// measured beside the shipped build's in this run (issue 13: SIMD where it
// pays; `simd` at the top: the ratios). Skipped with TSURU_BENCH_SIMD=0.
if (process.env.TSURU_BENCH_SIMD !== '0') {
  const { buildSimdVariant } = await import('./setup.mjs');
  const simdDir = buildSimdVariant();
  Object.assign(benchmarks, solverBenchmarks({ wasmDir: simdDir, only: ['user-path'], suffix: '+simd128' }));
}
const results = {
  date: new Date().toISOString(),
  machine: { cpus: (await import('node:os')).cpus().length, node: process.version },
  app: { ...sizes, ...frame },
  goals,
  withinGoals: {
    jsGzip: sizes.jsGzipKB <= goals.jsGzipKB,
    wasmGzip: sizes.wasmGzipKB <= goals.wasmGzipKB,
    firstPaperFrame: frame.firstPaperFrameMs <= goals.firstPaperFrameMs,
  },
  benchmarks,
  ...userPathSummary(benchmarks),
};
writeFileSync(join(repoRoot, 'bench-results.json'), `${JSON.stringify(results, null, 2)}\n`);

console.log('\nTsuru bench');
console.log(`  JS   ${sizes.jsGzipKB} KB gz     (goal ≤ ${goals.jsGzipKB})`);
console.log(`  WASM ${sizes.wasmGzipKB} KB gz     (goal ≤ ${goals.wasmGzipKB})`);
console.log(`  first frame with paper ${frame.firstPaperFrameMs} ms median of ${pageLoads} (goal ≤ ${goals.firstPaperFrameMs})`);
for (const [name, result] of Object.entries(benchmarks)) {
  console.log(`  ${name}: ${result.error ? `ERROR ${result.error}` : 'ok'}`);
}
console.log('wrote bench-results.json');
process.exit(Object.values(benchmarks).some((r) => r.error) ? 1 : 0);
