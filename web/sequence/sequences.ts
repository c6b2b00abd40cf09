// The sequence as a whole, in the page: opening one (a share link, a gallery
// model, the autosaved session, a file), replaying it with progress and an
// animated play-through that can be skipped, sharing it as a link, a new
// sheet, and the questions asked before anything the user made is replaced.
// It shows and asks through a SequencesView, and drives the paper through the
// part of the session it needs (SequencesSession).
//
// The rule: nothing the user made is lost. Opening a link or a model over a
// fold asks first; a new sheet asks first; and each of them can be undone
// (Undo with nothing left to undo brings the replaced fold back).

import { Autosave, type LoadResult } from './autosave';
import { captionsOf, galleryModels, operationsOf, parseGallerySequence, type GallerySequence } from './gallery';
import type { PlayerHistory, SequencePlayer } from './player';
import type { RecordedOperation } from './recorded-operation';
import type { SequencesView } from './sequences-view';
import { decodeShareFragment, encodeShareFragment, ShareLinkError } from './share-link';

/** A whole history, as data: what `loadSequence` replaced, to bring it back. */
export interface HistoryState {
  initial: Uint8Array;
  steps: { operation: RecordedOperation; after: Uint8Array }[];
  position: number;
}

/** A replay stopped by `cancelReplay`: nothing changed. */
export class ReplayCancelledError extends Error {
  constructor() {
    super('the replay was stopped');
    this.name = 'ReplayCancelledError';
  }
}

/** The part of the PaperSession that Sequences drives. */
export interface SequencesSession {
  /** The operations of the current state, oldest first. */
  readonly operations: RecordedOperation[];
  readonly history: (PlayerHistory & { readonly redoCount: number }) | null;
  /** Replaces the history with a replayed sequence at step `position`; resolves to the history replaced. */
  loadSequence(operations: readonly RecordedOperation[], position?: number): Promise<HistoryState>;
  newSheet(): Promise<HistoryState>;
  restoreHistory(state: HistoryState): Promise<void>;
  /** Stops the replay under way (its `loadSequence` rejects with ReplayCancelledError); false when there is none. */
  cancelReplay(): boolean;
}

/** What the page's address asks for at start: a share link's fragment (`#v1.…`) or a gallery model (`?model=`). */
export interface StartAddress {
  fragment: string | null;
  model: string | null;
}

export interface SequencesDeps {
  session: SequencesSession;
  player: SequencePlayer;
  view: SequencesView;
  /** Null when there is no storage (private mode, tests): nothing is saved. */
  autosave: Autosave | null;
  /** The page's address now (location.href): the base of share links. */
  pageAddress: () => string;
  fetchJson: (path: string) => Promise<unknown>;
  copyText: (text: string) => Promise<void>;
  /** Whether Undo can bring a replaced fold back changed. */
  onReplacedChange?: () => void;
}

export type OpenSource = 'link' | 'model' | 'file' | 'api';

export class Sequences {
  /** The fold replaced by the last open / new sheet, for one undo. */
  private replaced: HistoryState | null = null;
  private opening: Promise<unknown> = Promise.resolve();
  private starting: Promise<unknown> = Promise.resolve();
  /** Gallery models fetched so far: a model file does not change while the page is open. */
  private readonly gallery = new Map<string, GallerySequence>();

  constructor(private readonly d: SequencesDeps) {}

  private setReplaced(state: HistoryState | null): void {
    this.replaced = state;
    this.d.onReplacedChange?.();
  }

  /** Whether Undo, with nothing left to undo, can bring back a replaced fold. */
  get canUndoReplace(): boolean {
    return this.replaced !== null;
  }

  /** Resolves when no open, replay or play-through is under way. */
  async whenIdle(): Promise<void> {
    await this.starting.catch(() => {});
    await this.opening.catch(() => {});
    await this.d.player.whenIdle();
  }

  /**
   * The link that opens the current sequence (the steps shown; later, undone
   * ones are not shared): `base` and the fragment; by default the page's
   * address without its fragment and `?model=`.
   */
  shareLink(base = this.pageBase()): string {
    return `${base}${encodeShareFragment(this.d.session.operations)}`;
  }

  private pageBase(): string {
    return this.d.pageAddress().replace(/#.*$/, '').replace(/[?&]model=[^&#]*/, '').replace(/\?$/, '');
  }

  /** Copies the share link, and says so. */
  async share(): Promise<string> {
    const ops = this.d.session.operations;
    const link = this.shareLink();
    if (ops.length === 0) {
      this.d.view.notify('Fold something first: the link holds the steps you made.');
      return link;
    }
    try {
      await this.d.copyText(link);
      this.d.view.notify(`Link copied: ${ops.length} step${ops.length === 1 ? '' : 's'}, ${link.length} characters. Whoever opens it sees the fold made step by step.`);
    } catch {
      this.d.view.notify(`Copy this link to share the fold: ${link}`, { sticky: true });
    }
    return link;
  }

  /**
   * At start: the autosaved session, then what the address asks for (read by
   * `takeAddress` once the autosave is back), asking before it replaces a fold.
   */
  start(takeAddress: () => StartAddress): Promise<void> {
    const run = this.startNow(takeAddress);
    this.starting = run;
    return run;
  }

  private async startNow(takeAddress: () => StartAddress): Promise<void> {
    await this.restoreAutosave();
    const { fragment, model } = takeAddress();
    if (fragment !== null) {
      await this.openLink(fragment, { ask: true });
    } else if (model !== null) {
      await this.openModel(model, { ask: true });
    }
  }

  /** Opens a share link (or its fragment). Hostile or broken links get a message; the paper stays. */
  openLink(linkOrFragment: string, { ask = true, play = true } = {}): Promise<boolean> {
    let ops: RecordedOperation[];
    try {
      ops = decodeShareFragment(linkOrFragment);
    } catch (error) {
      const message = error instanceof ShareLinkError ? error.message : 'This link cannot be opened.';
      this.d.view.notify(`${message} Your paper is as it was.`, { tone: 'error', sticky: true });
      return Promise.resolve(false);
    }
    return this.open(ops, { source: 'link', ask, play, captions: [] });
  }

  /** Opens a gallery model by name. */
  async openModel(name: string, { ask = true, play = true } = {}): Promise<boolean> {
    if (!(galleryModels as readonly string[]).includes(name)) {
      this.d.view.notify(`There is no model "${name.slice(0, 40)}" in the gallery. Try: ${galleryModels.join(', ')}.`, { tone: 'error' });
      return false;
    }
    let sequence: GallerySequence;
    try {
      sequence = await this.galleryModel(name);
    } catch (error) {
      this.d.view.notify(`The model "${name}" could not be loaded (${error instanceof Error ? error.message : String(error)}).`, { tone: 'error' });
      return false;
    }
    return this.open(operationsOf(sequence), {
      source: 'model',
      ask,
      play,
      captions: captionsOf(sequence),
      title: sequence.title,
    });
  }

  /** A gallery model, fetched once and checked as any untrusted input; rejects when it cannot be loaded. */
  async galleryModel(name: string): Promise<GallerySequence> {
    const cached = this.gallery.get(name);
    if (cached) return cached;
    const sequence = parseGallerySequence(await this.d.fetchJson(`gallery/${name}.json`));
    this.gallery.set(name, sequence);
    return sequence;
  }

  /** Opens a file's sequence (open-fold.ts has asked already); a step that cannot be made rejects with the reason. */
  async openSequence(operations: readonly RecordedOperation[], title: string | null): Promise<void> {
    await this.open(operations, { source: 'file', ask: false, play: false, title: title ?? undefined, reportErrors: false });
  }

  /**
   * Shows a sequence at step `position` (all of it by default), replayed,
   * without a question or a message, and not kept for Undo to bring back:
   * the kiosk's models and its visitors' sheets.
   */
  async present(operations: readonly RecordedOperation[], position = operations.length): Promise<void> {
    this.d.player.pause();
    await this.d.player.whenIdle();
    await this.d.session.loadSequence(operations, position);
  }

  /**
   * Opens a sequence: asks first when it would replace a fold, replays it in
   * the worker (with progress), then plays it through from the start,
   * animated, unless `play` is false (then it shows the last step).
   */
  open(
    ops: readonly RecordedOperation[],
    options: {
      source: OpenSource;
      ask?: boolean;
      play?: boolean;
      captions?: (string | null)[];
      title?: string;
      /** False: a replay that fails rejects (with the session's error, which names the step) instead of showing the message itself. */
      reportErrors?: boolean;
    },
  ): Promise<boolean> {
    const run = this.opening.catch(() => {}).then(async () => {
      const { session, player, view } = this.d;
      if (options.ask !== false && !(await this.mayReplace(options.source, options.title))) return false;
      player.pause();
      await player.whenIdle();
      view.showReplayProgress(0, ops.length);
      try {
        const previous = await session.loadSequence(ops, options.play === false ? ops.length : 0);
        this.setReplaced(previous.steps.length > 0 ? previous : this.replaced);
      } catch (error) {
        if (error instanceof ReplayCancelledError && options.reportErrors !== false) {
          view.notify('Opening stopped at your request. Your paper is as it was.');
          return false;
        }
        if (options.reportErrors === false) throw error;
        const message = error instanceof Error ? error.message : String(error);
        view.notify(`This sequence could not be replayed: ${message}. Your paper is as it was.`, { tone: 'error', sticky: true });
        return false;
      } finally {
        view.showReplayProgress(null);
      }
      view.setCaptions(options.captions ?? []);
      if (options.title) view.notify(`${options.title}: ${ops.length} steps`);
      if (options.play !== false && ops.length > 0) void player.play();
      return true;
    });
    this.opening = run;
    return run;
  }

  /** Stops the open under way (its replay in the worker); false when none is replaying. */
  cancelOpen(): boolean {
    return this.d.session.cancelReplay();
  }

  /** "New sheet": asks when there is a fold, and can be undone. */
  async newSheet(): Promise<void> {
    const { session, view } = this.d;
    if ((session.history?.stepCount ?? 0) > 0) {
      const yes = await view.ask({
        title: 'Start a new sheet?',
        message: 'The fold on screen is put away; Undo brings it back.',
        confirm: 'New sheet',
        cancel: 'Keep folding',
      });
      if (!yes) return;
    }
    this.d.player.pause();
    await this.d.player.whenIdle();
    const previous = await session.newSheet();
    if (previous.steps.length > 0) this.setReplaced(previous);
    view.setCaptions([]);
    view.notify('A new sheet. Undo brings the last fold back.');
  }

  /** Undo with nothing left to undo: brings back the fold the last open or new sheet replaced. */
  async undoReplace(): Promise<boolean> {
    const state = this.replaced;
    if (!state) return false;
    this.setReplaced(null);
    this.d.player.pause();
    await this.d.player.whenIdle();
    await this.d.session.restoreHistory(state);
    this.d.view.setCaptions([]);
    this.d.view.notify('The earlier fold is back.');
    return true;
  }

  /**
   * Before a gesture is committed at a past step: the later steps would be
   * dropped. Resolves to true to go on.
   */
  async mayDropLaterSteps(): Promise<boolean> {
    const later = this.d.session.history?.redoCount ?? 0;
    if (later === 0) return true;
    return this.d.view.ask({
      title: `Drop the ${later} later step${later === 1 ? '' : 's'}?`,
      message: `You are folding from step ${this.d.session.history?.undoCount ?? 0}. Folding here replaces what came after it.`,
      confirm: 'Drop them and fold here',
      cancel: 'Cancel this fold',
    });
  }

  /** Saves the session (the whole log, redo steps included, and the position). */
  save(): void {
    const history = this.d.session.history;
    if (!history || !this.d.autosave) return;
    this.d.autosave.save({ operations: history.allEntries.map((e) => e.operation), position: history.undoCount });
  }

  private async restoreAutosave(): Promise<void> {
    if (!this.d.autosave) return;
    let result: LoadResult;
    try {
      result = await this.d.autosave.load();
    } catch {
      return; // storage unavailable: nothing to restore
    }
    if (result.kind === 'unreadable') {
      this.d.view.notify(result.message, { tone: 'error' });
      return;
    }
    if (result.kind === 'restored' && result.session.operations.length > 0) {
      const { operations, position } = result.session;
      try {
        await this.d.session.loadSequence(operations, position);
      } catch (error) {
        const kept = await this.d.autosave.setAside().catch(() => 'the saved data is still there');
        if (error instanceof ReplayCancelledError) {
          this.d.view.notify(`Reopening the fold saved on this device was stopped; a fresh sheet was started, and ${kept}.`);
          return;
        }
        this.d.view.notify(`The fold saved on this device could not be replayed (${error instanceof Error ? error.message : String(error)}); a fresh sheet was started, and ${kept}.`, { tone: 'error' });
      }
    }
  }

  private async mayReplace(source: OpenSource, title?: string): Promise<boolean> {
    if ((this.d.session.history?.stepCount ?? 0) === 0 || source === 'api') return true;
    const what = source === 'link' ? 'the shared fold' : source === 'model' ? (title ?? 'this model') : 'this file';
    return this.d.view.ask({
      title: `Open ${what}?`,
      message: 'It replaces the fold on screen; Undo brings your fold back.',
      confirm: 'Open it',
      cancel: 'Keep my fold',
    });
  }
}
