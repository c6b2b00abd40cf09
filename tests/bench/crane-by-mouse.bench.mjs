// The crane by mouse: the gestures and the time the scripted newcomer needs
// to fold the traditional crane from a fresh sheet, end to end, settles
// included, in Chromium against the production build. Runs the crane
// scenario (tests/e2e/crane/crane.spec.ts, real mouse events through the
// gestures of tests/e2e/support/crane.ts) with CRANE_BENCH_OUT set, which
// makes it write {gestures, ms}. Goal (reported, not enforced): ≤ 40 gestures.
//
// While the scenario cannot finish (a step the engine refuses), this prints
// {"crane_by_mouse": {"error": ..., "gestures": <made before it stopped>}}
// and exits 0: the bench run goes on. Prints one JSON object as its last
// line (the bench contract).

import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const root = join(import.meta.dirname, '..', '..');
const dir = mkdtempSync(join(tmpdir(), 'tsuru-crane-bench-'));
const out = join(dir, 'crane.json');
const goal = { gestures: 40 };
const run = spawnSync(process.execPath, [join(root, 'node_modules', '@playwright', 'test', 'cli.js'), 'test', 'tests/e2e/crane/crane.spec.ts', '--reporter=line'], {
  cwd: root,
  encoding: 'utf8',
  // Its own preview port: Playwright reuses a server already on the port, which may be another checkout's.
  env: { ...process.env, CRANE_BENCH_OUT: out, TSURU_PREVIEW_PORT: process.env.TSURU_PREVIEW_PORT ?? '4319' },
  stdio: ['ignore', 'pipe', 'pipe'],
  maxBuffer: 64 * 1024 * 1024,
});
let result;
if (existsSync(out)) {
  const written = JSON.parse(readFileSync(out, 'utf8'));
  result = written.error
    ? { error: written.error, gestures: written.gestures, perStep: written.perStep }
    : { gestures: written.gestures, ms: written.ms, perStep: written.perStep, goal, withinGoal: written.gestures <= goal.gestures };
  if (!written.error && run.status !== 0) result = { ...result, error: `the crane scenario failed after the crane: exit ${run.status}` };
} else {
  result = { error: `the crane scenario wrote nothing (exit ${run.status})`, output: `${run.stdout ?? ''}${run.stderr ?? ''}`.slice(-1500) };
}
rmSync(dir, { recursive: true, force: true });
console.log(JSON.stringify({ crane_by_mouse: result }));
