// What the kiosk drives: the handle the app gives it at start. The kiosk
// sits above the session, the player and Sequences, and below the app, which
// implements this interface (so the kiosk never imports the app).

import type { PaperSession } from '../paper-session';
import type { SequencePlayer } from '../sequence/player';
import type { Sequences } from '../sequence/sequences';
import type { ToolId } from '../tools/tool';

export interface AppHandle {
  readonly session: Pick<PaperSession, 'operations' | 'failure'>;
  readonly player: Pick<SequencePlayer, 'position' | 'length' | 'next'>;
  /** Gallery models, share links, and a sequence shown without asking. */
  readonly sequences: Pick<Sequences, 'galleryModel' | 'present' | 'shareLink'>;
  /** Asks for a frame (after the WebGL context came back). */
  requestRender(): void;
  readonly canvas: HTMLCanvasElement;
  activeTool(): ToolId;
  setTool(tool: ToolId): void;
  /** Undo or squash, queued after the commands before it, as the toolbar runs them. */
  command(command: 'undo' | 'squash'): Promise<unknown>;
  /** Cancels the gesture in progress and waits for the tools, the commands and the player to be idle. */
  settle(): Promise<void>;
  /** 'crash': the solver crashed (after the app's own message); 'tool': the tool changed. */
  on(event: 'crash' | 'tool', listener: () => void): void;
}
