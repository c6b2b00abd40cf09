// The page's one handle on the solver worker: it owns request ids, pending
// promises, buffer transfers, termination and crash detection. Nothing here
// blocks: every call returns a promise, and events arrive through callbacks.

import { timed } from '../main-thread-meter';
import {
  isResponse,
  transferablesOf,
  type RequestBody,
  type ResponseFor,
  type SolverEvent,
  type SolverRequest,
  type SolverRequestKind,
  type WorkerMessage,
} from './protocol';

/** The part of the DOM `Worker` the client uses; unit tests pass a fake. */
export interface WorkerLike {
  postMessage(message: unknown, transfer: Transferable[]): void;
  terminate(): void;
  onmessage: ((event: MessageEvent) => void) | null;
  onerror: ((event: ErrorEvent) => void) | null;
  onmessageerror: ((event: MessageEvent) => void) | null;
}

/** Why the worker is gone: a panic inside WASM, an uncaught error, or a message that could not be read. */
export interface SolverCrash {
  reason: 'fatal' | 'error' | 'messageerror';
  message: string;
}

export class SolverCrashedError extends Error {
  constructor(readonly crash: SolverCrash) {
    super(`solver crashed: ${crash.message}`);
    this.name = 'SolverCrashedError';
  }
}

export class SolverTerminatedError extends Error {
  constructor() {
    super('solver worker was terminated');
    this.name = 'SolverTerminatedError';
  }
}

export class SolverRequestError extends Error {
  constructor(
    readonly requestKind: SolverRequestKind,
    /** The solver's message alone, for people. */
    readonly solverMessage: string,
    /** The solver's stable code for why ('not-there', 'crease-pattern', …; 'error' when it gave none). */
    readonly reason = 'error',
  ) {
    super(`${requestKind}: ${solverMessage}`);
    this.name = 'SolverRequestError';
  }
}

export interface SolverClientCallbacks {
  onEvent?: (event: Exclude<SolverEvent, { kind: 'fatal' }>) => void;
  /** Called once when the worker dies; every pending request has been rejected by then. */
  onCrash?: (crash: SolverCrash) => void;
}

interface Pending {
  kind: SolverRequestKind;
  resolve: (response: never) => void;
  reject: (error: Error) => void;
}

export class SolverClient {
  private nextId = 1;
  private readonly pending = new Map<number, Pending>();
  private state: 'running' | 'crashed' | 'terminated' = 'running';

  constructor(
    private readonly worker: WorkerLike,
    private readonly callbacks: SolverClientCallbacks = {},
  ) {
    worker.onmessage = (event) => timed(() => this.receive(event.data as WorkerMessage));
    worker.onerror = (event) => {
      // Keep the browser from also logging it as an uncaught page error: we report it ourselves.
      event.preventDefault?.();
      this.crash({ reason: 'error', message: event.message || 'the solver worker failed' });
    };
    worker.onmessageerror = () => this.crash({ reason: 'messageerror', message: 'a solver message could not be read' });
  }

  /** Spawns the real worker (bundled by Vite). */
  static spawn(callbacks: SolverClientCallbacks = {}): SolverClient {
    const worker = new Worker(new URL('./solver.worker.ts', import.meta.url), { type: 'module', name: 'tsuru-solver' });
    return new SolverClient(worker, callbacks);
  }

  get isAlive(): boolean {
    return this.state === 'running';
  }

  get pendingCount(): number {
    return this.pending.size;
  }

  /**
   * Sends a request; resolves with its typed response. Buffers in the request
   * are transferred: the caller must not use them afterwards (send a copy of
   * anything you keep).
   */
  request<K extends SolverRequestKind>(body: RequestBody<K> & { kind: K }): Promise<ResponseFor<K>> {
    if (this.state === 'crashed') return Promise.reject(new SolverCrashedError({ reason: 'error', message: 'already crashed' }));
    if (this.state === 'terminated') return Promise.reject(new SolverTerminatedError());
    const id = this.nextId++;
    const message = { ...body, id } as SolverRequest;
    return new Promise<ResponseFor<K>>((resolve, reject) => {
      this.pending.set(id, { kind: body.kind, resolve: resolve as (r: never) => void, reject });
      this.worker.postMessage(message, transferablesOf(message));
    });
  }

  /** Stops the worker; pending requests are rejected. */
  terminate(): void {
    if (this.state !== 'running') return;
    this.state = 'terminated';
    this.worker.terminate();
    this.rejectAll(new SolverTerminatedError());
  }

  private receive(message: WorkerMessage): void {
    if (this.state !== 'running') return;
    if (isResponse(message)) {
      const pending = this.pending.get(message.id);
      if (!pending) return; // answered after a cancel; nothing waits for it
      this.pending.delete(message.id);
      if (message.ok) pending.resolve(message as never);
      else pending.reject(new SolverRequestError(pending.kind, message.message, message.reason));
      return;
    }
    if (message.kind === 'fatal') {
      this.crash({ reason: 'fatal', message: message.message });
      return;
    }
    this.callbacks.onEvent?.(message);
  }

  private crash(crash: SolverCrash): void {
    if (this.state !== 'running') return;
    this.state = 'crashed';
    // A panicked WASM instance cannot be trusted again: drop the whole worker.
    this.worker.terminate();
    this.rejectAll(new SolverCrashedError(crash));
    this.callbacks.onCrash?.(crash);
  }

  private rejectAll(error: Error): void {
    const pending = [...this.pending.values()];
    this.pending.clear();
    for (const p of pending) p.reject(error);
  }
}
