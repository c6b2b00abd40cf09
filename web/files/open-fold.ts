// Opening a .fold file (from "Open…" or dropped on the page): parsed by
// ../sequence/fold-import.ts, then
// - a crease pattern from another tool: a fresh sheet creased along it (a
//   new history starts there);
// - a Tsuru file: its sequence, through the SequenceOpener.
// Before either replaces work (a history with anything in it), the person
// is asked. A file that cannot be opened gets its reason on screen and the
// paper stays exactly as it was.

import { FoldFileError, MAX_FOLD_FILE_LENGTH, openFoldFile } from '../sequence/fold-import';
import { ReplayCancelledError } from '../sequence/sequences';
import { SolverRequestError } from '../solver/client';
import type { Question } from '../ui/confirm-dialog';
import type { SequenceOpener } from './sequence-opener';

export type OpenResult = 'opened' | 'cancelled' | 'failed';

export interface OpenFoldDeps {
  /** Undo entries (done and undone) the current paper has: more than none is work to ask about. */
  workSteps(): number;
  openCreasePattern(segments: Float64Array): Promise<void>;
  sequences: SequenceOpener;
  ask(question: Question): Promise<boolean>;
  show(message: string, options?: { tone?: 'info' | 'error' }): void;
  /** Ends any gesture in progress before the paper is replaced. */
  beforeChange(): Promise<void>;
}

/** Why the solver refused, in its own words. */
function solverReason(error: unknown): string {
  if (error instanceof SolverRequestError) return error.solverMessage;
  return error instanceof Error ? error.message : String(error);
}

const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? '' : 's'}`;

export async function openFoldText(text: string, fileName: string, deps: OpenFoldDeps): Promise<OpenResult> {
  let opened;
  try {
    opened = openFoldFile(text);
  } catch (error) {
    if (!(error instanceof FoldFileError)) throw error;
    deps.show(`${fileName} cannot be opened: ${error.message}`, { tone: 'error' });
    return 'failed';
  }
  const name = opened.title ?? fileName;
  const steps = deps.workSteps();
  if (steps > 0) {
    const replace = await deps.ask({
      title: `Open “${name}”?`,
      message: `It replaces the paper you are folding (${plural(steps, 'step')}, undo included). Export it as FOLD first to keep it.`,
      confirm: 'Replace my paper',
      cancel: 'Keep folding',
    });
    if (!replace) return 'cancelled';
  }
  await deps.beforeChange();
  try {
    if (opened.kind === 'creasePattern') {
      await deps.openCreasePattern(opened.segments);
      deps.show(`Opened “${name}”: ${plural(opened.segments.length / 4, 'crease')}, unfolded`);
    } else {
      await deps.sequences.openSequence(opened.operations, opened.title);
      deps.show(`Opened “${name}”: ${plural(opened.operations.length, 'step')}`);
    }
    return 'opened';
  } catch (error) {
    if (error instanceof ReplayCancelledError) {
      deps.show(`Opening ${fileName} stopped at your request. Your paper is as it was.`);
      return 'cancelled';
    }
    const what = opened.kind === 'creasePattern' ? 'This crease pattern cannot be folded' : 'This fold sequence cannot be replayed';
    deps.show(`${fileName} cannot be opened. ${what}: ${solverReason(error)}`, { tone: 'error' });
    return 'failed';
  }
}

/** Reads a File as text, refusing one far too large before reading it. */
export async function readFoldFile(file: File): Promise<string> {
  // UTF-8 takes at most 4 bytes per character.
  if (file.size > 4 * MAX_FOLD_FILE_LENGTH) throw new FoldFileError('This file is too large to be a fold Tsuru can open.');
  return file.text();
}
