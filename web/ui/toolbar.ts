// The folding toolbar: tool buttons (a pressed state each, aria-pressed),
// the commands (turn over, squash, undo, redo, share, new sheet), the crease-pattern
// toggle, help and the view from above. DOM buttons, so the keyboard and
// screen readers reach every one of them.

import type { ToolId } from '../tools/tool';

export type ToolbarCommand = 'turn-over' | 'squash' | 'undo' | 'redo' | 'toggle-crease-pattern' | 'help' | 'share' | 'new-sheet' | 'reset-view';

export interface ToolbarElements {
  tools: Record<ToolId, HTMLButtonElement>;
  commands: Record<ToolbarCommand, HTMLButtonElement>;
}

/** How long a tool button glows after the app switched to it on its own (ms). */
const suggestedGlowMs = 1600;

export class Toolbar {
  private glowTimer: ReturnType<typeof setTimeout> | null = null;

  constructor(
    private readonly elements: ToolbarElements,
    handlers: { onTool: (tool: ToolId) => void; onCommand: (command: ToolbarCommand) => void },
  ) {
    for (const [tool, button] of Object.entries(elements.tools) as [ToolId, HTMLButtonElement][]) {
      button.addEventListener('click', () => handlers.onTool(tool));
    }
    for (const [command, button] of Object.entries(elements.commands) as [ToolbarCommand, HTMLButtonElement][]) {
      button.addEventListener('click', () => handlers.onCommand(command));
    }
  }

  /** Shows the active tool; a switch the app made by itself glows for a moment, so that it is seen. */
  showTool(active: ToolId, suggested = false): void {
    for (const [tool, button] of Object.entries(this.elements.tools) as [ToolId, HTMLButtonElement][]) {
      button.setAttribute('aria-pressed', String(tool === active));
      button.classList.remove('suggested');
    }
    if (this.glowTimer !== null) clearTimeout(this.glowTimer);
    if (suggested) {
      const button = this.elements.tools[active];
      // Restart the animation even when the same button glows twice in a row.
      void button.offsetWidth;
      button.classList.add('suggested');
      this.glowTimer = setTimeout(() => button.classList.remove('suggested'), suggestedGlowMs);
    }
  }

  showHistory(canUndo: boolean, canRedo: boolean): void {
    this.elements.commands.undo.disabled = !canUndo;
    this.elements.commands.redo.disabled = !canRedo;
  }

  showCreasePattern(shown: boolean): void {
    this.elements.commands['toggle-crease-pattern'].setAttribute('aria-pressed', String(shown));
  }
}
