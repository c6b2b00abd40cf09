// The typed face of the solver's WASM (the crate solver-rs/wasm): a thin
// wrapper over the generated class, as rapier.js has. Points are tuples,
// reports plain objects, errors `PaperError`s with a stable `reason`;
// recorded operations cross as bytes (a log in the share link's binary
// format, see solver-rs/core/src/operation.rs), which web/sequence decodes.
// The worker uses it, and so do the Node tests, benches and scripts.

import init, { initSync, Limits, Paper as RawPaper, Replay as RawReplay } from '../solver-wasm/solver.js';

export type Vec3 = readonly [number, number, number];
export type Point2 = readonly [number, number];

/** What a relaxation did. */
export interface SolveReport {
  iterations: number;
  /** The largest relative spring error of the positions reached. */
  maxError: number;
  /** Converged to the tolerance. */
  settled: boolean;
}

/** How far settling has got since the paper last changed. */
export interface SettleReport {
  /** Solver iterations since the last change. */
  iterations: number;
  /** The largest relative spring error now. */
  maxError: number;
  settled: boolean;
  /** Out of calls without converging: at rest all the same (a replay stops there too). */
  stuck: boolean;
  /** Settled or stuck: nothing to do until the next change. */
  atRest: boolean;
}

/** The rotation in progress. */
export interface RotationAxis {
  /** A point on the axis. */
  origin: Vec3;
  /** Unit direction, from the edge's first vertex to its second. */
  direction: Vec3;
  /** Radians, right-handed about `direction`, relative to the pose at `beginRotation`. */
  angle: number;
}

/** A committed gesture. */
export interface Commit {
  /** Faces split by a fold line, 0 otherwise. */
  facesSplit: number;
  /** What the log records (a log of one operation); null when nothing changed. */
  recorded: Uint8Array | null;
}

/** A line of creases a pressed face can turn about (the faces a turn about it takes: `movingFaces`). */
export interface Hinge {
  /** A crease of the line next to the flap: the rotation's axis runs from its first vertex to its second. */
  edge: number;
  /** The line's extent across the paper, world space. */
  ends: readonly [Vec3, Vec3];
}

/**
 * Which layers a hand fold turns: the pressed flap and the layers on its way
 * (`lifted`), the flap alone, or every layer on its side of the line.
 */
export type Layers = 'lifted' | 'flap' | 'all';

/** A fold line made as paper is precreased, as the viewer sees it: a valley or a mountain crease. */
export type CreaseSense = 'valley' | 'mountain';
const senseCode = (sense: CreaseSense | undefined): number | undefined => (sense === undefined ? undefined : sense === 'valley' ? 1 : -1);
const layerCodes: Record<Layers, number> = { lifted: 0, flap: 1, all: 2 };

/** The compound folds planned as the least motion (solver-rs/core/src/compound_folds.rs), by their engine codes. */
export type CompoundFoldKind = 'petal' | 'openSink' | 'squash' | 'rabbitEar';
const compoundCodes: Record<CompoundFoldKind, number> = { petal: 0, openSink: 1, squash: 2, rabbitEar: 3 };
/** The compound folds the Fold tool makes by one drag about a line: a reverse fold of the tip beyond it, or one of those. */
export type CompoundFold = 'insideReverse' | 'outsideReverse' | CompoundFoldKind;

/**
 * Why the solver refused: `reason` is a short stable code ('bad-snapshot',
 * 'not-there', 'too-thin', 'crease-pattern', 'too-many-faces', 'corrupt',
 * 'invalid', 'rotation-state', 'not-an-axis', 'not-finite', …), the message
 * is for people. A replay's error also names the step that failed.
 */
export class PaperError extends Error {
  constructor(
    readonly reason: string,
    message: string,
    /** The index of the log's operation that failed (replays only). */
    readonly step: number | null = null,
  ) {
    super(message);
    this.name = 'PaperError';
  }
}

/** The constants the solver owns. */
export interface SolverLimits {
  /** An empty face slot in `edgeFaces()`. */
  NO_FACE: number;
  /** A replay that would make more faces stops with an error. */
  MAX_FACES: number;
  /** Most segments a crease pattern from a file may have. */
  MAX_PATTERN_SEGMENTS: number;
  /** The step fold angles are read and recorded to (degrees). */
  ANGLE_STEP_DEGREES: number;
  /** How far a point may lie from a crease-pattern segment and be on it. */
  SEGMENT_TOLERANCE: number;
  /** The log's grid (coordinates in steps of 1/GRID), its squash factor steps, and its bounds. */
  GRID: number;
  FACTOR_STEPS: number;
  MAX_OPERATIONS: number;
  MAX_SEGMENTS: number;
}

let limitsRead: SolverLimits | null = null;

/** The solver's constants (after `loadSolver`/`loadSolverSync`). */
export function solverLimits(): SolverLimits {
  limitsRead ??= {
    NO_FACE: Limits.NO_FACE,
    MAX_FACES: Limits.MAX_FACES,
    MAX_PATTERN_SEGMENTS: Limits.MAX_PATTERN_SEGMENTS,
    ANGLE_STEP_DEGREES: Limits.ANGLE_STEP_DEGREES,
    SEGMENT_TOLERANCE: Limits.SEGMENT_TOLERANCE,
    GRID: Limits.GRID,
    FACTOR_STEPS: Limits.FACTOR_STEPS,
    MAX_OPERATIONS: Limits.MAX_OPERATIONS,
    MAX_SEGMENTS: Limits.MAX_SEGMENTS,
  };
  return limitsRead;
}

/** Instantiates the WASM from its URL (the worker). */
export async function loadSolver(wasmUrl: string | URL): Promise<void> {
  await init({ module_or_path: wasmUrl });
}

/** Instantiates the WASM from its bytes (Node). */
export function loadSolverSync(wasm: BufferSource): void {
  initSync({ module: wasm });
}

/** Runs a call into WASM, turning its errors into `PaperError`s (a panic, a `WebAssembly.RuntimeError`, passes as it is). */
function call<T>(f: () => T): T {
  try {
    return f();
  } catch (error) {
    throw asPaperError(error);
  }
}

function asPaperError(error: unknown): unknown {
  if (error instanceof WebAssembly.RuntimeError || error instanceof PaperError) return error;
  if (error instanceof Error) {
    const { reason, step } = error as Error & { reason?: unknown; step?: unknown };
    return new PaperError(typeof reason === 'string' ? reason : 'error', error.message, typeof step === 'number' ? step : null);
  }
  return new PaperError('error', String(error));
}

/** Reads a wasm-bindgen struct into a plain object and frees it. */
function read<S extends { free(): void }, T>(raw: S, f: (s: S) => T): T {
  try {
    return f(raw);
  } finally {
    raw.free();
  }
}

const solveReport = (raw: { iterations: number; maxError: number; settled: boolean; free(): void }): SolveReport =>
  read(raw, (r) => ({ iterations: r.iterations, maxError: r.maxError, settled: r.settled }));

const settleReport = (raw: ReturnType<RawPaper['settleStep']>): SettleReport =>
  read(raw, (r) => ({ iterations: r.iterations, maxError: r.maxError, settled: r.settled, stuck: r.stuck, atRest: r.atRest }));

const commit = (raw: ReturnType<RawPaper['commitRotate']>): Commit =>
  read(raw, (r) => ({ facesSplit: r.facesSplit, recorded: r.recorded ?? null }));

const f64 = (xs: ArrayLike<number>): Float64Array => (xs instanceof Float64Array ? xs : Float64Array.from(xs));
const vec3 = (p: ArrayLike<number>): Vec3 => [p[0]!, p[1]!, p[2]!];

/**
 * The paper: the sheet, its open gesture and its settling, owned by WASM.
 * Vertices, edges and faces are numeric handles; bulk data comes as flat
 * typed arrays with the strides written on each method. Call `free()`
 * when done.
 */
export class Paper {
  private raw: RawPaper;

  /** The unit square [0,1]² at z = 0, front side facing +z. */
  constructor() {
    this.raw = new RawPaper();
  }

  private static wrap(raw: RawPaper): Paper {
    const paper = Object.create(Paper.prototype) as Paper;
    paper.raw = raw;
    return paper;
  }

  /** Exactly the state of `snapshot()` bytes. */
  static fromSnapshot(bytes: Uint8Array): Paper {
    return Paper.wrap(call(() => RawPaper.fromSnapshot(bytes)));
  }

  /** The unit square creased along a crease pattern (stride 4: x0, y0, x1, y1), unfolded. */
  static fromCreasePattern(segments: ArrayLike<number>): Paper {
    return Paper.wrap(call(() => RawPaper.fromCreasePattern(f64(segments))));
  }

  /** Whether a crease-pattern point lies on a segment [x0, y0, x1, y1] (the solver's one tolerance). */
  static onSegment(point: Point2, segment: ArrayLike<number>): boolean {
    return RawPaper.onSegment(f64(point), f64(segment));
  }

  /** A whole log (its bytes) replayed from a fresh sheet; throws a `PaperError` with the failed `step`. */
  static replay(log: Uint8Array, maxFaces?: number): Paper {
    return Paper.wrap(call(() => RawPaper.replay(log, maxFaces)));
  }

  free(): void {
    this.raw.free();
  }

  // ---------------------------------------------------------------- model

  snapshot(): Uint8Array {
    return this.raw.snapshot();
  }
  faceCount(): number {
    return this.raw.faceCount();
  }
  vertexCount(): number {
    return this.raw.vertexCount();
  }
  edgeCount(): number {
    return this.raw.edgeCount();
  }
  creaseCount(): number {
    return this.raw.creaseCount();
  }
  /** Stride 3, per vertex handle. */
  positions(): Float32Array {
    return this.raw.positions();
  }
  /** Stride 3, the exact positions. */
  positionsF64(): Float64Array {
    return this.raw.positionsF64();
  }
  /** Stride 2, per vertex handle, on the unfolded sheet. */
  creasePatternPositions(): Float32Array {
    return this.raw.creasePatternPositions();
  }
  creasePatternPositionsF64(): Float64Array {
    return this.raw.creasePatternPositionsF64();
  }
  /** Stride 4: a, b, c, face — a fan of each face, counter-clockwise seen from the front. */
  triangles(): Uint32Array {
    return this.raw.triangles();
  }
  /** Stride 3: a, b, kind (0 boundary, 1 flat, 2 mountain, 3 valley). */
  edges(): Uint32Array {
    return this.raw.edges();
  }
  /** Stride 2: the faces of each edge (`NO_FACE`: none). */
  /** One per edge: the sense its crease was made with (1 valley, −1 mountain, from the paper's front; 0 none). */
  edgeSenses(): Int8Array {
    return this.raw.edgeSenses();
  }
  edgeFaces(): Uint32Array {
    return this.raw.edgeFaces();
  }
  /** Per edge, degrees: + valley, − mountain. */
  foldAngles(): Float32Array {
    return this.raw.foldAngles();
  }
  /** [n, v0 … v(n−1), n, …]: read it with `faceLoops` (./model-buffers). */
  faceVertices(): Uint32Array {
    return this.raw.faceVertices();
  }
  /** Stride 3: each face's unit front normal now. */
  faceNormals(): Float32Array {
    return this.raw.faceNormals();
  }
  /** Stride 3: each face's unit front normal, were the vertices at `positions` (stride 3, as `positions()`): a frame shown but not made. */
  faceNormalsOf(positions: Float32Array): Float32Array {
    return call(() => this.raw.faceNormalsOf(positions));
  }
  faceLayers(): Int32Array {
    return this.raw.faceLayers();
  }
  /** Stride 3: FOLD faceOrders [f, g, s]. */
  faceOrders(): Int32Array {
    return this.raw.faceOrders();
  }
  /** The face at a crease-pattern point, or −1. */
  faceAt(u: number, v: number): number {
    return this.raw.faceAt(u, v);
  }
  /** The edge of `face` through a crease-pattern point, or −1. */
  edgeAt(face: number, u: number, v: number): number {
    return this.raw.edgeAt(face, u, v);
  }
  /** The crease-pattern point of a world point on `face`, or null when there is no such face. */
  creasePatternPointOf(face: number, [x, y, z]: Vec3): Point2 | null {
    const p = this.raw.creasePatternPointOf(face, x, y, z);
    return p.length === 2 ? [p[0]!, p[1]!] : null;
  }

  // ---------------------------------------------------------------- springs

  springCount(): number {
    return this.raw.springCount();
  }
  /** Stride 2: the vertices of each spring. */
  springs(): Uint32Array {
    return this.raw.springs();
  }
  springRestLengths(): Float64Array {
    return this.raw.springRestLengths();
  }
  /** For `npm run bench`: `rounds` passes of the solver's innermost loop over the springs, or (`ceiling`) of the same arithmetic as a plain scalar loop. */
  springLoopProbe(rounds: number, ceiling: boolean): number {
    return this.raw.springLoopProbe(rounds, ceiling);
  }
  maxSpringError(): number {
    return this.raw.maxSpringError();
  }
  setPredictFlap(on: boolean): void {
    this.raw.setPredictFlap(on);
  }

  // ---------------------------------------------------------------- split (live, not recorded)

  /** Creases every layer under a fold line seen with an orthographic camera (the line's ends and the view direction); returns the faces split. */
  splitOrthographic(a: Vec3, b: Vec3, view: Vec3): number {
    return call(() => this.raw.splitOrthographic(f64(a), f64(b), f64(view)));
  }
  /** Stride 4: the crease-pattern segments a fold line seen in perspective would crease. */
  previewPerspective(eye: Vec3, rayA: Vec3, rayB: Vec3): Float32Array {
    return call(() => this.raw.previewPerspective(f64(eye), f64(rayA), f64(rayB)));
  }
  previewOrthographic(a: Vec3, b: Vec3, view: Vec3): Float32Array {
    return call(() => this.raw.previewOrthographic(f64(a), f64(b), f64(view)));
  }
  /** Creases along crease-pattern segments (stride 4); returns the faces split. */
  splitCreasePattern(segments: ArrayLike<number>): number {
    return call(() => this.raw.splitCreasePattern(f64(segments)));
  }

  // ---------------------------------------------------------------- sheet

  /** The axis rule: the crease of `face` opposite the world point pressed, or −1. */
  axisFor(face: number, [x, y, z]: Vec3): number {
    return this.raw.axisFor(face, x, y, z);
  }
  axisForCreasePattern(face: number, [u, v]: Point2): number {
    return this.raw.axisForCreasePattern(face, u, v);
  }
  /** Opens a rotation gesture (settling what still settles first). */
  beginRotation(face: number, edge: number): void {
    call(() => this.raw.beginRotation(face, edge));
  }
  /**
   * Radians, right-handed about the edge's first → second vertex, relative
   * to the start. True when the faces' layers changed with it (past a
   * quarter turn the turning faces are drawn at the layers they land on, so
   * that they never meet the stack in one plane).
   */
  setRotation(angle: number): boolean {
    return call(() => this.raw.setRotation(angle));
  }
  /** Whether the rotation in progress has stopped against paper in its way (it turns no further towards it). */
  rotationStopped(): boolean {
    return this.raw.rotationStopped();
  }
  rotationAxis(): RotationAxis | null {
    const raw = this.raw.rotationAxis();
    return raw ? read(raw, (r) => ({ origin: vec3(r.origin), direction: vec3(r.direction), angle: r.angle })) : null;
  }
  /** Back to the state before the rotation gesture; whether one was open. */
  cancelRotation(): boolean {
    return call(() => this.raw.cancelRotation());
  }
  /** A whole fold at once, live and not recorded, in increments of at most `maxStep` radians. */
  rotateFace(face: number, edge: number, angle: number, maxStep: number): SolveReport {
    return solveReport(call(() => this.raw.rotateFace(face, edge, angle, maxStep)));
  }
  /** +1 when a positive `setRotation` of `face` about `edge` first moves its crease-pattern point `at` towards `towards`, −1 otherwise. */
  turnSense(face: number, edge: number, at: Point2, towards: Vec3): number {
    return call(() => this.raw.turnSense(face, edge, f64(at), f64(towards)));
  }
  /** The fold angle (±π) turning `moving` across its crease `edge` by a half turn, first towards `towards`; null if no crease of it. */
  halfTurnTowards(edge: number, moving: number, towards: Vec3): number | null {
    return call(() => this.raw.halfTurnTowards(edge, moving, f64(towards))) ?? null;
  }
  /** `edge` as it runs in `face`'s counter-clockwise loop, [from, to] (the face on its left); null if not an edge of it. */
  edgeInLoop(face: number, edge: number): readonly [number, number] | null {
    const ends = this.raw.edgeInLoop(face, edge);
    return ends.length === 2 ? [ends[0]!, ends[1]!] : null;
  }
  /** Relaxes within a budget to a tolerance. */
  relax(maxIterations: number, tolerance: number): SolveReport {
    return solveReport(this.raw.relax(maxIterations, tolerance));
  }

  // ---------------------------------------------------------------- settling

  /** One call into the solver, counted since the last change (none when at rest). */
  settleStep(): SettleReport {
    return settleReport(this.raw.settleStep());
  }
  /** Settles until at rest, at once. */
  settleFinish(): SettleReport {
    return settleReport(this.raw.settleFinish());
  }
  /** Settles in one go as a replay does between steps; whether it converged. */
  settleFully(): boolean {
    return this.raw.settleFully();
  }
  /** A rotation gesture is open (its states are no restore points). */
  get gestureOpen(): boolean {
    return this.raw.gestureOpen;
  }

  // ---------------------------------------------------------------- recording

  /** Commits a fold line seen in perspective: recorded, the paper back to before, the record applied. */
  commitPerspective(eye: Vec3, rayA: Vec3, rayB: Vec3, sense?: CreaseSense): Commit {
    return commit(call(() => this.raw.commitPerspective(f64(eye), f64(rayA), f64(rayB), senseCode(sense))));
  }
  commitOrthographic(a: Vec3, b: Vec3, view: Vec3, sense?: CreaseSense): Commit {
    return commit(call(() => this.raw.commitOrthographic(f64(a), f64(b), f64(view), senseCode(sense))));
  }
  /** Commits a whole fold of `face` about `edge` by `angle` (the rotation gesture's sense). */
  commitRotate(face: number, edge: number, angle: number): Commit {
    return commit(call(() => this.raw.commitRotate(face, edge, angle)));
  }
  /** Commits a squash towards the plane through `point` perpendicular to `direction`, by `factor` (1 = flat). */
  commitSquash(direction: Vec3, point: Vec3, factor: number): Commit {
    return commit(call(() => this.raw.commitSquash(f64(direction), f64(point), factor)));
  }
  /** Commits a collapse: the creases on segment k (stride 4) to `angles[k]` radians, the face at `face` still. */
  commitCollapse(face: Point2, segments: ArrayLike<number>, angles: ArrayLike<number>): Commit {
    return commit(call(() => this.raw.commitCollapse(f64(face), f64(segments), f64(angles))));
  }
  /** Ends the rotation gesture and commits it; the recorded fold. */
  endRotation(): Uint8Array {
    return call(() => this.raw.endRotation());
  }
  /** The fold `commitRotate` would record, without making it. */
  recordFold(face: number, edge: number, angle: number): Uint8Array {
    return call(() => this.raw.recordFold(face, edge, angle));
  }
  /** The collapses of the precreases that move the world point `press` of `face`: each recorded collapse (bytes) and where it lands the press. */
  planCollapses(face: number, press: Vec3): { operation: Uint8Array; landing: Vec3 }[] {
    return read(call(() => this.raw.planCollapses(face, f64(press))), (plans) => {
      const landings = plans.landings;
      return Array.from({ length: plans.count }, (_, k) => ({ operation: plans.operation(k), landing: vec3(landings.subarray(3 * k, 3 * k + 3)) }));
    });
  }
  /**
   * Plans a compound fold of `face` about its crease `edge`: a reverse fold
   * of the tip beyond the line (inside or outside), or a petal fold, an
   * open sink, a squash fold or a rabbit ear turning the face over it. The operation's bytes.
   */
  planFold(face: number, edge: number, fold: CompoundFold): Uint8Array {
    return call(() => {
      if (fold === 'insideReverse' || fold === 'outsideReverse') return this.raw.planReverseFold(face, edge, fold === 'outsideReverse');
      return this.raw.planCompoundFold(compoundCodes[fold], face, edge);
    });
  }
  /** Commits an operation the solver planned (its bytes), as it is. */
  commitOperation(operation: Uint8Array): Commit {
    return commit(call(() => this.raw.commitOperation(operation)));
  }
  /** Commits turning the model over (half a turn about the vertical line through its middle). */
  commitTurnOver(): Commit {
    return commit(call(() => this.raw.commitTurnOver()));
  }
  /**
   * Commits, as one fold line, the creases a petal fold pressed on `face` at
   * the world point `point` takes first when its flap has none of its own
   * (its kite lines and top line, through every layer); nothing when it has.
   */
  commitPetalLines(face: number, point: Vec3): Commit {
    return commit(call(() => this.raw.commitPetalLines(face, f64(point))));
  }
  /**
   * Commits, as one fold line, the creases a squash fold of `face`'s flap
   * over the line of its crease `edge`, pressed at the world point `point`,
   * takes first when the flap has none (the lines halving the angle between
   * its spine and its hinge, through its own layers); nothing when it has.
   */
  commitSquashLines(face: number, edge: number, point: Vec3): Commit {
    return commit(call(() => this.raw.commitSquashLines(face, edge, f64(point))));
  }
  /**
   * Commits, as one fold line, the creases a rabbit ear pressed on `face` at
   * the world point `point` and dragged towards `towards` takes first when
   * its triangle has none (the ear's spine and the lines halving the angles
   * at the base's ends, through every layer); nothing when it has.
   */
  commitRabbitEarLines(face: number, point: Vec3, towards: Vec3): Commit {
    return commit(call(() => this.raw.commitRabbitEarLines(face, f64(point), f64(towards))));
  }
  /**
   * The lines face `face` can turn about, pressed at the world point
   * `press`, and the index of the one the paper's axis rule names (−1: none);
   * with `own`, the lines of the face's own creases (for a compound fold).
   */
  hinges(face: number, press: Vec3, own = false): { hinges: Hinge[]; preferred: number } {
    return read(call(() => this.raw.hinges(face, f64(press), own)), (raw) => {
      const [edges, ends] = [raw.edges, raw.ends];
      const hinges = Array.from(edges, (edge, k): Hinge => ({
        edge,
        ends: [vec3(ends.subarray(6 * k, 6 * k + 3)), vec3(ends.subarray(6 * k + 3, 6 * k + 6))],
      }));
      return { hinges, preferred: raw.preferred };
    });
  }
  /** The faces that turn with `face` about the line of its hinge crease `edge` (`upward`: towards the viewer). */
  movingFaces(face: number, edge: number, layers: Layers, upward: boolean): Uint32Array {
    return call(() => this.raw.movingFaces(face, edge, layerCodes[layers], upward));
  }
  /** Opens the rotation gesture of those faces (then `setRotation`, `endRotation`: a hinge fold). */
  beginHingeRotation(face: number, edge: number, layers: Layers, upward: boolean): void {
    call(() => this.raw.beginHingeRotation(face, edge, layerCodes[layers], upward));
  }
  /** Opens a rotation gesture for a recorded fold; the angle it turns by. */
  beginFold(operation: Uint8Array): number {
    return call(() => this.raw.beginFold(operation));
  }
  /** Positions (stride 3) `t` of the way through a recorded collapse, without making it. */
  /** Every face's layer once the planned reverse or compound fold (its bytes) is made; null when it cannot be. */
  previewLayers(operation: Uint8Array): Int32Array | null {
    return call(() => this.raw.previewLayers(operation)) ?? null;
  }
  collapseFrame(operation: Uint8Array, t: number): Float32Array {
    return call(() => this.raw.collapseFrame(operation, t));
  }
  /** Applies a recorded operation (a log of one), not settled; the faces split (or made, for a crease pattern). */
  apply(operation: Uint8Array): number {
    return call(() => this.raw.apply(operation));
  }

  /** Panics inside WASM (tests of crash recovery). */
  panicForTesting(): void {
    this.raw.panicForTesting();
  }
}

/** A log replayed one step at a time from a fresh sheet. */
export class LogReplay {
  private readonly raw: RawReplay;

  constructor(log: Uint8Array, maxFaces?: number) {
    this.raw = call(() => new RawReplay(log, maxFaces));
  }

  /** Makes and settles the next step; false when none is left. Throws a `PaperError` naming the step. */
  step(): boolean {
    return call(() => this.raw.step());
  }
  /** The state now (before the first step: the fresh settled sheet). */
  snapshot(): Uint8Array {
    return this.raw.snapshot();
  }
  get done(): number {
    return this.raw.done;
  }
  get total(): number {
    return this.raw.total;
  }
  free(): void {
    this.raw.free();
  }
}
