// The page's view of the paper: the latest model from the solver, the
// history (the operation log, with a snapshot before and after every entry),
// and the last committed snapshot. It survives the solver: its connection
// (session/solver-connection.ts) respawns a crashed worker and restores the
// last committed state.
//
// Two ways to change the paper: `apply` sends an operation and commits what
// the solver recorded (the automation API, squash); the tools instead call
// the gesture requests (`applyGesture`, the rotation calls) and `commit`
// themselves once the gesture is closed, so that one gesture is one entry.

import { encodeLog, operationBytes, operationOf } from './sequence/share-link';
import { History } from './history/history';
import type { RecordedOperation } from './sequence/recorded-operation';
import { ReplayCancelledError, type HistoryState } from './sequence/sequences';
import { noOpenGesture, uncommittedGesture, type OpenGesture } from './session/open-gesture';
import { SolverConnection, type SpawnSolver } from './session/solver-connection';
import { SolverCrashedError, SolverRequestError, type SolverCrash } from './solver/client';
import type { CompoundFold, Hinge, Layers } from './solver/paper';
import { replayCancelledReason, type FoldModel, type ModelBuffers, type PaperOperation, type PaperPose, type RelaxStatus, type SolverEvent, type Vec3 } from './solver/protocol';

export type { HistoryState, SpawnSolver };

/** How long a stopped replay may take to finish the step it is on before its worker is replaced (ms). */
export const replayStopGraceMs = 2000;

export interface PaperSessionListener {
  /** New topology (or the first model). */
  onModel?: (model: ModelBuffers) => void;
  /** New positions for the current topology, with the solver's face normals for them. */
  onPositions?: (pose: PaperPose) => void;
  onStatus?: (status: RelaxStatus) => void;
  /** The solver crashed; `restored` says whether the last committed state was brought back. */
  onCrash?: (crash: SolverCrash, restored: boolean) => void;
  /** The history changed: a commit, an undo or a redo. */
  onHistory?: (history: History) => void;
  /** A replay (`loadSequence`) got this far. */
  onReplayProgress?: (done: number, total: number) => void;
}

/** A sequence that could not be replayed; the paper was left as it was before. */
export class SequenceError extends Error {
  constructor(
    message: string,
    /** The index of the step that failed. */
    readonly step: number,
  ) {
    super(message);
    this.name = 'SequenceError';
  }
}

type SplitOperation = Extract<PaperOperation, { kind: 'splitPerspective' | 'splitOrthographic' }>;

export class PaperSession {
  model: ModelBuffers | null = null;
  status: RelaxStatus = { maxSpringError: 0, settled: false, iterations: 0 };
  /** Undo and redo; null until the first sheet is loaded. */
  history: History | null = null;
  /** Solver events received (models, positions, settles): lets tests see that an idle solver stays quiet. */
  eventCount = 0;

  private readonly connection: SolverConnection;
  /** The bytes of the last committed state; kept here so a crash cannot lose them. */
  private committedSnapshot: Uint8Array | null = null;
  /** Undo/redo loads in flight: a `settled` posted before one of them is about the state it replaces. */
  private restoring = 0;
  private readonly settledWaiters: (() => void)[] = [];
  private gesture: OpenGesture = noOpenGesture;
  /** The replays in flight, whether `cancelReplay` stopped them, and the restart it falls back on. */
  private replays = { running: 0, cancelled: false, fallback: null as ReturnType<typeof setTimeout> | null };

  constructor(
    spawn: SpawnSolver,
    private listener: PaperSessionListener = {},
  ) {
    this.connection = new SolverConnection(spawn, {
      onEvent: (event) => this.onEvent(event),
      onLoaded: (snapshot) => this.loaded(snapshot),
      restorePoint: () => this.committedSnapshot,
      onWorkerLost: () => {
        this.status = { ...this.status, settled: false };
      },
      onCrash: (crash, restored) => this.listener.onCrash?.(crash, restored),
      onFailure: () => this.wakeSettledWaiters(),
    });
  }

  /** Number of worker crashes recovered from. */
  get crashCount(): number {
    return this.connection.crashCount;
  }

  /** Why the session gave up, when the solver kept crashing. */
  get failure(): string | null {
    return this.connection.failure;
  }

  /** Replaces the listener (the renderer subscribes once it has loaded; `model` holds what came before). */
  listen(listener: PaperSessionListener): void {
    this.listener = listener;
  }

  /** The WASM module's answer to `hello`: proof that the worker and the solver run. */
  async hello(): Promise<number> {
    const response = await this.connection.request({ kind: 'hello' });
    return response.wasmVertexCount;
  }

  /** Resolves once the paper has been loaded and the solver has settled. */
  async ready(): Promise<void> {
    const loading = this.connection.loaded;
    await loading;
    if (this.failure) throw new Error(this.failure);
    if (loading !== this.connection.loaded) return this.ready(); // a crash replaced the worker meanwhile
    if (this.status.settled) return;
    await new Promise<void>((resolve) => this.settledWaiters.push(resolve));
    return this.ready();
  }

  /** The recorded operations that made the current state, oldest first (undone ones are not part of it). */
  get operations(): RecordedOperation[] {
    return this.history?.operations ?? [];
  }

  /** Applies an operation as one history entry (when it changed anything); returns what was recorded. */
  async apply(operation: PaperOperation): Promise<{ facesSplit: number; recorded: RecordedOperation | null }> {
    const response = await this.applyGesture(operation);
    if (response.recorded) this.commit(response.recorded, response.snapshot);
    return { facesSplit: response.facesSplit, recorded: response.recorded };
  }

  /** Applies a gesture's operation without committing it: the caller commits (the tools do). */
  async applyGesture(operation: PaperOperation): Promise<{ facesSplit: number; snapshot: Uint8Array; recorded: RecordedOperation | null }> {
    await this.connection.loaded;
    const answer = await this.connection.request({ kind: 'apply', operation });
    const response = { ...answer, recorded: answer.recorded && operationOf(answer.recorded) };
    // The worker relaxes after every change and posts `settled` when done; until then
    // the paper is moving, even before the first positions arrive.
    if (response.recorded) {
      this.markUnsettled();
      this.gesture = uncommittedGesture;
    }
    return response;
  }

  /** One history entry: the recorded operation and the solver's state right after it. */
  commit(operation: RecordedOperation, snapshot: Uint8Array): void {
    this.committedSnapshot = snapshot.slice();
    const history = this.requireHistory();
    history.commit(operation, snapshot);
    const gesture = this.gesture;
    this.gesture = noOpenGesture;
    if (gesture.phase === 'settled') {
      // The paper came to rest while the commit waited: no `settled` will follow.
      history.settle(gesture.snapshot);
      this.committedSnapshot = gesture.snapshot.slice();
    } else {
      this.markUnsettled();
    }
  }

  // The rotation gesture, request by request (see the tools' ToolContext).
  async hinges(face: number, point: Vec3, own = false): Promise<{ hinges: Hinge[]; preferred: number }> {
    await this.connection.loaded;
    const { hinges, preferred } = await this.connection.request({ kind: 'hinges', face, point, own });
    return { hinges, preferred };
  }
  async movingFaces(face: number, edge: number, layers: Layers, upward: boolean): Promise<readonly number[]> {
    await this.connection.loaded;
    return Array.from((await this.connection.request({ kind: 'movingFaces', face, edge, layers, upward })).faces);
  }
  /** The collapses of the precreases that move the point `point` of `face`, and where each lands it. */
  async planCollapses(face: number, point: Vec3): Promise<{ operation: Extract<RecordedOperation, { kind: 'collapse' }>; landing: Vec3 }[]> {
    await this.connection.loaded;
    const { plans } = await this.connection.request({ kind: 'planCollapses', face, point });
    return plans.flatMap(({ operation, landing }) => {
      const planned = operationOf(operation);
      return planned.kind === 'collapse' ? [{ operation: planned, landing }] : [];
    });
  }
  /**
   * Plans a compound fold of `face` about its crease `edge` — a reverse fold
   * of the tip beyond the line, or a petal fold or an open sink
   * turning the face over it; throws, saying why, when it cannot be made.
   */
  async planFold(face: number, edge: number, fold: CompoundFold): Promise<Extract<RecordedOperation, { kind: 'reverseFold' | 'compoundFold' }>> {
    await this.connection.loaded;
    const { operation } = await this.connection.request({ kind: 'planFold', face, edge, fold });
    const planned = operationOf(operation);
    if (planned.kind !== 'reverseFold' && planned.kind !== 'compoundFold') throw new Error(`the solver planned a ${planned.kind}`);
    return planned;
  }
  async beginHingeRotation(face: number, edge: number, layers: Layers, upward: boolean): Promise<void> {
    await this.connection.loaded;
    await this.connection.request({ kind: 'beginHingeRotation', face, edge, layers, upward });
  }
  /** Whether the flap stopped against paper in its way. */
  async setRotation(angleRadians: number): Promise<{ stopped: boolean }> {
    const { stopped } = await this.connection.request({ kind: 'setRotation', angleRadians });
    return { stopped };
    this.markUnsettled();
  }
  async endRotation(): Promise<{ snapshot: Uint8Array; recorded: RecordedOperation }> {
    const response = await this.connection.request({ kind: 'endRotation' });
    this.markUnsettled();
    this.gesture = uncommittedGesture;
    return { snapshot: response.snapshot, recorded: operationOf(response.recorded) };
  }
  async cancelRotation(): Promise<void> {
    await this.connection.request({ kind: 'cancelRotation' });
  }

  /** The crease-pattern segments a split would make, on every layer, without making them. */
  async previewSplit(operation: SplitOperation): Promise<Float32Array> {
    await this.connection.loaded;
    return (await this.connection.request({ kind: 'previewSplit', operation })).segments;
  }

  /**
   * Replaces the paper and its history with a whole sequence, replayed from a
   * fresh sheet in the worker; the paper shows its first `position` steps
   * (all of them by default), the rest can be redone. On failure the paper and
   * history stay as they were and a SequenceError says which step failed.
   * Returns the history replaced, so the caller can offer to bring it back.
   */
  async loadSequence(operations: readonly RecordedOperation[], position = operations.length): Promise<HistoryState> {
    await this.connection.loaded;
    const previous = this.historyState();
    // The solver's replay stops a hostile link before it builds more faces than a replay allows.
    this.replays.running++;
    let response;
    try {
      response = await this.connection.request({ kind: 'replay', log: encodeLog(operations) });
    } catch (error) {
      if (this.replays.cancelled || (error instanceof SolverRequestError && error.reason === replayCancelledReason)) throw new ReplayCancelledError();
      throw error;
    } finally {
      if (--this.replays.running === 0) {
        this.replays.cancelled = false;
        if (this.replays.fallback !== null) clearTimeout(this.replays.fallback);
        this.replays.fallback = null;
      }
    }
    // The replay ran on a temporary paper: on failure nothing has changed.
    if (response.failed) throw new SequenceError(response.failed.message, response.failed.step);
    const steps = operations.map((operation, i) => ({ operation: structuredClone(operation), after: response.snapshots[i]! }));
    const history = this.requireHistory();
    history.replaceWith(response.initial, steps, position);
    await this.restore(history.current);
    return previous;
  }

  /**
   * Stops the replay under way (`loadSequence` then rejects with
   * ReplayCancelledError and the paper is as it was): the worker stops it
   * before its next step. Should one step not end within
   * `replayStopGraceMs`, the worker is replaced by one holding the last
   * committed state. False when none is under way.
   */
  cancelReplay(): boolean {
    if (this.replays.running === 0) return false;
    if (this.replays.cancelled) return true;
    this.replays.cancelled = true;
    this.connection.request({ kind: 'cancelReplay' }).catch(() => {
      // The worker is gone already (crashed or replaced): the replay rejected with it.
    });
    this.replays.fallback = setTimeout(() => {
      this.replays.fallback = null;
      if (this.replays.running > 0) this.connection.restart();
    }, replayStopGraceMs);
    return true;
  }

  /** A new sheet: the history starts again (the old one is returned, to bring back with `restoreHistory`). */
  async newSheet(): Promise<HistoryState> {
    return this.loadSequence([]);
  }

  /** Shows step `n` of the whole sequence (0: the sheet before the first step), bit for bit. */
  async gotoStep(n: number): Promise<void> {
    await this.connection.loaded;
    await this.restore(this.requireHistory().goto(n));
  }

  /** Everything needed to bring a history back (see `restoreHistory`). */
  historyState(): HistoryState {
    const history = this.requireHistory();
    return { initial: history.initialState, steps: history.allEntries.map((e) => ({ operation: e.operation, after: e.after })), position: history.undoCount };
  }

  /** Brings back a history that `loadSequence` or `newSheet` replaced (one undo of "New sheet" or of opening a link). */
  async restoreHistory(state: HistoryState): Promise<void> {
    await this.connection.loaded;
    const history = this.requireHistory();
    history.replaceWith(state.initial, state.steps, state.position);
    await this.restore(history.current);
  }

  /** Shows the paper `t` (0–1) of the way through a recorded collapse, without making it (an animation frame). */
  async collapseFrame(operation: Extract<RecordedOperation, { kind: 'collapse' | 'reverseFold' | 'compoundFold' }>, t: number): Promise<void> {
    await this.connection.loaded;
    await this.connection.request({ kind: 'collapseFrame', operation: operationBytes(operation), t });
  }

  /** Opens a recorded fold as a rotation gesture, to animate it with `setRotation`; resolves to the angle it turns by. */
  async beginFold(operation: Extract<RecordedOperation, { kind: 'fold' | 'hingeFold' }>): Promise<number> {
    await this.connection.loaded;
    return (await this.connection.request({ kind: 'beginFold', operation: operationBytes(operation) })).angleRadians;
  }

  /** A gesture that will not be committed after all (its result is on screen): back to the history's current state. */
  async discardGesture(): Promise<void> {
    this.gesture = noOpenGesture;
    await this.connection.loaded;
    await this.restore(this.requireHistory().current);
  }

  /** Undoes the latest entry: its `before` snapshot is loaded, bit for bit. False when there is nothing to undo. */
  undo(): Promise<boolean> {
    return this.restoreFromHistory((history) => history.undo());
  }

  /** Redoes the latest undone entry. False when there is nothing to redo. */
  redo(): Promise<boolean> {
    return this.restoreFromHistory((history) => history.redo());
  }

  /** Loads the snapshot the history moves to; false when it does not move. */
  private async restoreFromHistory(move: (history: History) => Uint8Array | null): Promise<boolean> {
    await this.connection.loaded;
    const snapshot = this.history ? move(this.history) : null;
    if (!snapshot) return false;
    await this.restore(snapshot);
    return true;
  }

  /**
   * What a FOLD export writes: the paper now (the model as drawn, with the
   * live paper's face orders) and the state after every entry of the
   * history (entries of the current state, oldest first), as models with
   * their face orders, in one worker request (the worker reads each
   * snapshot in a temporary Paper; face orders are worked out only here,
   * not on every change).
   */
  async foldModels(): Promise<{ now: FoldModel; steps: { operation: RecordedOperation; model: FoldModel }[] }> {
    await this.connection.loaded;
    const entries = this.history?.entries ?? [];
    const model = this.model;
    if (!model) throw new Error('the paper is not loaded yet');
    const { models, faceOrders } = await this.connection.request({ kind: 'modelsOf', snapshots: entries.map((e) => e.after.slice()), faceOrders: true });
    if (!faceOrders) throw new Error('the solver did not read the face orders');
    return { now: { ...model, faceOrders }, steps: entries.map((entry, i) => ({ operation: entry.operation, model: models[i]! })) };
  }

  /** A copy of the last committed snapshot (the session keeps its own). */
  get lastCommittedSnapshot(): Uint8Array | null {
    return this.committedSnapshot ? this.committedSnapshot.slice() : null;
  }

  /** Asks the worker to fail, to exercise crash recovery (tests and the automation API). */
  crashForTesting(how: 'panic' | 'uncaught'): Promise<unknown> {
    return this.connection.request({ kind: 'crashForTesting', how }).catch((error: unknown) => {
      if (!(error instanceof SolverCrashedError)) throw error;
    });
  }

  dispose(): void {
    this.connection.terminate();
  }

  /** The worker holds `snapshot` now. */
  private loaded(snapshot: Uint8Array): void {
    this.committedSnapshot = snapshot;
    if (!this.history) {
      this.history = new History(snapshot, (history) => this.listener.onHistory?.(history));
    }
    this.markUnsettled();
  }

  /** Loads an undo or redo snapshot; it becomes the restore point at once. */
  private async restore(snapshot: Uint8Array): Promise<void> {
    this.committedSnapshot = snapshot.slice();
    this.markUnsettled();
    this.restoring++;
    await this.connection.load(snapshot).finally(() => this.restoring--);
  }

  private requireHistory(): History {
    if (!this.history) throw new Error('no paper loaded yet');
    return this.history;
  }

  private markUnsettled(): void {
    if (this.status.settled) this.setStatus({ ...this.status, settled: false });
  }

  private onEvent(event: Exclude<SolverEvent, { kind: 'fatal' }>): void {
    this.eventCount++;
    switch (event.kind) {
      case 'model':
        this.model = event.model;
        this.setStatus(event.status);
        this.listener.onModel?.(event.model);
        break;
      case 'positions':
        if (this.model) {
          this.model.positions = event.positions;
          this.model.faceNormals = event.faceNormals;
          // A preview's frame says which layers to draw the faces at (the model object the scene draws).
          if (event.faceLayers && event.faceLayers.length === this.model.faceLayers.length) this.model.faceLayers = event.faceLayers;
        }
        this.setStatus(event.status);
        this.listener.onPositions?.({ positions: event.positions, faceNormals: event.faceNormals });
        break;
      case 'replayProgress':
        this.listener.onReplayProgress?.(event.done, event.total);
        break;
      case 'settled':
        if (event.snapshot && this.restoring === 0) {
          if (this.gesture.phase !== 'none') {
            this.gesture = { phase: 'settled', snapshot: event.snapshot };
          } else {
            this.committedSnapshot = event.snapshot;
            // Redo lands where the paper came to rest, not mid-relaxation.
            this.history?.settle(event.snapshot);
          }
        }
        this.connection.settled();
        this.setStatus(event.status);
        this.wakeSettledWaiters();
        break;
      default: {
        const unexpected: never = event;
        throw new Error(`unexpected solver event ${JSON.stringify(unexpected)}`);
      }
    }
  }

  private setStatus(status: RelaxStatus): void {
    this.status = status;
    this.listener.onStatus?.(status);
  }

  private wakeSettledWaiters(): void {
    const waiters = this.settledWaiters.splice(0);
    for (const wake of waiters) wake();
  }
}
