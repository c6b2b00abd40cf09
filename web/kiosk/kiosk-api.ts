// `window.tsuru.kiosk`: the exhibit's state and test hooks, in kiosk mode.

import type { ToolId } from '../tools/tool';
import type { KioskPhase } from './kiosk-view';
import type { KioskOptions } from './options';
import type { Language } from './strings';
import type { VisitorFold } from './visitor-folds';

export interface TsuruKioskApi {
  state(): {
    phase: KioskPhase;
    language: Language;
    /** The gallery model on screen (null: a visitor's own sheet). */
    model: string | null;
    step: number;
    steps: number;
    caption: string | null;
    /** Seconds left in the "still folding?" countdown (0 outside it). */
    countdown: number;
    tool: ToolId;
    qrShown: boolean;
    /** Attract-loop models started so far. */
    modelsShown: number;
    visitorSessions: number;
    wakeLock: boolean;
  };
  options(): KioskOptions;
  /** Default actions the lockdown prevented, by kind. */
  blocked(): Record<string, number>;
  /** The link in the QR code shown (the panel or the countdown), or null. */
  qrText(): string | null;
  /** The visitors' folds kept on this machine. */
  visitorFolds(): VisitorFold[];
}
