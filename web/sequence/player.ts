// Playing a sequence: moving the paper to any step of its history, one step
// forward animated (a fold turns over, the springs following, as it was
// folded), any other move at once. Every move ends by loading the step's
// snapshot, so what is shown at a step is exactly that step's state,
// whatever the animation did on the way.

import type { RecordedOperation } from './recorded-operation';

/** The part of the history the player reads: where the paper is in its sequence, and every step's operation. */
export interface PlayerHistory {
  /** Steps shown (0: the sheet before the first step). */
  readonly undoCount: number;
  /** Steps in all, undone ones included. */
  readonly stepCount: number;
  readonly allEntries: readonly { readonly operation: RecordedOperation }[];
}

/** The part of the PaperSession the player uses. */
export interface PlayerSession {
  readonly history: PlayerHistory | null;
  gotoStep(n: number): Promise<void>;
  beginFold(operation: Extract<RecordedOperation, { kind: 'fold' | 'hingeFold' }>): Promise<number>;
  setRotation(angleRadians: number): Promise<unknown>;
  collapseFrame(operation: Extract<RecordedOperation, { kind: 'collapse' | 'reverseFold' | 'compoundFold' }>, t: number): Promise<void>;
}

export const playerDef = {
  /** How long one fold takes to turn at speed 1 (ms). */
  foldMs: 900,
  /** The pause after each step while playing, at speed 1 (ms). */
  pauseMs: 450,
  speeds: [0.5, 1, 2, 4] as const,
  /** A move of several steps plays each this many times faster at most. */
  maxHurry: 6,
} as const;

export interface PlayerHooks {
  /** Before the paper moves: the tools cancel their gesture. */
  beforeMove?: () => Promise<void>;
  /** Position, playing or speed changed. */
  onChange?: () => void;
  /** The next animation frame (requestAnimationFrame in the page). */
  nextFrame?: () => Promise<number>;
  delay?: (ms: number) => Promise<void>;
  /** The clock animations run on (ms; performance.now in the page). */
  now?: () => number;
}

const easeInOut = (t: number) => (t < 0.5 ? 2 * t * t : 1 - 2 * (1 - t) * (1 - t));

export class SequencePlayer {
  speed = 1;
  private playingNow = false;
  /** Bumped by every move: an older move that sees a newer one stops. */
  private moveToken = 0;
  private moving: Promise<void> = Promise.resolve();

  constructor(
    private readonly session: PlayerSession,
    private readonly hooks: PlayerHooks = {},
  ) {}

  /** Steps shown so far (0: the sheet before the first step). */
  get position(): number {
    return this.session.history?.undoCount ?? 0;
  }

  get length(): number {
    return this.session.history?.stepCount ?? 0;
  }

  get playing(): boolean {
    return this.playingNow;
  }

  /** Resolves when no move is under way. */
  whenIdle(): Promise<void> {
    return this.moving;
  }

  /**
   * Shows step n. With `animate`, the paper gets there step by step from
   * where it is, each fold turning (forward) or unturning (back), faster
   * the further it goes; each step ends on its exact state. A newer move
   * cuts an older one short.
   */
  goto(n: number, { animate = false } = {}): Promise<void> {
    const token = ++this.moveToken;
    const target = Math.max(0, Math.min(this.length, Math.round(n)));
    const move = this.moving.catch(() => {}).then(async () => {
      if (token !== this.moveToken) return; // superseded before it began
      await this.hooks.beforeMove?.();
      if (!animate) {
        await this.session.gotoStep(target);
        this.hooks.onChange?.();
        return;
      }
      const hurry = Math.min(Math.abs(target - this.position), playerDef.maxHurry);
      while (this.position !== target) {
        const next = this.position + Math.sign(target - this.position);
        await this.animateStep(next, token, Math.max(1, hurry));
        if (token !== this.moveToken) return; // a newer move loads its own step
        await this.session.gotoStep(next);
        this.hooks.onChange?.();
      }
    });
    this.moving = move;
    return move;
  }

  next(): Promise<void> {
    return this.goto(this.position + 1, { animate: true });
  }

  previous(): Promise<void> {
    return this.goto(this.position - 1, { animate: true });
  }

  /** Plays from here to the end (from the start when at the end); another move stops it. */
  async play(): Promise<void> {
    if (this.playingNow) return;
    if (this.position >= this.length) await this.goto(0);
    this.playingNow = true;
    this.hooks.onChange?.();
    try {
      while (this.playingNow && this.position < this.length) {
        const token = this.moveToken + 1; // the token `next` takes
        await this.next();
        if (!this.playingNow || this.moveToken !== token) break;
        await this.delay(playerDef.pauseMs / this.speed);
        if (this.moveToken !== token) break;
      }
    } finally {
      this.playingNow = false;
      this.hooks.onChange?.();
    }
  }

  pause(): void {
    if (!this.playingNow) return;
    this.playingNow = false;
    this.hooks.onChange?.();
  }

  /** Straight to the last step (the "skip" of a replay being played). */
  async skipToEnd(): Promise<void> {
    this.playingNow = false;
    await this.goto(this.length);
  }

  /** Turns the fold between the step shown and `target` (one step away), over `foldMs / speed / hurry`. */
  private async animateStep(target: number, token: number, hurry: number): Promise<void> {
    const forward = target > this.position;
    const op = this.session.history?.allEntries[(forward ? target : this.position) - 1]?.operation;
    if (!op || !['fold', 'hingeFold', 'collapse', 'reverseFold', 'compoundFold'].includes(op.kind)) return;
    // Backwards, the fold is made again from the step before it and turned back.
    if (!forward) await this.session.gotoStep(target);
    if (token !== this.moveToken) return;
    let show: (turned: number) => Promise<void>;
    if (op.kind === 'fold' || op.kind === 'hingeFold') {
      const angle = await this.session.beginFold(op);
      show = async (turned) => void (await this.session.setRotation(angle * turned));
    } else if (op.kind === 'collapse' || op.kind === 'reverseFold' || op.kind === 'compoundFold') {
      show = (turned) => this.session.collapseFrame(op, turned);
    } else return;
    if (!forward) await show(1);
    const duration = playerDef.foldMs / this.speed / hurry;
    const frame = this.hooks.nextFrame ?? (() => new Promise<number>((resolve) => requestAnimationFrame(resolve)));
    const now = this.hooks.now ?? (() => performance.now());
    const start = now();
    for (;;) {
      if (token !== this.moveToken) return;
      await frame();
      const t = Math.min(1, (now() - start) / duration);
      const turned = easeInOut(t);
      await show(forward ? turned : 1 - turned);
      if (t >= 1) return;
    }
  }

  private delay(ms: number): Promise<void> {
    return this.hooks.delay ? this.hooks.delay(ms) : new Promise((resolve) => setTimeout(resolve, ms));
  }
}
