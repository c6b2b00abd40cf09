// The Fold tool under load, in Chromium against the production build: a
// model of about 500 faces (a 22 × 22 grid of creases, made through the
// automation API), one face dragged through 90° over one second with real
// mouse events. Reports the main thread's longest task (long tasks, ≥ 50 ms,
// from PerformanceObserver, and the longest gap between animation frames,
// which also sees shorter ones) and how many solved position updates reached
// the screen per second (frames drawn with new positions).
//
// Under SwiftShader (software WebGL, as in CI) frames themselves are slow to
// raster, which bounds the update rate and the frame gaps without any long
// task on the main thread. So the same run also measures, side by side:
// - the baseline: frames per second of the same model drawn on every frame
//   with nothing else going on (the most this machine's WebGL can show);
// - the page's own main-thread work, timed piece by piece (every solver
//   message handled, every frame drawn: web/main-thread-meter.ts), which is
//   what the 16 ms goal is about;
// - the pointer moves Playwright delivered per second (one solver update per
//   move at most).
//
// Goal (reported, not enforced): no main-thread task over 16 ms,
// ≥ 30 solved updates per second. Needs dist/ (scripts/bench.mjs builds it
// first). Prints one JSON object as its last line (the bench contract).

import { launchChromium, startPreview } from '../../scripts/lib/browser.mjs';

const gridLines = 21; // per direction: 22 × 22 = 484 faces
const dragMs = 1000;
const dragSteps = 30;
const goals = { longestTaskMs: 16, solvedUpdatesPerSecond: 30 };

const server = await startPreview();
const browser = await launchChromium();
let result;
try {
  const page = await browser.newPage({ viewport: { width: 1000, height: 700 } });
  await page.goto(server.url);
  await page.waitForFunction(() => typeof window.tsuru?.ready === 'function');
  await page.evaluate(() => window.tsuru.ready());

  // The model: straight creases across the whole sheet, vertical then horizontal.
  await page.evaluate(async (lines) => {
    const t = window.tsuru;
    for (let k = 1; k <= lines; k++) {
      const x = k / (lines + 1);
      await t.debug.apply({ kind: 'splitOrthographic', pointA: [x, -0.5, 1], pointB: [x, 1.5, 1], viewDirection: [0, 0, -1] });
      await t.debug.apply({ kind: 'splitOrthographic', pointA: [-0.5, x, 1], pointB: [1.5, x, 1], viewDirection: [0, 0, -1] });
    }
    await t.ready();
  }, gridLines);
  const faces = await page.evaluate(() => window.tsuru.state().faces);

  // Press the cell just right of the middle line, near its right side: it turns about x = 0.5.
  const cell = 1 / (gridLines + 1);
  const press = [0.5 + cell * 0.8, 0.5 + cell * 0.5];
  await page.evaluate(() => window.tsuru.setTool('fold'));
  const [px, py] = await page.evaluate((p) => window.tsuru.screenOf(p), press);
  await page.mouse.move(px, py);
  await page.mouse.down();
  // A few pixels towards where the cell lands (across x = 0.5): the drag's direction chooses the line.
  await page.mouse.move(px - 16, py, { steps: 4 });
  await page.waitForFunction(() => window.tsuru.tool().state === 'fold.rotating' && !window.tsuru.tool().viewAnimating, undefined, {
    timeout: 60_000,
  });
  const disc = await page.evaluate(() => window.tsuru.tool().disc);
  const { centre: c, start: s, normal: n, radius: r } = disc;
  const t = [n[1] * s[2] - n[2] * s[1], n[2] * s[0] - n[0] * s[2], n[0] * s[1] - n[1] * s[0]];
  const sign = t[2] >= 0 ? 1 : -1;
  const path = [];
  for (let k = 1; k <= dragSteps; k++) {
    const angle = (sign * (Math.PI / 2) * k) / dragSteps;
    path.push(await page.evaluate((w) => window.tsuru.debug.worldToScreen(w), [0, 1, 2].map((i) => c[i] + r * (Math.cos(angle) * s[i] + Math.sin(angle) * t[i]))));
  }

  // The baseline: this model drawn on every frame, nothing else going on.
  const baselineFramesPerSecond = await page.evaluate(() => window.tsuru.debug.renderRate(1000));

  // Start watching the main thread, then drag.
  await page.evaluate(() => {
    window.tsuru.debug.mainThreadWork(); // reset
    window.__moves = 0;
    window.addEventListener('pointermove', () => window.__moves++, { capture: true });
    const w = window;
    w.__bench = { longTasks: [], maxFrameGap: 0, last: performance.now(), running: true, framesAtStart: w.tsuru.debug.positionFramesDrawn(), eventsAtStart: w.tsuru.debug.solverEventCount() };
    new PerformanceObserver((list) => {
      for (const entry of list.getEntries()) w.__bench.longTasks.push(entry.duration);
    }).observe({ type: 'longtask' });
    const tick = (now) => {
      if (!w.__bench.running) return;
      w.__bench.maxFrameGap = Math.max(w.__bench.maxFrameGap, now - w.__bench.last);
      w.__bench.last = now;
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  const started = Date.now();
  for (let k = 0; k < path.length; k++) {
    await page.mouse.move(path[k][0], path[k][1]);
    const due = started + ((k + 1) * dragMs) / dragSteps;
    const wait = due - Date.now();
    if (wait > 0) await new Promise((resolve) => setTimeout(resolve, wait));
  }
  const elapsedMs = Date.now() - started;
  const measured = await page.evaluate(() => {
    const b = window.__bench;
    b.running = false;
    return {
      longTasks: b.longTasks,
      maxFrameGapMs: b.maxFrameGap,
      positionFrames: window.tsuru.debug.positionFramesDrawn() - b.framesAtStart,
      solverEvents: window.tsuru.debug.solverEventCount() - b.eventsAtStart,
      angle: window.tsuru.tool().disc?.angle ?? null,
      work: window.tsuru.debug.mainThreadWork(),
      moves: window.__moves,
    };
  });
  await page.mouse.up();
  await page.evaluate(() => window.tsuru.ready());

  const longestLongTaskMs = measured.longTasks.length ? Math.max(...measured.longTasks) : 0;
  const solvedUpdatesPerSecond = Math.round((measured.positionFrames / elapsedMs) * 1000 * 10) / 10;
  result = {
    faces,
    dragMs: elapsedMs,
    reachedDegrees: measured.angle === null ? null : Math.round((measured.angle * 180) / Math.PI),
    longTasks: measured.longTasks.length,
    longestLongTaskMs: Math.round(longestLongTaskMs),
    longestFrameGapMs: Math.round(measured.maxFrameGapMs),
    longestMainThreadWorkMs: Math.round(measured.work.longestMs * 10) / 10,
    mainThreadWorkPerSecondMs: Math.round((measured.work.totalMs / elapsedMs) * 1000),
    solvedUpdatesPerSecond,
    baselineFramesPerSecond: Math.round(baselineFramesPerSecond * 10) / 10,
    pointerMovesPerSecond: Math.round((measured.moves / elapsedMs) * 1000 * 10) / 10,
    // What the worker posted (positions, models, settles), drawn or not: the solver's side of the rate.
    solverEventsPerSecond: Math.round((measured.solverEvents / elapsedMs) * 1000 * 10) / 10,
    goals,
    withinGoals: {
      // A long task is ≥ 50 ms by definition; the frame gap is what sees a task over 16 ms.
      longestTask: measured.work.longestMs <= goals.longestTaskMs && measured.longTasks.length === 0,
      solvedUpdates: solvedUpdatesPerSecond >= goals.solvedUpdatesPerSecond,
    },
  };
} finally {
  await browser.close();
  await server.close();
}
console.log(JSON.stringify(result));
