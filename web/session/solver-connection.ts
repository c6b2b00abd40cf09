// The session's connection to the solver worker: it spawns the worker, loads
// a snapshot into it, and when the worker crashes spawns another and loads
// the last committed state into that one, until the worker has crashed
// `maxConsecutiveCrashes` times in a row without the paper settling once.

import { SolverClient, SolverCrashedError, type SolverClientCallbacks, type SolverCrash } from '../solver/client';
import type { RequestBody, ResponseFor, SolverEvent, SolverRequestKind } from '../solver/protocol';

export type SpawnSolver = (callbacks: SolverClientCallbacks) => SolverClient;

/** After this many crashes in a row without the paper settling, stop respawning. */
export const maxConsecutiveCrashes = 3;

export interface SolverConnectionHooks {
  onEvent(event: Exclude<SolverEvent, { kind: 'fatal' }>): void;
  /** The worker holds `snapshot` now: the first sheet, a state loaded, or the restore after a crash. */
  onLoaded(snapshot: Uint8Array): void;
  /** The state a respawned worker starts from: the last committed one. */
  restorePoint(): Uint8Array | null;
  /** The worker died; a new one is being started (unless the connection gives up). */
  onWorkerLost(): void;
  /** After a crash: the new worker holds the last committed state (`restored`), or the connection gave up. */
  onCrash(crash: SolverCrash, restored: boolean): void;
  /** The connection failed for good (`failure` says why): nothing will settle any more. */
  onFailure(): void;
}

export class SolverConnection {
  /** Worker crashes recovered from. */
  crashCount = 0;
  /** Why the connection gave up, when the solver kept crashing or could not load the paper. */
  failure: string | null = null;

  private client: SolverClient;
  private consecutiveCrashes = 0;
  private loading: Promise<void>;

  constructor(
    private readonly spawn: SpawnSolver,
    private readonly hooks: SolverConnectionHooks,
  ) {
    this.client = this.spawnClient();
    this.loading = this.loadNow(null).catch((error: unknown) => this.loadFailed(error));
  }

  /** The latest load (the first sheet, a restore, a respawn): requests about the paper wait for it. It never rejects. */
  get loaded(): Promise<void> {
    return this.loading;
  }

  /** A request to the worker as it is now (not waiting for a load). */
  request<K extends SolverRequestKind>(body: RequestBody<K> & { kind: K }): Promise<ResponseFor<K>> {
    return this.client.request<K>(body);
  }

  /** Loads a snapshot into the worker; later requests wait for it. Rejects when the load fails. */
  load(snapshot: Uint8Array): Promise<void> {
    const loading = this.loadNow(snapshot);
    this.loading = loading.catch((error: unknown) => this.loadFailed(error));
    return loading;
  }

  /** The paper settled: the crashes before it no longer count as "in a row". */
  settled(): void {
    this.consecutiveCrashes = 0;
  }

  terminate(): void {
    this.client.terminate();
  }

  /**
   * Stops the worker in the middle of what it is doing (a replay stopped
   * that did not end the step it was on in time) and starts
   * another from the last committed state, as after a crash but not counted
   * as one. The requests in flight reject with SolverTerminatedError.
   */
  restart(): void {
    this.client.terminate();
    this.hooks.onWorkerLost();
    this.client = this.spawnClient();
    this.loading = this.loadNow(this.hooks.restorePoint()).catch((error: unknown) => this.loadFailed(error));
  }

  private spawnClient(): SolverClient {
    return this.spawn({
      onEvent: (event) => this.hooks.onEvent(event),
      onCrash: (crash) => this.onCrash(crash),
    });
  }

  private async loadNow(snapshot: Uint8Array | null): Promise<void> {
    // The worker takes ownership of what it is sent: send a copy.
    const response = await this.client.request({ kind: 'load', snapshot: snapshot ? snapshot.slice() : null });
    this.hooks.onLoaded(response.snapshot);
  }

  private onCrash(crash: SolverCrash): void {
    this.crashCount++;
    this.consecutiveCrashes++;
    this.hooks.onWorkerLost();
    if (this.consecutiveCrashes > maxConsecutiveCrashes) {
      this.failure = `The solver crashed ${this.consecutiveCrashes} times in a row (${crash.message}); reload the page.`;
      this.hooks.onCrash(crash, false);
      this.hooks.onFailure();
      return;
    }
    const snapshot = this.hooks.restorePoint();
    this.client = this.spawnClient();
    this.loading = this.loadNow(snapshot).then(
      () => this.hooks.onCrash(crash, true),
      (error: unknown) => this.loadFailed(error),
    );
  }

  /** A crash during a load is taken care of by onCrash (which respawns); anything else is final. */
  private loadFailed(error: unknown): void {
    if (error instanceof SolverCrashedError) return;
    this.failure = `The solver could not load the paper: ${error instanceof Error ? error.message : String(error)}`;
    this.hooks.onFailure();
  }
}
