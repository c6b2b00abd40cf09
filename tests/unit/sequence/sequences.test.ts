// Sequences against a scripted session and a recording view: what it asks
// and says, what it keeps for Undo, the gallery fetched once, share links.

import { describe, expect, it, vi } from 'vitest';
import { History } from '../../../web/history/history';
import { SequencePlayer } from '../../../web/sequence/player';
import type { RecordedOperation } from '../../../web/sequence/recorded-operation';
import { Autosave, BROKEN_KEY, SESSION_KEY, type KeyValueStore } from '../../../web/sequence/autosave';
import { ReplayCancelledError, Sequences, type HistoryState, type SequencesSession } from '../../../web/sequence/sequences';
import { decodeShareFragment } from '../../../web/sequence/share-link';

const crease: RecordedOperation = { kind: 'crease', segments: [0, 0.5, 1, 0.5] };
const diagonal: RecordedOperation = { kind: 'crease', segments: [0, 0, 1, 1] };
const galleryFile = {
  format: 1,
  name: 'cup',
  title: 'Drinking cup',
  steps: [
    { caption: 'Crease the middle', operation: crease },
    { caption: 'Crease the diagonal', operation: diagonal },
  ],
};

function scripted({ answer = true, hold = false, autosave = null as Autosave | null, replayFails = null as Error | null } = {}) {
  const history = new History(new Uint8Array([0]));
  const said: string[] = [];
  const fetched: string[] = [];
  /** With `hold`, a replay runs until it is stopped. */
  let held: { reject: (error: Error) => void } | null = null;
  const load = async (operations: readonly RecordedOperation[], position = operations.length): Promise<HistoryState> => {
    if (hold) await new Promise((_, reject) => (held = { reject }));
    if (replayFails) throw replayFails;
    const previous: HistoryState = {
      initial: history.initialState,
      steps: history.allEntries.map((e) => ({ operation: e.operation, after: e.after })),
      position: history.undoCount,
    };
    history.replaceWith(new Uint8Array([0]), operations.map((operation, i) => ({ operation, after: new Uint8Array([i + 1]) })), position);
    return previous;
  };
  const session: SequencesSession & ConstructorParameters<typeof SequencePlayer>[0] = {
    get operations() {
      return history.operations;
    },
    history,
    loadSequence: load,
    newSheet: () => load([]),
    restoreHistory: async (state) => history.replaceWith(state.initial, state.steps, state.position),
    gotoStep: async (n) => void history.goto(n),
    beginFold: async () => 0,
    setRotation: async () => {},
    collapseFrame: async () => {},
    cancelReplay: () => {
      if (!held) return false;
      held.reject(new ReplayCancelledError());
      held = null;
      return true;
    },
  };
  const sequences = new Sequences({
    session,
    player: new SequencePlayer(session, { delay: async () => {}, nextFrame: async () => 0, now: () => 0 }),
    view: {
      showReplayProgress: (done, total) => void said.push(done === null ? 'progress done' : `progress ${done}/${total}`),
      setCaptions: (captions) => void said.push(`captions ${captions.length}`),
      notify: (message) => void said.push(message),
      ask: async (question) => {
        said.push(`ask: ${question.title}`);
        return answer;
      },
    },
    autosave,
    pageAddress: () => 'https://tsuru.example/?model=cup#v1.old',
    fetchJson: async (path) => {
      fetched.push(path);
      return structuredClone(galleryFile);
    },
    copyText: async () => {},
  });
  return { sequences, session, history, said, fetched };
}

describe('Sequences', () => {
  it('opens a gallery model over a fold after asking, with its captions, and Undo brings the fold back', async () => {
    const { sequences, history, said } = scripted();
    await sequences.present([diagonal]);
    said.length = 0;
    expect(await sequences.openModel('cup', { play: false })).toBe(true);
    expect(said).toEqual(['ask: Open Drinking cup?', 'progress 0/2', 'progress done', 'captions 2', 'Drinking cup: 2 steps']);
    expect(history.operations).toEqual([crease, diagonal]);
    expect(sequences.canUndoReplace).toBe(true);
    expect(await sequences.undoReplace()).toBe(true);
    expect(history.operations).toEqual([diagonal]);
  });

  it('an open under way can be stopped: the paper stays as it was, and says so', async () => {
    const { sequences, history, said } = scripted({ hold: true });
    history.replaceWith(new Uint8Array([0]), [{ operation: diagonal, after: new Uint8Array([1]) }], 1);
    expect(sequences.cancelOpen()).toBe(false);
    const opening = sequences.openModel('cup', { play: false });
    await vi.waitFor(() => expect(said).toContain('progress 0/2'));
    expect(sequences.cancelOpen()).toBe(true);
    expect(await opening).toBe(false);
    expect(said.slice(-2)).toEqual(['Opening stopped at your request. Your paper is as it was.', 'progress done']);
    expect(history.operations).toEqual([diagonal]);
    expect(sequences.canUndoReplace).toBe(false);
  });

  it('a saved fold that does not replay is set aside with a message, so the next save does not lose it', async () => {
    const map = new Map<string, unknown>();
    const store: KeyValueStore = { get: async (k) => structuredClone(map.get(k)), set: async (k, v) => void map.set(k, structuredClone(v)) };
    const record = { format: 1, savedAt: 1, position: 1, operations: [crease] };
    for (const [error, message] of [
      [new Error('step 1 cannot be made'), /could not be replayed \(step 1 cannot be made\); a fresh sheet was started, and the saved data is kept/],
      [new ReplayCancelledError(), /^Reopening the fold saved on this device was stopped; a fresh sheet was started, and the saved data is kept\.$/],
    ] as const) {
      map.clear();
      map.set(SESSION_KEY, record);
      const { sequences, said } = scripted({ autosave: new Autosave(store, 0), replayFails: error });
      await sequences.start(() => ({ fragment: null, model: null }));
      expect(said.at(-1)).toMatch(message);
      expect(map.get(BROKEN_KEY)).toEqual(record);
    }
  });

  it('keeps the fold when the answer is no', async () => {
    const { sequences, history } = scripted({ answer: false });
    await sequences.present([diagonal]);
    expect(await sequences.openModel('cup', { play: false })).toBe(false);
    expect(history.operations).toEqual([diagonal]);
  });

  it('fetches a gallery model once', async () => {
    const { sequences, fetched } = scripted();
    const first = await sequences.galleryModel('cup');
    expect(await sequences.galleryModel('cup')).toBe(first);
    expect(fetched).toEqual(['gallery/cup.json']);
    expect(first.steps.map((s) => s.caption)).toEqual(['Crease the middle', 'Crease the diagonal']);
  });

  it('presents a sequence at a step without a question or a message, and keeps nothing for Undo', async () => {
    const { sequences, history, said } = scripted();
    await sequences.present([diagonal]);
    await sequences.present([crease, diagonal], 0);
    expect(said).toEqual([]);
    expect(history.undoCount).toBe(0);
    expect(history.stepCount).toBe(2);
    expect(sequences.canUndoReplace).toBe(false);
  });

  it('shares the steps shown, from the page without its fragment and ?model=, or from a given base', async () => {
    const { sequences } = scripted();
    await sequences.present([crease, diagonal], 1);
    const link = sequences.shareLink();
    expect(link.startsWith('https://tsuru.example/#v1.')).toBe(true);
    expect(decodeShareFragment(link)).toEqual([crease]);
    expect(sequences.shareLink('https://exhibit.example/').startsWith('https://exhibit.example/#v1.')).toBe(true);
  });

  it('at start opens what the address holds: the fragment first, else the model, asking over a fold', async () => {
    const { sequences, history, said } = scripted();
    await sequences.present([diagonal]);
    const link = sequences.shareLink();
    await sequences.present([]);
    await sequences.start(() => ({ fragment: link.slice(link.indexOf('#')), model: 'cup' }));
    await sequences.whenIdle();
    expect(history.operations).toEqual([diagonal]); // played through to its one step
    expect(said).toEqual(['progress 0/1', 'progress done', 'captions 0']);
    said.length = 0;
    await sequences.start(() => ({ fragment: null, model: 'cup' }));
    expect(said[0]).toBe('ask: Open Drinking cup?');
    expect(history.stepCount).toBe(2);
  });
});
