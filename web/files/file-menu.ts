// The File menu: open a .fold file (also by dropping it on the page), and
// export the fold as FOLD, the crease pattern as SVG, the view as PNG and
// the replay as WebM. The same actions back window.tsuru's export calls.

import { recordCreasePattern } from '../sequence/recorded-operation';
import { toFold, type FoldFile } from '../fold-export';
import type { PaperSession } from '../paper-session';
import { FoldFileError } from '../sequence/fold-import';
import type { ConfirmDialog } from '../ui/confirm-dialog';
import { creasePatternSvg } from './crease-pattern-svg';
import { download } from './download';
import { openFoldText, readFoldFile, type OpenResult } from './open-fold';
import { recordVideo, RecordingDialog, type PlaySequence } from './record-video';
import type { SequenceOpener } from './sequence-opener';

export interface FileMenuElements {
  menu: HTMLDetailsElement;
  open: HTMLButtonElement;
  input: HTMLInputElement;
  exportFold: HTMLButtonElement;
  exportSvg: HTMLButtonElement;
  exportPng: HTMLButtonElement;
  exportVideo: HTMLButtonElement;
  videoDialog: HTMLDialogElement;
  /** Where a dropped .fold file opens (the whole page). */
  dropTarget: HTMLElement;
}

export interface FileMenuDeps {
  /** The page's one question dialog. */
  confirm: ConfirmDialog;
  session: PaperSession;
  canvas: HTMLCanvasElement;
  /** The view as an image, rendered now. */
  renderImage(type: string): Promise<Blob>;
  requestFrame(): void;
  /** Plays the sequence on the canvas for the video. */
  play: PlaySequence;
  sequences: SequenceOpener;
  notify(message: string, options?: { tone?: 'info' | 'error' }): void;
  /** Ends any gesture in progress before the paper is replaced. */
  beforeChange(): Promise<void>;
}

export interface FileActions {
  /** FOLD 1.2: the crease pattern, the folded form and a frame per step (see fold-export.ts). */
  exportFold(): Promise<FoldFile>;
  exportSvg(): string;
  exportPng(): Promise<Blob>;
  recordVideo(): Promise<Blob>;
  /** Opens the text of a .fold file as a dropped file would be. */
  openText(text: string, fileName: string): Promise<OpenResult>;
}

const baseName = 'tsuru';

export function mountFileMenu(elements: FileMenuElements, deps: FileMenuDeps): FileActions {
  const { session } = deps;
  const confirm = deps.confirm;
  const recording = new RecordingDialog(elements.videoDialog);
  // One file action at a time: a second open waits for the first.
  let queue: Promise<unknown> = Promise.resolve();
  const serially = <T>(run: () => Promise<T>): Promise<T> => {
    const next = queue.then(run, run);
    queue = next.catch(() => {});
    return next;
  };

  function model() {
    if (!session.model) throw new Error('the paper is not loaded yet');
    return session.model;
  }

  const actions: FileActions = {
    async exportFold() {
      await session.ready();
      const { now, steps } = await session.foldModels();
      return toFold(now, steps);
    },
    exportSvg: () => creasePatternSvg(model()),
    exportPng: () => deps.renderImage('image/png'),
    recordVideo: () =>
      serially(async () => {
        await deps.beforeChange();
        const signal = recording.begin();
        try {
          return await recordVideo(deps.canvas, deps.play, {
            requestFrame: deps.requestFrame,
            onProgress: (fraction) => recording.show(fraction),
            signal,
          });
        } finally {
          recording.end();
        }
      }),
    openText: (text, fileName) =>
      serially(() =>
        openFoldText(text, fileName, {
          workSteps: () => session.history?.stepCount ?? 0,
          // A crease pattern is the first step of a new sequence, so links, autosave and undo carry it.
          openCreasePattern: (segments) => deps.sequences.openSequence([recordCreasePattern(segments)], null),
          sequences: deps.sequences,
          ask: (question) => confirm.ask(question),
          show: deps.notify,
          beforeChange: deps.beforeChange,
        }),
      ),
  };

  const closeMenu = () => (elements.menu.open = false);
  const failed = (what: string) => (error: unknown) => {
    if (error instanceof DOMException && error.name === 'AbortError') return;
    deps.notify(`${what}: ${error instanceof Error ? error.message : String(error)}`, { tone: 'error' });
  };

  async function openFile(file: File): Promise<void> {
    let text: string;
    try {
      text = await readFoldFile(file);
    } catch (error) {
      const message = error instanceof FoldFileError ? error.message : 'it could not be read.';
      deps.notify(`${file.name} cannot be opened: ${message}`, { tone: 'error' });
      return;
    }
    await actions.openText(text, file.name);
  }

  elements.open.addEventListener('click', () => {
    closeMenu();
    elements.input.click();
  });
  elements.input.addEventListener('change', () => {
    const file = elements.input.files?.[0];
    elements.input.value = ''; // the same file can be chosen again
    if (file) openFile(file).catch(failed('The file could not be opened'));
  });
  /** An export item: closes the menu, makes the file and downloads it, or says what could not be made. */
  const exportFrom = (item: HTMLElement, make: () => Blob | Promise<Blob>, fileName: string, failure: string) =>
    item.addEventListener('click', () => {
      closeMenu();
      (async () => download(await make(), fileName))().catch(failed(failure));
    });
  const foldBlob = async () => new Blob([JSON.stringify(await actions.exportFold(), null, 1)], { type: 'application/json' });
  exportFrom(elements.exportFold, foldBlob, `${baseName}.fold`, 'The FOLD file could not be made');
  const svgBlob = () => new Blob([actions.exportSvg()], { type: 'image/svg+xml' });
  exportFrom(elements.exportSvg, svgBlob, `${baseName}-crease-pattern.svg`, 'The crease pattern could not be exported');
  exportFrom(elements.exportPng, () => actions.exportPng(), `${baseName}.png`, 'The picture could not be made');
  exportFrom(elements.exportVideo, () => actions.recordVideo(), `${baseName}.webm`, 'The video could not be recorded');
  elements.menu.addEventListener('keydown', (event) => {
    if (event.key === 'Escape' && elements.menu.open) {
      event.stopPropagation();
      closeMenu();
      elements.menu.querySelector('summary')?.focus();
    }
  });

  // Dropping a file anywhere on the page opens it.
  const target = elements.dropTarget;
  const carriesFiles = (event: DragEvent) => event.dataTransfer?.types.includes('Files') ?? false;
  target.addEventListener('dragover', (event) => {
    if (!carriesFiles(event)) return;
    event.preventDefault();
    event.dataTransfer!.dropEffect = 'copy';
    target.dataset['dropping'] = 'true';
  });
  target.addEventListener('dragleave', (event) => {
    if (event.relatedTarget === null) delete target.dataset['dropping'];
  });
  target.addEventListener('drop', (event) => {
    if (!carriesFiles(event)) return;
    event.preventDefault();
    delete target.dataset['dropping'];
    const file = event.dataTransfer?.files[0];
    if (file) openFile(file).catch(failed('The file could not be opened'));
  });

  return actions;
}
