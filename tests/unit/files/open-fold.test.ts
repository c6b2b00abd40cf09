// Opening a .fold file's text: what is parsed goes where it belongs, work is
// asked about before it is replaced, and every refusal reaches the person as
// a message with the paper left alone.

import { describe, expect, it } from 'vitest';
import { openFoldText, type OpenFoldDeps } from '../../../web/files/open-fold';
import type { Question } from '../../../web/ui/confirm-dialog';
import { ReplayCancelledError } from '../../../web/sequence/sequences';
import { SolverRequestError } from '../../../web/solver/client';

const square = { vertices_coords: [[0, 0], [1, 0], [1, 1], [0, 1]], edges_vertices: [[0, 1], [1, 2], [2, 3], [3, 0]], edges_assignment: ['B', 'B', 'B', 'B'] };
const diagonal = JSON.stringify({ ...square, edges_vertices: [...square.edges_vertices, [0, 2]], edges_assignment: [...square.edges_assignment, 'V'] });
const sequence = JSON.stringify({ ...square, file_title: 'Crane', 'tsuru:ops': [{ kind: 'crease', segments: [0, 0, 1, 1] }] });

function fakes(options: { steps?: number; answer?: boolean; solverRefuses?: string; stopped?: boolean } = {}) {
  const calls: string[] = [];
  const questions: Question[] = [];
  const messages: { message: string; tone: string }[] = [];
  const deps: OpenFoldDeps = {
    workSteps: () => options.steps ?? 0,
    openCreasePattern: async (segments) => {
      calls.push(`pattern ${Array.from(segments).join(',')}`);
      if (options.solverRefuses) throw new SolverRequestError('replay', options.solverRefuses);
      if (options.stopped) throw new ReplayCancelledError();
    },
    sequences: {
      openSequence: async (operations, title) => {
        calls.push(`sequence ${operations.length} ${title}`);
      },
    },
    ask: async (question) => {
      questions.push(question);
      return options.answer ?? false;
    },
    show: (message, opts) => messages.push({ message, tone: opts?.tone ?? 'info' }),
    beforeChange: async () => void calls.push('beforeChange'),
  };
  return { deps, calls, questions, messages };
}

describe('openFoldText', () => {
  it('opens a crease pattern on a fresh sheet without asking when there is no work', async () => {
    const { deps, calls, questions, messages } = fakes();
    expect(await openFoldText(diagonal, 'cp.fold', deps)).toBe('opened');
    expect(questions).toEqual([]);
    expect(calls).toEqual(['beforeChange', 'pattern 0,0,1,1']);
    expect(messages).toEqual([{ message: 'Opened “cp.fold”: 1 crease, unfolded', tone: 'info' }]);
  });

  it('hands a Tsuru file to the sequence opener, with its title', async () => {
    const { deps, calls } = fakes();
    expect(await openFoldText(sequence, 'x.fold', deps)).toBe('opened');
    expect(calls).toEqual(['beforeChange', 'sequence 1 Crane']);
  });

  it('asks before replacing work, and keeps it when told to', async () => {
    const kept = fakes({ steps: 3, answer: false });
    expect(await openFoldText(sequence, 'x.fold', kept.deps)).toBe('cancelled');
    expect(kept.questions[0]).toMatchObject({ title: 'Open “Crane”?', confirm: 'Replace my paper', cancel: 'Keep folding' });
    expect(kept.questions[0]!.message).toContain('3 steps');
    expect(kept.calls).toEqual([]);

    const replaced = fakes({ steps: 3, answer: true });
    expect(await openFoldText(sequence, 'x.fold', replaced.deps)).toBe('opened');
    expect(replaced.calls).toEqual(['beforeChange', 'sequence 1 Crane']);
  });

  it('a broken file: its reason on screen, no question, nothing touched', async () => {
    const { deps, calls, questions, messages } = fakes({ steps: 2 });
    expect(await openFoldText('{"vertices_coords": [[0, 0]', 'bad.fold', deps)).toBe('failed');
    expect(messages).toEqual([{ message: 'bad.fold cannot be opened: This file is not a FOLD file (it is not JSON).', tone: 'error' }]);
    expect(questions).toEqual([]);
    expect(calls).toEqual([]);
  });

  it('an open stopped by the person says so, not that the file is broken', async () => {
    const { deps, messages } = fakes({ stopped: true });
    expect(await openFoldText(diagonal, 'cp.fold', deps)).toBe('cancelled');
    expect(messages).toEqual([{ message: 'Opening cp.fold stopped at your request. Your paper is as it was.', tone: 'info' }]);
  });

  it("the solver's refusal, without the request's name", async () => {
    const { deps, messages } = fakes({ solverRefuses: 'the crease pattern has a face that is not convex' });
    expect(await openFoldText(diagonal, 'cp.fold', deps)).toBe('failed');
    expect(messages).toEqual([
      { message: 'cp.fold cannot be opened. This crease pattern cannot be folded: the crease pattern has a face that is not convex', tone: 'error' },
    ]);
  });
});
