// The base of the tools: a small state machine (tldraw style, one state per
// file) driven by pointer and key events, talking to the world only through an
// injected ToolContext, so that the same code runs in the page and headless in
// unit tests.
//
// Pointer rules, shared by every tool: only the primary button of the primary
// pointer starts a gesture; from then on only that pointer (by pointerId) is
// followed until it goes up or is cancelled. Escape cancels the gesture in
// progress and leaves the paper as it was.
//
// Wiring (web/interaction/ does it for the page): pointer events go to the
// ToolManager in CSS pixels relative to the canvas; when `pointerDown`
// returns true the page captures the pointer, when it returns false (a press
// off the paper, a second finger) the camera controls may have it;
// `pointercancel` and `lostpointercapture` become `pointerCancel`. Keys go to
// `keyDown`/`keyUp`, so that Escape and the snap-off modifier work while the
// mouse stays still.

import type { RecordedOperation } from '../sequence/recorded-operation';
import type { PaperOperation } from '../solver/protocol';
import type { FoldLayers } from '../sequence/recorded-operation';
import type { CompoundFold, CreaseSense, Hinge } from '../solver/paper';
import type { Disc, Ray } from './rotation-angle';
import type { ScreenGeometry, ScreenPoint, SnapResult, Vec2 } from './snapping';
import type { Vec3 } from './vec3';

export type ToolId = 'crease' | 'fold';

/** What the page passes in; everything but x and y has the Pointer Events default. */
export interface ToolPointerInput {
  /** CSS pixels, relative to the canvas. */
  x: number;
  y: number;
  /** 0 is the primary (left) button. */
  button?: number;
  pointerId?: number;
  isPrimary?: boolean;
  pointerType?: string;
  shiftKey?: boolean;
  altKey?: boolean;
  ctrlKey?: boolean;
  metaKey?: boolean;
}

export type ToolPointerEvent = Required<ToolPointerInput>;

export interface ToolKeyEvent {
  key: string;
  code?: string;
  shiftKey?: boolean;
  altKey?: boolean;
  ctrlKey?: boolean;
  metaKey?: boolean;
}

export type Modifier = 'altKey' | 'shiftKey' | 'ctrlKey' | 'metaKey';

const modifierKeys: Record<Modifier, string> = { altKey: 'Alt', shiftKey: 'Shift', ctrlKey: 'Control', metaKey: 'Meta' };

export function normalisePointer(input: ToolPointerInput): ToolPointerEvent {
  return {
    x: input.x,
    y: input.y,
    button: input.button ?? 0,
    pointerId: input.pointerId ?? 1,
    isPrimary: input.isPrimary ?? true,
    pointerType: input.pointerType ?? 'mouse',
    shiftKey: input.shiftKey ?? false,
    altKey: input.altKey ?? false,
    ctrlKey: input.ctrlKey ?? false,
    metaKey: input.metaKey ?? false,
  };
}

/** The topmost face under a screen point. */
export interface PickHit {
  face: number;
  world: Vec3;
  creasePattern: Vec2;
}

/** What the crease tool shows while a line is drawn (null hides it). */
export interface CreaseGuides {
  /** The rubber band, both ends snapped; null before the drag starts. */
  line: { from: ScreenPoint; to: ScreenPoint } | null;
  /** The start's snap, while drawing. */
  start: SnapResult | null;
  /** The snap under the cursor (the line's end while drawing, the hover point before). */
  cursor: SnapResult;
  /** The split the line would make if released now (for a crease-pattern preview); null if it would do nothing. */
  operation: PaperOperation | null;
}

/** What the solver answers when a gesture is closed. */
export interface CommittedGesture {
  snapshot: Uint8Array;
  recorded: RecordedOperation;
}

/** What the fold tool shows during a rotation (null hides it). */
export interface RotationDiscView extends Disc {
  face: number;
  edge: number;
  /** The axis: the crease's two ends, world space, first vertex first. */
  axis: readonly [Vec3, Vec3];
  /** The angle applied, radians (after snapping). */
  angle: number;
  /** Degrees snapped to, or null. */
  snappedTo: number | null;
  /** "90°", "−45°". */
  label: string;
  /** Where the cursor meets the disc's plane, when it does. */
  cursor: Vec3 | null;
}

/**
 * The world as the tools see it. Screen points are CSS pixels relative to the
 * canvas. The solver calls mirror the worker protocol; requests are answered
 * in the order they are made (the worker is one FIFO queue), which the tools
 * rely on.
 */
export interface ToolContext {
  /** The topmost face under a screen point, or null. */
  pick(screen: ScreenPoint): PickHit | null;
  /** The camera ray through a screen point. Under perspective the origin must be the eye (the same for every point). */
  ray(screen: ScreenPoint): Ray;
  project(world: Vec3): ScreenPoint;
  /**
   * The visible (topmost) vertices and edges, projected, for snapping. Each
   * edge end carries its vertex id (matching a vertex of the list), its
   * crease-pattern point and its clip-space `w`, so that the 1/2, 1/4 and 1/3
   * points are true fractions of the paper's edge, not of its length on screen.
   */
  visibleGeometry(): ScreenGeometry;
  /** The camera's forward direction (unit), world space. */
  viewDirection(): Vec3;
  readonly isPerspective: boolean;
  /**
   * The current world positions of an edge's first and second vertex: the
   * angle sent to `setRotation` is right-handed about first → second.
   */
  edgeEndpoints(edge: number): readonly [Vec3, Vec3] | null;

  /**
   * The lines of creases the pressed face can turn about, each with its
   * flap, and which of them the paper's axis rule names (the line of the
   * face's crease opposite the press; −1: none). With `own`, the lines of the
   * face's own creases, each with the face alone (a compound fold turns the
   * face over one, the paper round it following as it must).
   */
  hinges(face: number, world: Vec3, own: boolean): Promise<{ hinges: Hinge[]; preferred: number }>;
  /**
   * Opens the rotation of the flap of `face` about the line of its hinge
   * crease `edge`, with the layers `layers` takes along, folding towards the
   * viewer (`upward`) or behind.
   */
  beginRotation(face: number, edge: number, layers: FoldLayers, upward: boolean): Promise<void>;
  /**
   * Plans a compound fold of the tip of `face`'s flap beyond the line of its
   * hinge crease `edge` (a reverse fold, inside or outside): the operation to
   * preview and commit; throws, saying why, when it cannot be made there.
   */
  planFold(face: number, edge: number, kind: CompoundFold): Promise<RecordedOperation>;
  /** The collapses of the sheet's precreases that move the pressed point, and where each lands it. */
  planCollapses(face: number, world: Vec3): Promise<{ operation: RecordedOperation; landing: Vec3 }[]>;
  /** Shows the paper `t` (0–1) of the way through a planned compound fold, without making it (t = 0: as it is). */
  previewFold(operation: RecordedOperation, t: number): Promise<void>;
  /** The faces that would turn so (for the highlight before a press); optional. */
  movingFaces(face: number, edge: number, layers: FoldLayers, upward: boolean): Promise<readonly number[]>;
  /** Resolves to whether the flap has stopped against paper in its way (contexts without contact: nothing). */
  setRotation(angleRadians: number): Promise<{ stopped: boolean } | void>;
  /** Closes the rotation: the solver's state after it, and the fold as the operation log records it. */
  endRotation(): Promise<CommittedGesture>;
  cancelRotation(): Promise<void>;
  /** `recorded` is null when the operation changed nothing (a line that cut no face). */
  apply(operation: PaperOperation): Promise<{ facesSplit: number; snapshot: Uint8Array; recorded: RecordedOperation | null }>;

  /**
   * A gesture changed the paper: one history entry. The entry is the recorded
   * operation (crease-pattern geometry, replayable), not the gesture's rays or
   * handles; `snapshot` is the solver state right after it.
   */
  commit(operation: RecordedOperation, snapshot: Uint8Array): void;
  showGuides(guides: CreaseGuides | null): void;
  showDisc(disc: RotationDiscView | null): void;
  /** Before a press: what a fold pressed here would turn, and about which line (null: nothing); optional. */
  showHover?(hover: FoldHover | null): void;
  /** A short message for the user ("Draw a fold line first"). */
  message(text: string): void;
  /** The tool the user will likely want next; the tool manager decides whether to switch. */
  suggestTool(tool: ToolId): void;
  /** A solver call failed; the tool is back in its idle state. */
  reportError?(error: unknown): void;
}

/** What a fold pressed at the hovered point would turn. */
export interface FoldHover {
  /** The line it turns about, world space. */
  line: readonly [Vec3, Vec3];
  /** The faces that turn. */
  faces: readonly number[];
}

export interface ToolOptions {
  /** Held, it turns snapping (points and angles) off. */
  snapOffModifier: Modifier;
  /** Snapping radius, CSS pixels. */
  snapThresholdPx: number;
  /** Movement before a press becomes a drag, CSS pixels. */
  dragThresholdPx: number;
  /** Rotation angle snapping tolerance, degrees. */
  angleSnapDegrees: number;
  /** Held during a fold, the face turns away from the viewer (a mountain fold) instead of towards. */
  foldBehindModifier: Modifier;
  /** A fold snaps flat when the pressed point is this near (CSS pixels) where it lies flat. */
  flatSnapPx: number;
  /**
   * A fold released below this angle (degrees), or this near (CSS pixels)
   * where it was pressed, was a twitch of the hand, not a fold: it records
   * nothing. (Seen from above a few pixels turn a face by tens of degrees.)
   */
  minFoldDegrees: number;
  minFoldPx: number;
  /** Which layers a fold turns, unless the all-layers modifier is held. */
  foldLayers: FoldLayers;
  /** Held at a fold's start, every layer on the flap's side of the line turns. */
  allLayersModifier: Modifier;
  /** With several lines to fold about, the drag goes this far (CSS pixels) before its direction chooses one. */
  hingeChoicePx: number;
  /** Folds go behind (mountain folds) without the modifier, and with it towards the viewer (a toggle for touch). */
  foldBehind: boolean;
  /** Fold lines are plain creases, or precreases of this sense as the viewer sees it (folded and unfolded). */
  creaseSense: 'plain' | CreaseSense;
  /** What a drag of the Fold tool makes: a fold about the line, or a compound fold of the tip beyond it. */
  foldKind: 'fold' | CompoundFold | 'collapse';
  /** A compound fold is made when released past this share of its way (0–1); before, it goes back. */
  compoundCommitShare: number;
}

export type { CompoundFold } from '../solver/paper';

export const defaultToolOptions: ToolOptions = {
  snapOffModifier: 'altKey',
  snapThresholdPx: 10,
  dragThresholdPx: 3,
  angleSnapDegrees: 4,
  foldBehindModifier: 'shiftKey',
  flatSnapPx: 12,
  minFoldDegrees: 10,
  minFoldPx: 8,
  foldLayers: 'lifted',
  allLayersModifier: 'ctrlKey',
  hingeChoicePx: 6,
  foldBehind: false,
  creaseSense: 'plain',
  foldKind: 'fold',
  compoundCommitShare: 0.5,
};

/** One state of a tool; every handler is optional. */
export abstract class ToolState<TTool> {
  abstract readonly id: string;
  constructor(protected readonly tool: TTool) {}
  onEnter(): void {}
  onExit(): void {}
  /** Return true to start a gesture (the tool then follows this pointer only). */
  onPointerDown(_event: ToolPointerEvent): boolean {
    return false;
  }
  onPointerMove(_event: ToolPointerEvent): void {}
  onPointerUp(_event: ToolPointerEvent): void {}
  /** The modifiers changed while the pointer stayed put: `event` is the last pointer event with the new modifiers. */
  onModifiersChanged(_event: ToolPointerEvent): void {}
  /** Escape, pointercancel, or the tool being switched away from. */
  onCancel(): void {}
}

export abstract class Tool<TStateId extends string> {
  abstract readonly id: ToolId;
  readonly options: ToolOptions;
  protected abstract readonly states: Record<TStateId, ToolState<unknown>>;
  private currentId: TStateId | null = null;
  private captured: number | null = null;
  private lastPointer: ToolPointerEvent | null = null;
  private readonly inFlight = new Set<Promise<unknown>>();

  constructor(
    readonly ctx: ToolContext,
    options: Partial<ToolOptions> = {},
  ) {
    this.options = { ...defaultToolOptions, ...options };
  }

  /** "crease.idle", "fold.rotating", … */
  get state(): string {
    return `${this.id}.${this.currentId ?? 'none'}`;
  }

  /** Whether a pointer is being followed (the page should hold pointer capture for it). */
  get capturedPointer(): number | null {
    return this.captured;
  }

  /** True while a gesture is in progress or being finished (anything but idle). */
  get busy(): boolean {
    return this.currentId !== 'idle';
  }

  /**
   * Returns true when the press started a gesture: the page should then call
   * setPointerCapture. A second finger landing during a touch gesture cancels
   * it (two fingers are the camera's) and is not taken either.
   */
  pointerDown(input: ToolPointerInput): boolean {
    const event = normalisePointer(input);
    if (this.captured !== null && event.pointerType === 'touch' && event.pointerId !== this.captured) {
      this.cancel();
      return false;
    }
    if (event.button !== 0 || !event.isPrimary || this.captured !== null) return false;
    this.lastPointer = event;
    const started = this.current.onPointerDown(event);
    if (started) this.captured = event.pointerId;
    return started;
  }

  pointerMove(input: ToolPointerInput): void {
    const event = normalisePointer(input);
    if (this.captured !== null ? event.pointerId !== this.captured : !event.isPrimary) return;
    this.lastPointer = event;
    this.current.onPointerMove(event);
  }

  pointerUp(input: ToolPointerInput): void {
    const event = normalisePointer(input);
    if (this.captured === null || event.pointerId !== this.captured || event.button !== 0) return;
    this.captured = null;
    this.lastPointer = event;
    this.current.onPointerUp(event);
  }

  /** pointercancel or lostpointercapture of the followed pointer: the gesture is cancelled. */
  pointerCancel(input: Pick<ToolPointerInput, 'pointerId'> = {}): void {
    if (this.captured === null || (input.pointerId ?? 1) !== this.captured) return;
    this.cancel();
  }

  keyDown(event: ToolKeyEvent): void {
    if (event.key === 'Escape') {
      this.cancel();
      return;
    }
    this.modifiersChanged(event, true);
  }

  keyUp(event: ToolKeyEvent): void {
    this.modifiersChanged(event, false);
  }

  /** Cancels the gesture in progress, if any; the paper is left as it was before it. */
  cancel(): void {
    this.captured = null;
    this.current.onCancel();
  }

  /** The tool is being switched away from: the gesture in progress is cancelled and its guides hidden. */
  deactivate(): void {
    this.cancel();
    this.onDeactivate();
  }

  /** Resolves once no solver call started by this tool is pending (tests; the page rarely needs it). */
  async whenIdle(): Promise<void> {
    while (this.inFlight.size > 0) await Promise.allSettled([...this.inFlight]);
  }

  /** For states: switch to another state. */
  transition(to: TStateId): void {
    if (this.currentId !== null) this.current.onExit();
    this.currentId = to;
    this.current.onEnter();
  }

  /** For states: a solver call, tracked by {@link whenIdle}. */
  track<T>(promise: Promise<T>): Promise<T> {
    this.inFlight.add(promise);
    const done = (): void => void this.inFlight.delete(promise);
    promise.then(done, done);
    return promise;
  }

  /** Whether snapping is on for this event (the modifier is not held). */
  snappingEnabled(event: Pick<ToolPointerEvent, Modifier>): boolean {
    return !event[this.options.snapOffModifier];
  }

  /** Whether the Fold tool makes a compound fold that turns the pressed face over one of its own creases (a petal fold, an open sink, a rabbit ear). */
  get turnsFaceOver(): boolean {
    const kind = this.options.foldKind;
    return kind === 'petal' || kind === 'openSink' || kind === 'rabbitEar';
  }

  /** Whether a fold goes behind (a mountain fold as seen): the toggle, reversed while the modifier is held. */
  foldsBehind(event: Pick<ToolPointerEvent, Modifier>): boolean {
    return event[this.options.foldBehindModifier] !== this.options.foldBehind;
  }

  /** For states: stop following the pointer (a gesture that ended on its own). */
  releasePointer(): void {
    this.captured = null;
  }

  protected onDeactivate(): void {}

  private get current(): ToolState<unknown> {
    if (this.currentId === null) throw new Error(`${this.id} tool used before it was started`);
    return this.states[this.currentId];
  }

  private modifiersChanged(event: ToolKeyEvent, down: boolean): void {
    const last = this.lastPointer;
    if (!last) return;
    const changed = { ...last };
    for (const modifier of Object.keys(modifierKeys) as Modifier[]) {
      if (event.key === modifierKeys[modifier]) changed[modifier] = down;
      else if (event[modifier] !== undefined) changed[modifier] = event[modifier];
    }
    if ((Object.keys(modifierKeys) as Modifier[]).every((m) => changed[m] === last[m])) return;
    this.lastPointer = changed;
    this.current.onModifiersChanged(changed);
  }
}
