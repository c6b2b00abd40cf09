// The page's paper commands run one after another, each winding up the
// gesture and the player first; a failure is reported and the queue goes on.

import { describe, expect, it } from 'vitest';
import { CommandQueue, type CommandQueueDeps } from '../../../web/interaction/command-queue';
import { squashAlongView, modelCentre } from '../../../web/interaction/squash';
import type { PaperOperation } from '../../../web/solver/protocol';

function queueWithLog(overrides: Partial<CommandQueueDeps> = {}) {
  const log: string[] = [];
  let undoable = 1;
  const later = <T>(value: T, name: string) =>
    new Promise<T>((resolve) =>
      setTimeout(() => {
        log.push(name);
        resolve(value);
      }),
    );
  const deps: CommandQueueDeps = {
    manager: { cancel: () => void log.push('cancel gesture'), whenIdle: () => later(undefined, 'tools idle') },
    player: { pause: () => void log.push('pause player'), whenIdle: () => later(undefined, 'player idle') },
    session: {
      undo: () => later(undoable-- > 0, 'undo'),
      redo: () => later(false, 'redo'),
      apply: (operation: PaperOperation) => later({ facesSplit: 0, recorded: null }, `apply ${operation.kind}`),
    },
    sequences: { undoReplace: () => later(false, 'undo replace'), newSheet: () => later(undefined, 'new sheet') },
    squash: () => ({ kind: 'squash', direction: [0, 0, -1], point: [0.5, 0.5, 0], factor: 1 }),
    turnOver: () => later(undefined, 'turn over'),
    notify: (message) => void log.push(`notice: ${message}`),
    reportError: (error) => void log.push(`error: ${(error as Error).message}`),
    ...overrides,
  };
  return { queue: new CommandQueue(deps), log };
}

describe('CommandQueue', () => {
  it('runs commands in order, each after the gesture and the player are wound up', async () => {
    const { queue, log } = queueWithLog();
    void queue.run('undo');
    void queue.run('undo');
    await queue.run('squash');
    expect(log).toEqual([
      'cancel gesture', 'tools idle', 'pause player', 'player idle', 'undo',
      'cancel gesture', 'tools idle', 'pause player', 'player idle', 'undo', 'undo replace', 'notice: Nothing to undo',
      'cancel gesture', 'tools idle', 'pause player', 'player idle', 'apply squash',
    ]);
  });

  it('turning over waits its turn like the others', async () => {
    const { queue, log } = queueWithLog();
    void queue.run('turn-over');
    await queue.run('redo');
    expect(log).toEqual([
      'cancel gesture', 'tools idle', 'pause player', 'player idle', 'turn over',
      'cancel gesture', 'tools idle', 'pause player', 'player idle', 'redo', 'notice: Nothing to redo',
    ]);
  });

  it('a new sheet winds up the gesture and leaves the player to Sequences', async () => {
    const { queue, log } = queueWithLog();
    await queue.run('new-sheet');
    expect(log).toEqual(['cancel gesture', 'tools idle', 'new sheet']);
  });

  it('reports a failure and goes on with the next command; whenIdle waits for both', async () => {
    const { queue, log } = queueWithLog({ squash: () => { throw new Error('no view'); } });
    void queue.run('squash');
    void queue.run('redo');
    await queue.whenIdle();
    expect(log.filter((line) => !/idle|cancel|pause/.test(line))).toEqual(['error: no view', 'redo', 'notice: Nothing to redo']);
  });

  it('squashes nothing before there is paper', async () => {
    const { queue, log } = queueWithLog({ squash: () => null });
    await queue.run('squash');
    expect(log.some((line) => line.startsWith('apply'))).toBe(false);
  });
});

describe('squash along the view', () => {
  it('flattens towards the plane through the middle of the bounding box', () => {
    const positions = new Float32Array([0, 0, 0, 1, 0, 0.5, 1, 2, 0.25, -1, 1, -0.5]);
    expect(modelCentre(positions)).toEqual([0, 1, 0]);
    expect(squashAlongView(positions, [0, 0, -1])).toEqual({ kind: 'squash', direction: [0, 0, -1], point: [0, 1, 0], factor: 1 });
  });
});
