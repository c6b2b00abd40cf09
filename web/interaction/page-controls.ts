// The page's controls: the toolbar (with the tools' settings), the keys and the panels they open (help,
// the crease pattern beside the paper), wired to the tool manager and the
// command queue. What each command does is runPageCommand's
// (./page-commands); the DOM events' way to the tools is wireInput's
// (./input-wiring).

import { isMacPlatform } from '../tools/shortcuts';
import type { ToolContext } from '../tools/tool';
import { ToolManager } from '../tools/tool-manager';
import { CreasePatternToggle } from '../ui/crease-pattern-toggle';
import { HelpOverlay } from '../ui/help-overlay';
import type { Notice } from '../ui/notice';
import { mountToolSettings, type ToolSettingsElements } from '../ui/tool-settings';
import { Toolbar, type ToolbarElements } from '../ui/toolbar';
import type { CommandQueue } from './command-queue';
import { wireInput } from './input-wiring';
import { runPageCommand, type PageCommand } from './page-commands';

export interface PageControlsParts {
  toolbar: ToolbarElements;
  /** The tools' settings on the toolbar (crease sense, layers, what a fold makes, behind). */
  toolSettings: ToolSettingsElements;
  /** The element around the canvas: pointer events are taken in its capture phase. */
  view: HTMLElement;
  canvas: HTMLCanvasElement;
  /** Where the crease-pattern panel opens. */
  stage: HTMLElement;
  helpDialog: HTMLDialogElement;
  folding: ToolContext;
  notice: Notice;
  resetView(): void;
  /** Copies the share link (and says so). */
  share(): Promise<unknown>;
  /** The commands that change the paper (made after the controls: the queue needs their tool manager). */
  queue(): Pick<CommandQueue, 'run' | 'whenIdle'>;
  /** The active tool changed, by the user or by itself. */
  onToolChange(): void;
}

export interface PageControls {
  readonly manager: ToolManager;
  readonly toolbar: Toolbar;
  /** Runs a toolbar command or a shortcut; resolves when it is done. */
  run(command: PageCommand): Promise<unknown>;
}

export function mountPageControls(parts: PageControlsParts): PageControls {
  const { canvas, notice } = parts;
  const help = new HelpOverlay(parts.helpDialog, isMacPlatform(navigator));
  const toolbar: Toolbar = new Toolbar(parts.toolbar, {
    onTool: (tool) => manager.setTool(tool),
    onCommand: (command) => void run(command),
  });
  const manager = new ToolManager(parts.folding, {
    onToolChange: (tool, reason) => {
      toolbar.showTool(tool, reason === 'suggested');
      canvas.dataset['tool'] = tool;
      // Say why the tool changed by itself (the other suggestion comes with its own message).
      if (reason === 'suggested' && tool === 'fold') notice.show('Fold tool: drag a face to fold it (C to draw another line)');
      parts.onToolChange();
    },
  });
  toolbar.showTool(manager.activeTool);
  mountToolSettings(parts.toolSettings, (key, value) => manager.setOption(key, value));

  const creasePatternPanel = new CreasePatternToggle(parts.stage, toolbar, window.innerWidth);
  const run = (command: PageCommand) =>
    runPageCommand(command, {
      setTool: (tool) => manager.setTool(tool),
      toggleHelp: () => help.toggle(),
      toggleCreasePattern: () => creasePatternPanel.toggle(),
      resetView: parts.resetView,
      share: parts.share,
      queue: parts.queue(),
    });
  wireInput({
    container: parts.view,
    canvas,
    manager,
    onShortcut: (shortcut) => void run(shortcut),
    // Not behind a modal dialog (help, a question, a recording): S would squash the paper being shown.
    keysEnabled: () => !help.open && document.querySelector('dialog[open]') === null,
  });
  return { manager, toolbar, run };
}
