// What each toolbar button and each shortcut does. The view and the panels
// change at once; the commands that change the paper go through the
// CommandQueue, one after another.

import type { Shortcut } from '../tools/shortcuts';
import type { ToolId } from '../tools/tool';
import type { ToolbarCommand } from '../ui/toolbar';
import type { CommandQueue } from './command-queue';

export type PageCommand = ToolbarCommand | Shortcut;

export interface PageCommandTargets {
  setTool(tool: ToolId): void;
  toggleHelp(): void;
  toggleCreasePattern(): void;
  resetView(): void;
  /** Copies the share link (and says so). */
  share(): Promise<unknown>;
  queue: Pick<CommandQueue, 'run' | 'whenIdle'>;
}

/** Runs a command; resolves when it is done (for the instant ones, when the commands queued before it are). */
export function runPageCommand(command: PageCommand, targets: PageCommandTargets): Promise<unknown> {
  switch (command) {
    case 'tool.crease':
    case 'tool.fold':
      targets.setTool(command === 'tool.crease' ? 'crease' : 'fold');
      break;
    case 'help':
      targets.toggleHelp();
      break;
    case 'toggle-crease-pattern':
      targets.toggleCreasePattern();
      break;
    case 'reset-view':
      targets.resetView();
      break;
    case 'share':
      return targets.share();
    default:
      return targets.queue.run(command);
  }
  return targets.queue.whenIdle();
}
