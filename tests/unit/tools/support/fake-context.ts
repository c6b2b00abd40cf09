// A ToolContext for driving the tools headless: a camera given as functions,
// a scripted solver whose answers can be held back and released one by one,
// and every sink recorded.

import type { RecordedOperation } from '../../../../web/sequence/recorded-operation';
import type { PaperOperation, Vec3 } from '../../../../web/solver/protocol';
import type { Hinge } from '../../../../web/solver/paper';
import { operationOf } from '../../../../web/sequence/share-link';
import type { FoldLayers } from '../../../../web/sequence/recorded-operation';
import type { Ray } from '../../../../web/tools/rotation-angle';
import type { ScreenGeometry, ScreenPoint } from '../../../../web/tools/snapping';
import type { CommittedGesture, CompoundFold, CreaseGuides, FoldHover, PickHit, RotationDiscView, ToolContext, ToolId } from '../../../../web/tools/tool';

export type SolverCallKind = 'hinges' | 'movingFaces' | 'planFold' | 'planCollapses' | 'previewFold' | 'beginRotation' | 'setRotation' | 'endRotation' | 'cancelRotation' | 'apply';

export interface SolverCall {
  kind: SolverCallKind;
  args: unknown[];
}

interface Held {
  call: SolverCall;
  resolve: () => void;
  reject: (error: Error) => void;
}

/**
 * What the scripted solver records: a crease as the segment of the line's two
 * ends (x, y of the ray origins), a fold with the face and edge handles in
 * place of its crease-pattern points, so that tests can see what was sent.
 */
export function fakeCreaseRecord(operation: PaperOperation): RecordedOperation {
  if (operation.kind !== 'splitOrthographic') return { kind: 'crease', segments: [] };
  return { kind: 'crease', segments: [operation.pointA[0], operation.pointA[1], operation.pointB[0], operation.pointB[1]] };
}

export function fakeFoldRecord(face: number, edge: number, angleRadians: number): RecordedOperation {
  return { kind: 'fold', face: [face, 0], axis: [edge, 0], angle: Math.round((angleRadians * 180 * 100) / Math.PI) };
}

/** The unit square seen from above: world (x, y) → screen (100 + 100x, 300 − 100y); rays go down −z from z = 10. */
export const topView = {
  project: (p: Vec3): ScreenPoint => ({ x: 100 + 100 * p[0], y: 300 - 100 * p[1] }),
  ray: (s: ScreenPoint): Ray => ({ origin: [(s.x - 100) / 100, (300 - s.y) / 100, 10], direction: [0, 0, -1] }),
  viewDirection: (): Vec3 => [0, 0, -1],
};

/** The unit square's corners and sides as the top view shows them. */
export function squareGeometry(): ScreenGeometry {
  const corners: [number, number][] = [
    [0, 0],
    [1, 0],
    [1, 1],
    [0, 1],
  ];
  const vertices = corners.map((cp, id) => ({ id, screen: topView.project([cp[0], cp[1], 0]), creasePattern: cp }));
  const edges = vertices.map((a, id) => {
    const b = vertices[(id + 1) % 4]!;
    return {
      id,
      a: { vertex: a.id, screen: a.screen, creasePattern: a.creasePattern },
      b: { vertex: b.id, screen: b.screen, creasePattern: b.creasePattern },
    };
  });
  return { vertices, edges };
}

export class FakeContext implements ToolContext {
  // --- the camera and the scene, replaceable per test
  projectFn: (world: Vec3) => ScreenPoint = topView.project;
  rayFn: (screen: ScreenPoint) => Ray = topView.ray;
  viewDirectionFn: () => Vec3 = topView.viewDirection;
  pickFn: (screen: ScreenPoint) => PickHit | null = () => null;
  geometry: ScreenGeometry = squareGeometry();
  isPerspective = false;
  edges = new Map<number, readonly [Vec3, Vec3]>();

  // --- the scripted solver
  /** Calls whose kind is listed here wait for release(); the others answer at once. */
  holdKinds = new Set<SolverCallKind>();
  /** The one hinge the scripted solver lists: the line of this crease (−1: none), unless `hingesAnswer` is set. */
  axisAnswer = 0;
  hingesAnswer: { hinges: Hinge[]; preferred: number } | null = null;
  facesSplitAnswer = 1;
  snapshotCounter = 0;
  failKinds = new Set<SolverCallKind>();
  readonly calls: SolverCall[] = [];
  private readonly held: Held[] = [];

  // --- the sinks
  readonly messages: string[] = [];
  readonly guides: (CreaseGuides | null)[] = [];
  readonly discs: (RotationDiscView | null)[] = [];
  readonly commits: { operation: RecordedOperation; snapshot: Uint8Array }[] = [];
  /** The open rotation as the fake solver knows it: face, edge and the last angle set. */
  private rotation = { face: -1, edge: -1, angle: 0 };
  readonly suggestions: ToolId[] = [];
  readonly hovers: (FoldHover | null)[] = [];
  readonly errors: unknown[] = [];

  pick(screen: ScreenPoint): PickHit | null {
    return this.pickFn(screen);
  }
  ray(screen: ScreenPoint): Ray {
    return this.rayFn(screen);
  }
  project(world: Vec3): ScreenPoint {
    return this.projectFn(world);
  }
  visibleGeometry(): ScreenGeometry {
    return this.geometry;
  }
  viewDirection(): Vec3 {
    return this.viewDirectionFn();
  }
  edgeEndpoints(edge: number): readonly [Vec3, Vec3] | null {
    return this.edges.get(edge) ?? null;
  }

  hinges(face: number, world: Vec3): Promise<{ hinges: Hinge[]; preferred: number }> {
    return this.solver('hinges', [face, world], () => {
      if (this.hingesAnswer) return this.hingesAnswer;
      const ends = this.edges.get(this.axisAnswer);
      if (this.axisAnswer < 0 || !ends) return { hinges: [], preferred: -1 };
      return { hinges: [{ edge: this.axisAnswer, ends }], preferred: 0 };
    });
  }
  planFold(face: number, edge: number, kind: CompoundFold): Promise<RecordedOperation> {
    return this.solver('planFold', [face, edge, kind], () => ({
      kind: 'reverseFold' as const,
      face: [face, 0] as const,
      axis: [edge, 0] as const,
      side: kind === 'insideReverse' ? ('inside' as const) : ('outside' as const),
    }));
  }
  /** What the scripted solver plans for a collapse: none unless a test says. */
  collapsesAnswer: { operation: RecordedOperation; landing: Vec3 }[] = [];
  planCollapses(face: number, world: Vec3): Promise<{ operation: RecordedOperation; landing: Vec3 }[]> {
    return this.solver('planCollapses', [face, world], () => this.collapsesAnswer);
  }
  previewFold(operation: RecordedOperation, t: number): Promise<void> {
    return this.solver('previewFold', [operation, t], () => undefined);
  }
  movingFaces(face: number, edge: number, layers: FoldLayers, upward: boolean): Promise<readonly number[]> {
    return this.solver('movingFaces', [face, edge, layers, upward], () => [face]);
  }
  beginRotation(face: number, edge: number, layers: FoldLayers, upward: boolean): Promise<void> {
    return this.solver('beginRotation', [face, edge, layers, upward], () => {
      this.rotation = { face, edge, angle: 0 };
    });
  }
  setRotation(angleRadians: number): Promise<void> {
    // The worker takes requests in order: the angle holds from here, even while the answer is held back.
    this.rotation.angle = angleRadians;
    return this.solver('setRotation', [angleRadians], () => undefined);
  }
  endRotation(): Promise<CommittedGesture> {
    return this.solver('endRotation', [], () => {
      const { face, edge, angle } = this.rotation;
      return { snapshot: this.nextSnapshot(), recorded: fakeFoldRecord(face, edge, angle) };
    });
  }
  cancelRotation(): Promise<void> {
    return this.solver('cancelRotation', [], () => undefined);
  }
  apply(operation: PaperOperation): Promise<{ facesSplit: number; snapshot: Uint8Array; recorded: RecordedOperation | null }> {
    return this.solver('apply', [operation], () => ({
      facesSplit: operation.kind === 'recorded' ? 0 : this.facesSplitAnswer,
      snapshot: this.nextSnapshot(),
      recorded: operation.kind === 'recorded' ? operationOf(operation.operation) : this.facesSplitAnswer > 0 ? fakeCreaseRecord(operation) : null,
    }));
  }

  commit(operation: RecordedOperation, snapshot: Uint8Array): void {
    this.commits.push({ operation, snapshot });
  }
  showGuides(guides: CreaseGuides | null): void {
    this.guides.push(guides);
  }
  showDisc(disc: RotationDiscView | null): void {
    this.discs.push(disc);
  }
  message(text: string): void {
    this.messages.push(text);
  }
  suggestTool(tool: ToolId): void {
    this.suggestions.push(tool);
  }
  showHover(hover: FoldHover | null): void {
    this.hovers.push(hover);
  }
  reportError(error: unknown): void {
    this.errors.push(error);
  }

  // --- test helpers

  /** The kinds of the solver calls made so far, in order. */
  get callKinds(): SolverCallKind[] {
    return this.calls.map((c) => c.kind);
  }

  callsOf(kind: SolverCallKind): SolverCall[] {
    return this.calls.filter((c) => c.kind === kind);
  }

  get lastGuides(): CreaseGuides | null | undefined {
    return this.guides[this.guides.length - 1];
  }

  get lastDisc(): RotationDiscView | null | undefined {
    return this.discs[this.discs.length - 1];
  }

  heldCount(kind?: SolverCallKind): number {
    return this.held.filter((h) => !kind || h.call.kind === kind).length;
  }

  /** Answers the oldest held call (of `kind`, if given); returns the call. */
  release(kind?: SolverCallKind): SolverCall {
    const index = this.held.findIndex((h) => !kind || h.call.kind === kind);
    if (index < 0) throw new Error(`no held ${kind ?? ''} call`);
    const [held] = this.held.splice(index, 1);
    held!.resolve();
    return held!.call;
  }

  private nextSnapshot(): Uint8Array {
    return Uint8Array.of(++this.snapshotCounter);
  }

  private solver<T>(kind: SolverCallKind, args: unknown[], answer: () => T): Promise<T> {
    const call = { kind, args };
    this.calls.push(call);
    if (this.failKinds.has(kind)) return Promise.reject(new Error(`${kind} failed`));
    if (!this.holdKinds.has(kind)) return Promise.resolve(answer());
    return new Promise<T>((resolve, reject) => {
      this.held.push({ call, resolve: () => resolve(answer()), reject });
    });
  }
}

/** Lets every pending promise continuation run. */
export async function flush(): Promise<void> {
  for (let i = 0; i < 10; i++) await Promise.resolve();
}
