// The sequence on the page: the player, the step list that shows it, and
// Sequences (open, share, new sheet) talking to the page through a
// SequencesView made of its widgets: the step list shows replay progress and
// captions, the notice the messages, the question dialog asks.

import type { PaperSession } from '../paper-session';
import type { Autosave } from '../sequence/autosave';
import { fetchJson } from '../sequence/gallery';
import { SequencePlayer } from '../sequence/player';
import { Sequences } from '../sequence/sequences';
import type { SequencesView } from '../sequence/sequences-view';
import type { ConfirmDialog } from './confirm-dialog';
import type { Notice } from './notice';
import { StepList, type StepListElements } from './step-list';

export function sequencesViewOf(steps: StepList, notice: Notice, confirm: ConfirmDialog): SequencesView {
  return {
    showReplayProgress: (done, total) => steps.showReplayProgress(done, total),
    setCaptions: (captions) => steps.setCaptions(captions),
    notify: (message, options) => notice.show(message, options),
    ask: (question) => confirm.ask(question),
  };
}

export interface SequencePanelParts {
  session: PaperSession;
  steps: StepListElements;
  notice: Notice;
  confirm: ConfirmDialog;
  /** Null: nothing is saved (the kiosk, or no storage). */
  autosave: Autosave | null;
  /** The page's address now (location.href): the base of share links. */
  pageAddress: () => string;
  /** Before the player moves: ends the gesture in progress. */
  beforeMove: () => Promise<void>;
  /** Shows whether Undo and Redo can do anything (Undo also when it can bring back a replaced fold). */
  showHistory: (canUndo: boolean, canRedo: boolean) => void;
}

export interface SequencePanel {
  readonly player: SequencePlayer;
  readonly stepList: StepList;
  readonly sequences: Sequences;
  /** The history changed (or what Undo can bring back): shows it and saves the sequence. */
  historyChanged(): void;
}

export function mountSequencePanel(parts: SequencePanelParts): SequencePanel {
  const { session } = parts;
  const player = new SequencePlayer(session, { beforeMove: parts.beforeMove, onChange: () => stepList.update() });
  const stepList = new StepList(parts.steps, player, () => session.history?.allEntries.map((entry) => entry.operation) ?? []);
  const sequences = new Sequences({
    session,
    player,
    view: sequencesViewOf(stepList, parts.notice, parts.confirm),
    autosave: parts.autosave,
    pageAddress: parts.pageAddress,
    fetchJson,
    copyText: (text) => navigator.clipboard.writeText(text),
    onReplacedChange: () => historyChanged(),
  });
  parts.steps.cancelReplay.addEventListener('click', () => void sequences.cancelOpen());
  function historyChanged(): void {
    const h = session.history;
    parts.showHistory(Boolean(h?.canUndo) || sequences.canUndoReplace, Boolean(h?.canRedo));
    stepList.update();
    sequences.save();
  }
  return { player, stepList, sequences, historyChanged };
}
