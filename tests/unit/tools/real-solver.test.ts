// The tools driving the real solver (WASM, in Node) through a ToolContext
// like the page's: a diagonal crease drawn with both ends snapped to corners,
// the triangle folded over by 180° with the fold tool, then undo and redo
// through the history, bit for bit. The context commits as the worker does,
// by the solver's own commit: the gesture is turned into a recorded
// operation, the paper is put back as it was before the gesture and the
// recorded operation is applied to it.

import { describe, expect, it } from 'vitest';
import { History } from '../../../web/history/history';
import type { Hinge, Paper } from '../../../web/solver/paper';
import type { PaperOperation } from '../../../web/solver/protocol';
import type { FoldLayers, RecordedOperation } from '../../../web/sequence/recorded-operation';
import { operationBytes, operationOf } from '../../../web/sequence/share-link';
import type { Ray } from '../../../web/tools/rotation-angle';
import type { ScreenGeometry, ScreenPoint } from '../../../web/tools/snapping';
import type { CommittedGesture, CompoundFold, CreaseGuides, PickHit, RotationDiscView, ToolContext, ToolId } from '../../../web/tools/tool';
import { ToolManager } from '../../../web/tools/tool-manager';
import { add, cross, dot, normalize, rotateAbout, scale, sub, type Vec3 } from '../../../web/tools/vec3';
import { loadSolver, relaxFully } from '../support/real-wasm';

const PaperClass = loadSolver();

/** An oblique orthographic camera (so that a disc about an axis in the sheet is not edge-on), 200 px per unit. */
const forward = normalize([0.3, 0.5, -1])!;
const right = normalize(cross(forward, [0, 1, 0]))!;
const up = cross(right, forward);

class RealContext implements ToolContext {
  readonly isPerspective = false;
  readonly messages: string[] = [];
  readonly discs: (RotationDiscView | null)[] = [];

  constructor(
    public paper: Paper,
    private readonly onCommit: (operation: RecordedOperation, snapshot: Uint8Array) => void,
  ) {}

  project(p: Vec3): ScreenPoint {
    return { x: 300 + 200 * dot(p, right), y: 300 - 200 * dot(p, up) };
  }
  ray(s: ScreenPoint): Ray {
    const onPlane = add(scale(right, (s.x - 300) / 200), scale(up, (300 - s.y) / 200));
    return { origin: sub(onPlane, scale(forward, 10)), direction: forward };
  }
  viewDirection(): Vec3 {
    return forward;
  }
  private position(v: number): Vec3 {
    const p = this.paper.positionsF64();
    return [p[v * 3]!, p[v * 3 + 1]!, p[v * 3 + 2]!];
  }
  pick(s: ScreenPoint): PickHit | null {
    const { origin, direction } = this.ray(s);
    const triangles = this.paper.triangles();
    const [layers, normals] = [this.paper.faceLayers(), this.paper.faceNormals()];
    let best: { t: number; seen: number; face: number } | null = null;
    for (let i = 0; i < triangles.length; i += 4) {
      const [a, b, c] = [0, 1, 2].map((k) => this.position(triangles[i + k]!)) as [Vec3, Vec3, Vec3];
      // Möller–Trumbore.
      const e1 = sub(b, a);
      const e2 = sub(c, a);
      const p = cross(direction, e2);
      const det = dot(e1, p);
      if (Math.abs(det) < 1e-12) continue;
      const tv = sub(origin, a);
      const u = dot(tv, p) / det;
      const q = cross(tv, e1);
      const v = dot(direction, q) / det;
      const t = dot(e2, q) / det;
      if (u < 0 || v < 0 || u + v > 1 || t < 0) continue;
      // Faces lying in one plane: the one the page draws nearest the eye, the highest layer (as its normal faces).
      const face = triangles[i + 3]!;
      const seen = t - 1e-9 * layers[face]! * Math.sign(normals[face * 3 + 2]!);
      if (!best || seen < best.seen) best = { t, seen, face };
    }
    if (!best) return null;
    const world = add(origin, scale(direction, best.t));
    const cp = this.paper.creasePatternPointOf(best.face, world)!;
    return { face: best.face, world, creasePattern: cp };
  }
  visibleGeometry(): ScreenGeometry {
    const cp = this.paper.creasePatternPositions();
    const n = this.paper.vertexCount();
    const vertices = Array.from({ length: n }, (_, id) => ({
      id,
      screen: this.project(this.position(id)),
      creasePattern: [cp[id * 2]!, cp[id * 2 + 1]!] as const,
    }));
    const edges = this.paper.edges();
    return {
      vertices,
      edges: Array.from({ length: this.paper.edgeCount() }, (_, id) => {
        const [a, b] = [vertices[edges[id * 3]!]!, vertices[edges[id * 3 + 1]!]!];
        return { id, a: { vertex: a.id, screen: a.screen, creasePattern: a.creasePattern }, b: { vertex: b.id, screen: b.screen, creasePattern: b.creasePattern } };
      }),
    };
  }
  edgeEndpoints(edge: number): readonly [Vec3, Vec3] | null {
    const edges = this.paper.edges();
    return edge < this.paper.edgeCount() ? [this.position(edges[edge * 3]!), this.position(edges[edge * 3 + 1]!)] : null;
  }
  async hinges(face: number, w: Vec3, own: boolean): Promise<{ hinges: Hinge[]; preferred: number }> {
    return this.paper.hinges(face, w, own);
  }
  async movingFaces(face: number, edge: number, layers: FoldLayers, upward: boolean): Promise<readonly number[]> {
    return Array.from(this.paper.movingFaces(face, edge, layers, upward));
  }
  async planFold(face: number, edge: number, kind: CompoundFold): Promise<RecordedOperation> {
    return operationOf(this.paper.planFold(face, edge, kind));
  }
  async planCollapses(face: number, world: Vec3): Promise<{ operation: RecordedOperation; landing: Vec3 }[]> {
    return this.paper.planCollapses(face, world).map(({ operation, landing }) => ({ operation: operationOf(operation), landing }));
  }
  async previewFold(operation: RecordedOperation, t: number): Promise<void> {
    this.previews.push(this.paper.collapseFrame(operationBytes(operation), t));
  }
  readonly previews: Float32Array[] = [];
  /** Errors the tools report (none expected unless a test says so). */
  reportError?: (error: unknown) => void;
  async beginRotation(face: number, edge: number, layers: FoldLayers, upward: boolean): Promise<void> {
    this.paper.beginHingeRotation(face, edge, layers, upward);
  }
  async setRotation(angle: number): Promise<void> {
    this.paper.setRotation(angle);
  }
  async endRotation(): Promise<CommittedGesture> {
    const recorded = operationOf(this.paper.endRotation());
    return { snapshot: this.paper.snapshot(), recorded };
  }
  async cancelRotation(): Promise<void> {
    this.paper.cancelRotation();
  }
  async apply(operation: PaperOperation): Promise<{ facesSplit: number; snapshot: Uint8Array; recorded: RecordedOperation | null }> {
    if (operation.kind === 'recorded') {
      const { recorded } = this.paper.commitOperation(operation.operation);
      return { facesSplit: 0, snapshot: this.paper.snapshot(), recorded: recorded && operationOf(recorded) };
    }
    if (operation.kind === 'petalLines' || operation.kind === 'squashLines' || operation.kind === 'rabbitEarLines') {
      const { facesSplit, recorded } =
        operation.kind === 'petalLines'
          ? this.paper.commitPetalLines(operation.face, operation.point)
          : operation.kind === 'squashLines'
            ? this.paper.commitSquashLines(operation.face, operation.edge, operation.point)
            : this.paper.commitRabbitEarLines(operation.face, operation.point, operation.towards);
      return { facesSplit, snapshot: this.paper.snapshot(), recorded: recorded && operationOf(recorded) };
    }
    if (operation.kind !== 'splitOrthographic') throw new Error(`not used here: ${operation.kind}`);
    const { facesSplit, recorded } = this.paper.commitOrthographic(operation.pointA, operation.pointB, operation.viewDirection);
    return { facesSplit, snapshot: this.paper.snapshot(), recorded: recorded && operationOf(recorded) };
  }
  load(snapshot: Uint8Array): void {
    this.paper.free();
    this.paper = PaperClass.fromSnapshot(snapshot);
  }
  commit(operation: RecordedOperation, snapshot: Uint8Array): void {
    this.onCommit(operation, snapshot);
  }
  showGuides(_guides: CreaseGuides | null): void {}
  showDisc(disc: RotationDiscView | null): void {
    this.discs.push(disc);
  }
  message(text: string): void {
    this.messages.push(text);
  }
  suggestTool(_tool: ToolId): void {}
}

/** A paper made by replaying recorded operations, each settled. */
function paperOf(ops: RecordedOperation[]): Paper {
  const paper = new PaperClass();
  for (const op of ops) {
    paper.apply(operationBytes(op));
    paper.settleFully();
  }
  return paper;
}

/** The Fold tool on `paper` where nothing may be committed: its context, the errors it reports, its manager. */
function refusing(paper: Paper): { ctx: RealContext; errors: unknown[]; manager: ToolManager } {
  const ctx = new RealContext(paper, () => {
    throw new Error('nothing should be committed');
  });
  const errors: unknown[] = [];
  ctx.reportError = (error: unknown) => void errors.push(error);
  return { ctx, errors, manager: new ToolManager(ctx, { initialTool: 'fold' }) };
}

/** Presses the world point `press` and drags in eight straight steps to `onto`, the solver answering each. */
async function dragInSteps(manager: ToolManager, ctx: RealContext, press: Vec3, onto: Vec3): Promise<void> {
  manager.pointerDown(ctx.project(press));
  await manager.whenIdle();
  for (let k = 1; k <= 8; k++) {
    manager.pointerMove(ctx.project(add(press, scale(sub(onto, press), k / 8))));
    await manager.whenIdle();
  }
}

describe('the tools on the real solver', () => {
  it('crease the diagonal, fold it over flat, undo and redo bit for bit', async () => {
    const history = new History(new PaperClass().snapshot());
    const ctx = new RealContext(new PaperClass(), (operation, snapshot) => history.commit(operation, snapshot));
    const manager = new ToolManager(ctx);
    const square = ctx.paper.positionsF64().slice();

    // 1. The crease: from near corner (0,0) to near corner (1,1); both ends snap.
    const c00 = ctx.project([0, 0, 0]);
    const c11 = ctx.project([1, 1, 0]);
    manager.pointerDown({ x: c00.x + 4, y: c00.y - 3 });
    manager.pointerMove({ x: (c00.x + c11.x) / 2, y: (c00.y + c11.y) / 2 });
    manager.pointerUp({ x: c11.x - 3, y: c11.y + 5 });
    await manager.whenIdle();
    expect(ctx.messages).toEqual([]);
    expect([ctx.paper.faceCount(), ctx.paper.vertexCount(), ctx.paper.creaseCount()]).toEqual([2, 4, 1]);
    expect(manager.activeTool).toBe('fold');

    // 2. The fold: press the triangle near corner (1,0), drag through a quarter turn to the flat fold.
    const pressed: Vec3 = [0.8, 0.2, 0];
    expect(manager.pointerDown(ctx.project(pressed))).toBe(true);
    await manager.whenIdle();
    expect(manager.state).toBe('fold.rotating');
    const disc = ctx.discs[ctx.discs.length - 1]!;
    const [a, b] = disc.axis;
    // The axis rule picked the diagonal.
    expect(Math.abs(a[0] - a[1])).toBeLessThan(1e-12);
    expect(Math.abs(b[0] - b[1])).toBeLessThan(1e-12);
    const axisDirection = normalize(sub(b, a))!;
    // Turned towards the viewer, as a hand lifts a corner: a valley fold as the viewer sees it.
    const lifts = dot(cross(axisDirection, sub(pressed, a)), forward) < 0;
    const direction = lifts ? axisDirection : scale(axisDirection, -1);
    const turned = (angle: number): Vec3 => add(a, rotateAbout(sub(pressed, a), direction, angle));

    manager.pointerMove(ctx.project(turned(Math.PI / 2)));
    await manager.whenIdle();
    // The face follows the cursor: the corner (1,0) has turned a quarter about the axis, the same way.
    const corner = [0, 1, 2, 3].find((v) => square[v * 3] === 1 && square[v * 3 + 1] === 0)!;
    const expected = add(a, rotateAbout(sub([1, 0, 0], a), direction, Math.PI / 2));
    const p = ctx.paper.positionsF64();
    for (let k = 0; k < 3; k++) expect(p[corner * 3 + k]!).toBeCloseTo(expected[k]!, 9);

    manager.pointerMove(ctx.project(turned(0.75 * Math.PI)));
    manager.pointerMove(ctx.project(turned(Math.PI)));
    manager.pointerUp(ctx.project(turned(Math.PI)));
    await manager.whenIdle();
    expect(history.undoCount).toBe(2);
    const rotate = history.entries[1]!.operation;
    // Recorded in crease-pattern terms: a point of the lower-right triangle, one on the diagonal,
    // 180.00° towards the viewer (a valley fold as seen), the lifted layers.
    expect(rotate).toMatchObject({ kind: 'hingeFold', angle: 18000, layers: 'lifted' });
    if (rotate.kind !== 'hingeFold') throw new Error('not a hinge fold');
    expect(rotate.face[0]).toBeGreaterThan(rotate.face[1]);
    expect(rotate.axis[0]).toBe(rotate.axis[1]);

    relaxFully(ctx.paper);
    const folded = ctx.paper.positionsF64().slice();
    // Flat, with the corner (1,0) now on the corner (0,1).
    for (let v = 0; v < 4; v++) expect(Math.abs(folded[v * 3 + 2]!)).toBeLessThan(1e-9);
    expect(folded[corner * 3]!).toBeCloseTo(0, 9);
    expect(folded[corner * 3 + 1]!).toBeCloseTo(1, 9);
    expect(ctx.paper.maxSpringError()).toBeLessThan(1e-9);
    history.settle(ctx.paper.snapshot());

    // 3. Undo twice to the square, redo twice to the fold: bit-identical each time.
    ctx.load(history.undo()!);
    expect(ctx.paper.faceCount()).toBe(2);
    ctx.load(history.undo()!);
    expect(ctx.paper.faceCount()).toBe(1);
    expect(ctx.paper.positionsF64()).toEqual(square);
    ctx.load(history.redo()!);
    ctx.load(history.redo()!);
    expect(ctx.paper.positionsF64()).toEqual(folded);
    ctx.paper.free();
  });

  it('cancels a rotation with Escape, leaving the paper exactly as it was', async () => {
    const ctx = new RealContext(new PaperClass(), () => {
      throw new Error('nothing should be committed');
    });
    expect(ctx.paper.splitOrthographic([0, 0, 10], [1, 1, 10], [0, 0, -1])).toBe(1);
    const before = ctx.paper.positionsF64().slice();
    const manager = new ToolManager(ctx, { initialTool: 'fold' });
    manager.pointerDown(ctx.project([0.8, 0.2, 0]));
    await manager.whenIdle();
    manager.pointerMove(ctx.project([0.5, 0.5, 0.4]));
    await manager.whenIdle();
    expect(ctx.paper.positionsF64()).not.toEqual(before);
    manager.keyDown({ key: 'Escape' });
    await manager.whenIdle();
    expect(ctx.paper.positionsF64()).toEqual(before);
    ctx.paper.free();
  });

  it('an inside reverse fold by one drag: previewed on the way, made on release, the tip in between the layers', async () => {
    // The square folded along its diagonal, creased through both layers across the point at (1, 1): x + y = 1.6.
    const paper = paperOf([
      { kind: 'crease', segments: [0, 0, 1, 1] },
      { kind: 'hingeFold', face: [0.75, 0.25], axis: [0.5, 0.5], angle: 18000, layers: 'lifted' },
      { kind: 'crease', segments: [0.8, 0.8, 0.6, 1, 0.8, 0.8, 1, 0.6] },
    ]);
    expect(paper.faceCount()).toBe(4);
    const commits: RecordedOperation[] = [];
    const ctx = new RealContext(paper, (operation) => commits.push(operation));
    const manager = new ToolManager(ctx, { initialTool: 'fold' });
    manager.setOption('foldKind', 'insideReverse');
    // Pressed at the tip, dragged straight to where it goes: its mirror image across the line.
    const press: Vec3 = [0.95, 0.97, 0];
    const onto: Vec3 = [0.63, 0.65, 0];
    await dragInSteps(manager, ctx, press, onto);
    expect(manager.state).toBe('fold.compounding');
    // The preview went along, the paper itself untouched by it.
    expect(ctx.previews.length).toBeGreaterThanOrEqual(2);
    expect(ctx.paper.faceCount()).toBe(4);
    manager.pointerUp(ctx.project(onto));
    await manager.whenIdle();
    expect(commits).toHaveLength(1);
    expect(commits[0]).toMatchObject({ kind: 'reverseFold', side: 'inside' });
    relaxFully(ctx.paper);
    const cp = ctx.paper.creasePatternPositionsF64();
    const p = ctx.paper.positionsF64();
    const corner = Array.from({ length: ctx.paper.vertexCount() }, (_, v) => v).find((v) => cp[2 * v] === 1 && cp[2 * v + 1] === 1)!;
    [0.6, 0.6, 0].forEach((x, k) => expect(p[3 * corner + k]!).toBeCloseTo(x, 5));
    ctx.paper.free();
  });

  it('a petal fold pressed on the bare preliminary base: one drag creases its lines (one fold line of the log) and folds it', async () => {
    // The diagonals valley, the midlines mountain, from above; collapsed with the corner (1, 1) onto (0, 0).
    const paper = new PaperClass();
    for (const [a, b, sense] of [[[0, 0], [1, 1], 'valley'], [[1, 0], [0, 1], 'valley'], [[0.5, 0], [0.5, 1], 'mountain'], [[0, 0.5], [1, 0.5], 'mountain']] as const) {
      paper.commitOrthographic([a[0], a[1], 10], [b[0], b[1], 10], [0, 0, -1], sense);
    }
    paper.settleFully();
    const [collapse] = paper.planCollapses(paper.faceAt(0.95, 0.9), [0.95, 0.9, 0]).filter(({ landing }) => Math.hypot(...landing) < 0.15);
    paper.commitOperation(collapse!.operation);
    paper.settleFully();
    const faces = paper.faceCount();
    const commits: RecordedOperation[] = [];
    const ctx = new RealContext(paper, (operation) => commits.push(operation));
    const manager = new ToolManager(ctx, { initialTool: 'fold' });
    manager.setOption('foldKind', 'petal');
    const errors: unknown[] = [];
    ctx.reportError = (error: unknown) => void errors.push(error);
    // The base lies corners at the origin, centre at (½, ½): the bottom corner's flap pressed near it and dragged
    // straight up to where it lands, its mirror image across the top line x + y = ½ + K.
    const K = Math.tan(Math.PI / 8) / 2;
    const press: Vec3 = [0.08, 0.1, 0];
    const onto: Vec3 = [0.5 + K - 0.1, 0.5 + K - 0.08, 0];
    // Pressed and let go where it was: nothing made, not even the lines.
    manager.pointerDown(ctx.project(press));
    await manager.whenIdle();
    manager.pointerUp(ctx.project(press));
    await manager.whenIdle();
    expect(commits).toEqual([]);
    expect(ctx.paper.faceCount()).toBe(faces);
    await dragInSteps(manager, ctx, press, onto);
    // The lines made at the press, the fold previewed along the drag.
    expect(ctx.messages).toEqual([]);
    expect(commits.map((op) => op.kind)).toEqual(['crease']);
    expect(errors.map(String)).toEqual([]);
    expect(manager.state).toBe('fold.compounding');
    expect(ctx.previews.length).toBeGreaterThanOrEqual(2);
    manager.pointerUp(ctx.project(onto));
    await manager.whenIdle();
    // Two steps: the lines (through every layer under them), then the petal fold on them.
    expect(commits.map((op) => op.kind)).toEqual(['crease', 'compoundFold']);
    expect(commits[1]).toMatchObject({ fold: 'petal' });
    expect(ctx.paper.faceCount()).toBeGreaterThan(faces);
    relaxFully(ctx.paper);
    // A corner of the sheet at the diamond's tip.
    const cp = ctx.paper.creasePatternPositionsF64();
    const p = ctx.paper.positionsF64();
    const atTip = Array.from({ length: ctx.paper.vertexCount() }, (_, v) => v)
      .filter((v) => [0, 1].includes(cp[2 * v]!) && [0, 1].includes(cp[2 * v + 1]!))
      .filter((v) => Math.hypot(p[3 * v]! - 0.5 - K, p[3 * v + 1]! - 0.5 - K, p[3 * v + 2]!) < 1e-5);
    expect(atTip).toHaveLength(1);
    ctx.paper.free();
  });

  it('a squash fold dragged across the hinge of the folded triangle: one drag creases its lines in the flap and opens it flat', async () => {
    // The square folded along its diagonal (1, 0)–(0, 1), then along the other (the corner (1, 0) onto (0, 1)):
    // four layers where x < y and x + y < 1, the top flap's spine from the centre to (0, 1).
    const paper = paperOf([
      { kind: 'crease', segments: [1, 0, 0, 1] },
      { kind: 'hingeFold', face: [0.9, 0.9], axis: [0.5, 0.5], angle: 18000, layers: 'lifted' },
      { kind: 'crease', segments: [0, 0, 0.5, 0.5, 1, 1, 0.5, 0.5] },
      { kind: 'hingeFold', face: [0.8, 0.4], axis: [0.75, 0.75], angle: 18000, layers: 'lifted' },
    ]);
    /** Where the vertex at crease-pattern point `cp` of `paper` lies. */
    const at = (paper: Paper, cp: readonly [number, number]): Vec3 => {
      const [c, p] = [paper.creasePatternPositionsF64(), paper.positionsF64()];
      const v = Array.from({ length: paper.vertexCount() }, (_, k) => k).find((k) => Math.hypot(c[2 * k]! - cp[0], c[2 * k + 1]! - cp[1]) < 1e-6)!;
      return [p[3 * v]!, p[3 * v + 1]!, p[3 * v + 2]!];
    };
    expect(at(paper, [1, 0])[1]).toBeCloseTo(1, 6);
    const faces = paper.faceCount();
    const commits: RecordedOperation[] = [];
    const ctx = new RealContext(paper, (operation) => commits.push(operation));
    const errors: unknown[] = [];
    ctx.reportError = (error: unknown) => void errors.push(error);
    const manager = new ToolManager(ctx, { initialTool: 'fold' });
    manager.setOption('foldKind', 'squash');
    // Pressed on the flap near its hinge y = x and dragged straight across it to where that point lands.
    await dragInSteps(manager, ctx, [0.1, 0.3, 0], [0.3, 0.1, 0]);
    expect(ctx.messages).toEqual([]);
    expect(errors.map(String)).toEqual([]);
    // The squash lines made once the line was chosen (in the flap's two layers), the fold previewed along the drag.
    expect(commits.map((op) => op.kind)).toEqual(['crease']);
    expect(commits[0]).toMatchObject({ segments: { length: 8 } });
    expect(manager.state).toBe('fold.compounding');
    manager.pointerUp(ctx.project([0.3, 0.1, 0]));
    await manager.whenIdle();
    expect(commits.map((op) => op.kind)).toEqual(['crease', 'compoundFold']);
    expect(commits[1]).toMatchObject({ fold: 'squash' });
    expect(ctx.paper.faceCount()).toBe(faces + 2);
    relaxFully(ctx.paper);
    // Half a preliminary base: the corners (1, 0) and (0, 0) at the origin, the flap's edges' middles at (½, 0) and (0, ½).
    for (const [cp, world] of [[[1, 0], [0, 0]], [[0, 0], [0, 0]], [[0.5, 0], [0.5, 0]], [[1, 0.5], [0, 0.5]]] as const) {
      const p = at(ctx.paper, cp);
      world.forEach((x, k) => expect(p[k]!).toBeCloseTo(x, 5));
    }
    ctx.paper.free();
  });

  it('a reverse fold of one layer is refused, saying why, and the paper stays', async () => {
    const paper = new PaperClass();
    paper.apply(operationBytes({ kind: 'crease', segments: [0, 0.5, 1, 0.5] }));
    paper.settleFully();
    const before = paper.positionsF64().slice();
    const { ctx, errors, manager } = refusing(paper);
    manager.setOption('foldKind', 'outsideReverse');
    manager.pointerDown(ctx.project([0.5, 0.9, 0]));
    await manager.whenIdle();
    manager.pointerMove(ctx.project([0.5, 0.3, 0]));
    await manager.whenIdle();
    expect(manager.state).toBe('fold.idle');
    expect(String(errors[0])).toMatch(/two layers or more/);
    expect(ctx.paper.positionsF64()).toEqual(before);
    ctx.paper.free();
  });

  it('a rabbit ear dragged on the half square: one drag creases its lines through both layers and lays its legs on the diagonal, the ear flat', async () => {
    // The square folded in half along the diagonal (1, 0)–(0, 1), the corner (1, 1) onto the origin.
    const paper = paperOf([
      { kind: 'crease', segments: [1, 0, 0, 1] },
      { kind: 'hingeFold', face: [0.9, 0.9], axis: [0.5, 0.5], angle: 18000, layers: 'lifted' },
    ]);
    const commits: RecordedOperation[] = [];
    const ctx = new RealContext(paper, (operation) => commits.push(operation));
    const errors: unknown[] = [];
    ctx.reportError = (error: unknown) => void errors.push(error);
    const manager = new ToolManager(ctx, { initialTool: 'fold' });
    manager.setOption('foldKind', 'rabbitEar');
    // Pressed beside the leg along y = 0 and dragged to where that point lands: its mirror across the line
    // halving the angle at (1, 0), from there to the incentre (R, R).
    const R = (2 - Math.SQRT2) / 2;
    const press: Vec3 = [0.5, 0.05, 0];
    const along = normalize([R - 1, R, 0])!;
    const foot = add([1, 0, 0], scale(along, dot(sub(press, [1, 0, 0]), along)));
    const onto = sub(scale(foot, 2), press);
    await dragInSteps(manager, ctx, press, onto);
    expect(errors.map(String)).toEqual([]);
    expect(commits.map((op) => op.kind)).toEqual(['crease']);
    expect(manager.state).toBe('fold.compounding');
    manager.pointerUp(ctx.project(onto));
    await manager.whenIdle();
    expect(commits.map((op) => op.kind)).toEqual(['crease', 'compoundFold']);
    expect(commits[1]).toMatchObject({ fold: 'rabbitEar' });
    relaxFully(ctx.paper);
    // The right angle's corners (both layers) at the ear's tip, on the diagonal at 1 from (1, 0); the corner
    // (0, 1) folded onto (1, 0) over the ear's spine.
    const [cp, p] = [ctx.paper.creasePatternPositionsF64(), ctx.paper.positionsF64()];
    const at = (c: readonly [number, number]): number[] => {
      const v = Array.from({ length: ctx.paper.vertexCount() }, (_, k) => k).find((k) => cp[2 * k] === c[0] && cp[2 * k + 1] === c[1])!;
      return [p[3 * v]!, p[3 * v + 1]!, p[3 * v + 2]!];
    };
    const tip = [1 - Math.SQRT1_2, Math.SQRT1_2, 0];
    for (const [c, world] of [[[0, 0], tip], [[1, 1], tip], [[0, 1], [1, 0, 0]]] as const) world.forEach((x, k) => expect(at(c)[k]!).toBeCloseTo(x, 5));
    ctx.paper.free();
  });

  it('a squash fold of a flap of one layer is refused, saying why, and the paper stays', async () => {
    // The sheet folded in half: its flap has no spine to press onto the hinge.
    const paper = paperOf([
      { kind: 'crease', segments: [0.5, 0, 0.5, 1] },
      { kind: 'hingeFold', face: [0.9, 0.5], axis: [0.5, 0.5], angle: 18000, layers: 'lifted' },
    ]);
    const before = paper.positionsF64().slice();
    const { ctx, errors, manager } = refusing(paper);
    manager.setOption('foldKind', 'squash');
    await dragInSteps(manager, ctx, [0.3, 0.5, 0], [0.7, 0.5, 0]);
    expect(manager.state).toBe('fold.idle');
    expect(String(errors[0])).toMatch(/two layers folded along a spine/);
    expect(ctx.paper.positionsF64()).toEqual(before);
    ctx.paper.free();
  });

  it('a preliminary base collapses from four precreases by one drag of a corner onto the opposite one', async () => {
    const paper = paperOf([
      { kind: 'precrease', segments: [0, 0, 1, 1], sense: 'valley' },
      { kind: 'precrease', segments: [1, 0, 0.5, 0.5, 0.5, 0.5, 0, 1], sense: 'valley' },
      { kind: 'precrease', segments: [0.5, 0, 0.5, 0.5, 0.5, 0.5, 0.5, 1], sense: 'mountain' },
      { kind: 'precrease', segments: [0, 0.5, 0.5, 0.5, 0.5, 0.5, 1, 0.5], sense: 'mountain' },
    ]);
    expect(paper.faceCount()).toBe(8);
    const commits: RecordedOperation[] = [];
    const ctx = new RealContext(paper, (operation) => commits.push(operation));
    const manager = new ToolManager(ctx, { initialTool: 'fold' });
    manager.setOption('foldKind', 'collapse');
    const press: Vec3 = [0.95, 0.9, 0];
    const onto: Vec3 = [0.1, 0.05, 0];
    await dragInSteps(manager, ctx, press, onto);
    expect(manager.state).toBe('fold.compounding');
    manager.pointerUp(ctx.project(onto));
    await manager.whenIdle();
    expect(commits).toHaveLength(1);
    const collapse = commits[0]!;
    expect(collapse.kind).toBe('collapse');
    if (collapse.kind !== 'collapse') throw new Error('not a collapse');
    expect(collapse.angles).toHaveLength(6);
    relaxFully(ctx.paper);
    const cp = ctx.paper.creasePatternPositionsF64();
    const p = ctx.paper.positionsF64();
    for (let v = 0; v < ctx.paper.vertexCount(); v++) {
      const corner = (cp[2 * v] === 0 || cp[2 * v] === 1) && (cp[2 * v + 1] === 0 || cp[2 * v + 1] === 1);
      if (corner) [0, 0, 0].forEach((x, k) => expect(p[3 * v + k]!).toBeCloseTo(x, 6));
    }
    expect(ctx.paper.maxSpringError()).toBeLessThan(1e-6);
    ctx.paper.free();
  });
});
