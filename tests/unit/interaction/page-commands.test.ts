// What each toolbar button and shortcut does (runPageCommand): the view and
// the panels change at once, the paper's commands go through the queue.

import { describe, expect, it } from 'vitest';
import { runPageCommand, type PageCommand, type PageCommandTargets } from '../../../web/interaction/page-commands';

function targets() {
  const calls: string[] = [];
  const t: PageCommandTargets = {
    setTool: (tool) => void calls.push(`tool ${tool}`),
    toggleHelp: () => void calls.push('help'),
    toggleCreasePattern: () => void calls.push('crease pattern'),
    resetView: () => void calls.push('reset view'),
    share: () => (calls.push('share'), Promise.resolve('shared')),
    queue: {
      run: (command) => (calls.push(`queued ${command}`), Promise.resolve(`ran ${command}`)),
      whenIdle: () => (calls.push('when idle'), Promise.resolve('idle')),
    },
  };
  return { calls, t };
}

describe('runPageCommand', () => {
  it.each([
    ['tool.crease', ['tool crease', 'when idle'], 'idle'],
    ['tool.fold', ['tool fold', 'when idle'], 'idle'],
    ['help', ['help', 'when idle'], 'idle'],
    ['toggle-crease-pattern', ['crease pattern', 'when idle'], 'idle'],
    ['reset-view', ['reset view', 'when idle'], 'idle'],
    ['share', ['share'], 'shared'],
    ['undo', ['queued undo'], 'ran undo'],
    ['redo', ['queued redo'], 'ran redo'],
    ['squash', ['queued squash'], 'ran squash'],
    ['turn-over', ['queued turn-over'], 'ran turn-over'],
    ['new-sheet', ['queued new-sheet'], 'ran new-sheet'],
  ] as [PageCommand, string[], string][])('%s', async (command, expected, result) => {
    const { calls, t } = targets();
    await expect(runPageCommand(command, t)).resolves.toBe(result);
    expect(calls).toEqual(expected);
  });
});
