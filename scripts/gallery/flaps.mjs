// Planning collapses on a flat-folded paper: which faces a fold moves and
// which creases it turns, read from the live model, as the crease-pattern
// segments and target angles of a recorded 'collapse'. This is the script's
// "hands": the recorded operation it produces refers to crease-pattern
// geometry only, like every other.
//
// The model lies in a plane z = const, seen from +z. A fold line is a world
// line in that plane, already creased through the layers it folds. The
// signs of fold angles are the solver's (`halfTurnTowards`, `edgeInLoop`);
// `t` is what ./fold.mjs `loadTsuru` loads.

/** Faces and creases of the paper as plain objects. */
export function readModel(t, paper) {
  const { NO_FACE } = t.solverLimits();
  const cp = paper.creasePatternPositionsF64();
  const pos = paper.positionsF64();
  const layers = paper.faceLayers();
  const faces = [];
  let f = 0;
  for (const view of t.faceLoops(paper.faceVertices())) {
    const loop = Array.from(view);
    const n = loop.length;
    const world = loop.map((v) => [pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]]);
    let nz = 0;
    for (let k = 0; k < n; k++) nz += (world[k][0] - world[(k + 1) % n][0]) * (world[k][1] + world[(k + 1) % n][1]);
    const centre = world.reduce((s, p) => [s[0] + p[0] / n, s[1] + p[1] / n, s[2] + p[2] / n], [0, 0, 0]);
    const cpCentre = loop.reduce((s, v) => [s[0] + cp[2 * v] / n, s[1] + cp[2 * v + 1] / n], [0, 0]);
    faces.push({ face: f, loop, world, centre, cpCentre, up: Math.sign(nz), height: layers[f] * Math.sign(nz) });
    f++;
  }
  const e = paper.edges();
  const ef = paper.edgeFaces();
  const angles = paper.foldAngles();
  const edges = [];
  for (let k = 0; k < e.length / 3; k++) {
    const [a, b] = [e[3 * k], e[3 * k + 1]];
    edges.push({
      edge: k,
      a,
      b,
      faces: [ef[2 * k], ef[2 * k + 1]],
      crease: ef[2 * k + 1] !== NO_FACE,
      cp: [cp[2 * a], cp[2 * a + 1], cp[2 * b], cp[2 * b + 1]],
      world: [[pos[3 * a], pos[3 * a + 1], pos[3 * a + 2]], [pos[3 * b], pos[3 * b + 1], pos[3 * b + 2]]],
      angle: (angles[k] * Math.PI) / 180,
    });
  }
  return { faces, edges };
}

const side = ([a, b], p) => (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);

/**
 * A fold line: a world line (for which side a face is on) and the
 * crease-pattern segments of the crease that made it (for which creases
 * lie on it — exact, where world positions carry spring noise).
 */
export function foldLine(t, world, creaseOp) {
  const segments = [];
  for (let k = 0; k < creaseOp.segments.length; k += 4) segments.push(creaseOp.segments.slice(k, k + 4));
  const on = (s, point) => t.Paper.onSegment(point, s);
  return {
    world,
    holds: (e) => segments.some((s) => on(s, e.cp.slice(0, 2)) && on(s, e.cp.slice(2, 4))),
  };
}

/** Is the point (x, y) inside face f's world outline (seen from +z)? */
export function covers(f, [x, y]) {
  let sign = 0;
  for (let k = 0; k < f.world.length; k++) {
    const c = side([f.world[k], f.world[(k + 1) % f.world.length]], [x, y]);
    if (Math.abs(c) < 1e-12) return false;
    if (sign === 0) sign = Math.sign(c);
    else if (Math.sign(c) !== sign) return false;
  }
  return true;
}

/** The faces over a world point, top first. */
export function stack(model, point) {
  return model.faces.filter((f) => covers(f, point)).sort((a, b) => b.height - a.height);
}

/**
 * The flap a fold along `line` moves: from the seed faces, every face
 * reachable across creases that do not lie on the line. Throws if the flap
 * reaches across the line (the line does not cut it loose).
 */
export function flapOf(model, line, seeds) {
  const sideOf = (f) => Math.sign(side(line.world, f.centre));
  const want = sideOf(model.faces[seeds[0]]);
  const moving = new Set(seeds);
  const queue = [...seeds];
  const byFace = new Map();
  for (const e of model.edges) {
    if (!e.crease) continue;
    for (const f of e.faces) {
      if (!byFace.has(f)) byFace.set(f, []);
      byFace.get(f).push(e);
    }
  }
  while (queue.length) {
    const g = queue.shift();
    for (const e of byFace.get(g) ?? []) {
      if (line.holds(e)) continue;
      const h = e.faces[0] === g ? e.faces[1] : e.faces[0];
      if (moving.has(h)) continue;
      if (sideOf(model.faces[h]) !== want) {
        throw new Error(`the flap reaches across the fold line (face ${h} from ${g})`);
      }
      moving.add(h);
      queue.push(h);
    }
  }
  return moving;
}

/**
 * Targets for folding the flap `moving` over `line`: each crease on the
 * line between the flap and the rest turns by a half turn (folds, or
 * unfolds if it was folded). `towards(e)` gives +1 (rise first) or −1 per
 * crease; for an inside reverse fold `reverse` lists the flap's own creases
 * that turn inside out (their angle flips sign).
 */
export function foldTargets(paper, model, line, moving, towards, reverse = []) {
  const targets = [];
  for (const e of model.edges) {
    if (!e.crease) continue;
    const [m0, m1] = [moving.has(e.faces[0]), moving.has(e.faces[1])];
    if (m0 === m1) continue;
    if (!line.holds(e)) throw new Error(`crease ${e.edge} joins the flap off the line`);
    const folded = Math.abs(e.angle) > Math.PI / 2;
    targets.push({ e, angle: folded ? 0 : paper.halfTurnTowards(e.edge, m0 ? e.faces[0] : e.faces[1], [0, 0, towards(e)]) });
  }
  for (const e of reverse) targets.push({ e, angle: -Math.sign(e.angle) * Math.PI });
  return targets;
}

/**
 * Targets for turning the flap `moving` about `line` as one rigid piece by
 * a world angle: `degrees` towards unfolding (each crease on the line moves
 * that far back towards flat), e.g. 90 to open a flap folded flat halfway.
 */
export function openTargets(paper, model, line, moving, degrees) {
  const [a, b] = line.world;
  const along = [b[0] - a[0], b[1] - a[1]];
  const boundary = model.edges.filter((e) => e.crease && moving.has(e.faces[0]) !== moving.has(e.faces[1]));
  // σ: +1 when the crease runs along the line in its still face's loop.
  const sigma = (e) => {
    const still = moving.has(e.faces[0]) ? e.faces[1] : e.faces[0];
    const forward = paper.edgeInLoop(still, e.edge)?.[0] === e.a;
    const [p, q] = forward ? e.world : [e.world[1], e.world[0]];
    return Math.sign((q[0] - p[0]) * along[0] + (q[1] - p[1]) * along[1]);
  };
  const reference = boundary.find((e) => Math.abs(e.angle) > Math.PI / 2);
  if (!reference) throw new Error('nothing folded on that line to open');
  // A world turn φ about the line changes crease e's angle by −φ·σ(e).
  const phi = Math.sign(reference.angle) * sigma(reference) * ((degrees * Math.PI) / 180);
  const wrap = (x) => (x > Math.PI + 1e-9 ? x - 2 * Math.PI : x < -Math.PI - 1e-9 ? x + 2 * Math.PI : x);
  return boundary.map((e) => ({ e, angle: wrap(e.angle - phi * sigma(e)) }));
}

/** The targets as [x0, y0, x1, y1, degrees] segments, contiguous collinear creases of one angle merged. */
export function segmentsOf(targets) {
  const key = ({ e, angle }) => {
    const [x0, y0, x1, y1] = e.cp;
    let t = Math.atan2(y1 - y0, x1 - x0);
    if (t < 0) t += Math.PI;
    if (t >= Math.PI - 1e-9) t -= Math.PI;
    const offset = -Math.sin(t) * x0 + Math.cos(t) * y0;
    return { t, offset, angle };
  };
  const groups = [];
  for (const target of targets) {
    const k = key(target);
    let group = groups.find((g) => Math.abs(g.t - k.t) < 1e-9 && Math.abs(g.offset - k.offset) < 1e-9 && g.angle === k.angle);
    if (!group) groups.push((group = { ...k, parts: [] }));
    const [x0, y0, x1, y1] = target.e.cp;
    const along = (x, y) => Math.cos(k.t) * x + Math.sin(k.t) * y;
    const [s0, s1] = [along(x0, y0), along(x1, y1)];
    group.parts.push(s0 < s1 ? [s0, s1] : [s1, s0]);
  }
  const out = [];
  for (const g of groups) {
    g.parts.sort((a, b) => a[0] - b[0]);
    const merged = [];
    for (const p of g.parts) {
      const last = merged[merged.length - 1];
      if (last && p[0] <= last[1] + 1e-9) last[1] = Math.max(last[1], p[1]);
      else merged.push([...p]);
    }
    const [c, s] = [Math.cos(g.t), Math.sin(g.t)];
    const point = (u) => [c * u - s * g.offset, s * u + c * g.offset];
    for (const [u0, u1] of merged) out.push([...point(u0), ...point(u1), (g.angle * 180) / Math.PI]);
  }
  return out;
}
