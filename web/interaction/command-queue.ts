// The commands that change the paper (undo, redo, turn over, squash, new sheet) run one
// after another: each waits for the ones before it, and first winds up the
// gesture in progress (and the player) so that an undo, say, never lands in
// the middle of a fold being committed. A failure is reported and the queue
// goes on.

import type { PaperSession } from '../paper-session';
import type { SequencePlayer } from '../sequence/player';
import type { Sequences } from '../sequence/sequences';
import type { PaperOperation } from '../solver/protocol';
import type { ToolManager } from '../tools/tool-manager';

export type PaperCommand = 'undo' | 'redo' | 'turn-over' | 'squash' | 'new-sheet';

export interface CommandQueueDeps {
  manager: Pick<ToolManager, 'cancel' | 'whenIdle'>;
  player: Pick<SequencePlayer, 'pause' | 'whenIdle'>;
  session: Pick<PaperSession, 'undo' | 'redo' | 'apply'>;
  sequences: Pick<Sequences, 'undoReplace' | 'newSheet'>;
  /** The squash along the current view, or null when there is no paper yet. */
  squash(): PaperOperation | null;
  /** Turns the model over (recorded as a step), animated; resolves when it is done. */
  turnOver(): Promise<void>;
  notify(message: string): void;
  reportError(error: unknown): void;
}

export class CommandQueue {
  private queue: Promise<unknown> = Promise.resolve();

  constructor(private readonly d: CommandQueueDeps) {}

  /** Resolves once every command queued so far has run. */
  whenIdle(): Promise<unknown> {
    return this.queue;
  }

  /** Queues a command; resolves when it has run (a failure has been reported by then). */
  run(command: PaperCommand): Promise<unknown> {
    const run = command === 'new-sheet' ? () => this.newSheet() : () => this.changePaper(command);
    this.queue = this.queue.then(run).catch((error: unknown) => this.d.reportError(error));
    return this.queue;
  }

  private async newSheet(): Promise<void> {
    this.d.manager.cancel();
    await this.d.manager.whenIdle();
    await this.d.sequences.newSheet();
  }

  private async changePaper(command: 'undo' | 'redo' | 'turn-over' | 'squash'): Promise<void> {
    const { manager, player, session, sequences } = this.d;
    manager.cancel();
    await manager.whenIdle();
    player.pause();
    await player.whenIdle();
    if (command === 'undo') {
      if (!(await session.undo()) && !(await sequences.undoReplace())) this.d.notify('Nothing to undo');
    } else if (command === 'redo') {
      if (!(await session.redo())) this.d.notify('Nothing to redo');
    } else if (command === 'turn-over') {
      await this.d.turnOver();
    } else {
      const squash = this.d.squash();
      if (squash) await session.apply(squash);
    }
  }
}
