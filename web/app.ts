// The composition root: the scene, the folding tools and their overlays, the
// sequence, the files and window.tsuru, made from the page's elements and
// wired together. What each part does lives in its own module.

import { createAutomationApi } from './automation';
import { mountFileMenu } from './files/file-menu';
import { followPastedLinks, pageAddress } from './files/page-address';
import { playSequenceForVideo } from './files/step-playback';
import { CommandQueue } from './interaction/command-queue';
import { FoldingContext } from './interaction/folding-context';
import { wireInput } from './interaction/input-wiring';
import { runPageCommand, type PageCommand } from './interaction/page-commands';
import { PaperProbe, probeSourceOf } from './interaction/paper-probe';
import { modelCentre, squashAlongView } from './interaction/squash';
import type { AppHandle } from './kiosk/app-handle';
import { element, fileMenuElements, stepListElements, toolbarElements, toolSettingsElements } from './page-elements';
import { mountToolSettings } from './ui/tool-settings';
import type { PaperSession } from './paper-session';
import { PaperScene } from './render/paper-scene';
import { FoldHoverView } from './render/fold-hover';
import { RotationDisc } from './render/rotation-disc';
import { startPageAutosave } from './sequence/autosave';
import { fetchJson, galleryModels } from './sequence/gallery';
import { SequencePlayer } from './sequence/player';
import { Sequences } from './sequence/sequences';
import { isMacPlatform } from './tools/shortcuts';
import { ToolManager } from './tools/tool-manager';
import { ConfirmDialog } from './ui/confirm-dialog';
import { CreasePatternToggle } from './ui/crease-pattern-toggle';
import { CreasePatternView } from './ui/crease-pattern-view';
import { mountFrontColor } from './ui/front-color';
import { mountGalleryMenu } from './ui/gallery-menu';
import { GuidesOverlay } from './ui/guides-overlay';
import { displayPaper } from './ui/paper-display';
import { HelpOverlay } from './ui/help-overlay';
import { Notice } from './ui/notice';
import { sequencesViewOf } from './ui/sequence-widgets';
import { reportSolverCrash, reportSolverStart } from './ui/solver-notices';
import { StatusLine } from './ui/status-line';
import { StepList } from './ui/step-list';
import { Toolbar } from './ui/toolbar';

export interface AppOptions {
  /** Kiosk mode: the kiosk drives the screen; no autosave, nothing opened from the address, no question before a fold drops later steps. */
  kiosk?: boolean;
}

export function startApp(session: PaperSession, { kiosk = false }: AppOptions = {}): AppHandle {
  const listeners = { crash: new Set<() => void>(), tool: new Set<() => void>() };
  const emit = (event: keyof typeof listeners) => listeners[event].forEach((listener) => listener());
  const canvas = element<HTMLCanvasElement>('paper');
  const notice = new Notice(element('notice'));
  const status = new StatusLine(element('status'));

  const disc = new RotationDisc();
  const hover = new FoldHoverView();
  const scene = new PaperScene(canvas, {
    onFirstPaperFrame: () => performance.mark('tsuru:first-paper-frame'),
    onBeforeRender: () => {
      disc.setResolution(canvas.width, canvas.height);
      hover.setResolution(canvas.width, canvas.height);
      folding.placeAngleLabel();
    },
  });
  const frontColor = mountFrontColor(element('colors'), (hex) => scene.setFrontColor(hex));
  scene.add(disc.object);
  scene.add(hover.object);

  // ---------------------------------------------------------------- the tools
  const creasePattern = new CreasePatternView(element<SVGSVGElement>('crease-pattern'));
  const probe = new PaperProbe(probeSourceOf(scene, canvas));
  const confirm = new ConfirmDialog(element<HTMLDialogElement>('confirm-dialog'));
  const guides = new GuidesOverlay(element<SVGSVGElement>('guides'));
  const folding = new FoldingContext(probe, session, { scene, guides, disc, hover, creasePattern, notice }, {
    mayCommit: () => (kiosk ? Promise.resolve(true) : sequences.mayDropLaterSteps()),
  });
  const help = new HelpOverlay(element<HTMLDialogElement>('help-dialog'), isMacPlatform(navigator));
  const toolbar = new Toolbar(toolbarElements(), {
    onTool: (tool) => manager.setTool(tool),
    onCommand: (command) => void runCommand(command),
  });
  const manager = new ToolManager(folding, {
    onToolChange: (tool, reason) => {
      toolbar.showTool(tool, reason === 'suggested');
      canvas.dataset['tool'] = tool;
      // Say why the tool changed by itself (the other suggestion comes with its own message).
      if (reason === 'suggested' && tool === 'fold') notice.show('Fold tool: drag a face to fold it (C to draw another line)');
      emit('tool');
    },
  });
  toolbar.showTool(manager.activeTool);
  mountToolSettings(toolSettingsElements(), (key, value) => manager.setOption(key, value));

  // ---------------------------------------------------------------- the sequence
  const cancelGesture = async () => {
    manager.cancel();
    await manager.whenIdle();
  };
  const player = new SequencePlayer(session, { beforeMove: cancelGesture, onChange: () => stepList.update() });
  const stepList = new StepList(stepListElements(), player, () => session.history?.allEntries.map((entry) => entry.operation) ?? []);
  const address = pageAddress(window);
  const sequences = new Sequences({
    session,
    player,
    view: sequencesViewOf(stepList, notice, confirm),
    autosave: kiosk ? null : startPageAutosave(window),
    pageAddress: address.href,
    fetchJson,
    copyText: (text) => navigator.clipboard.writeText(text),
    onReplacedChange: () => historyChanged(),
  });
  const commands = new CommandQueue({
    manager,
    player,
    session,
    sequences,
    squash: () => (scene.current ? squashAlongView(scene.current.positions, probe.viewDirection()) : null),
    turnOver: async () => {
      if (scene.current) await scene.turnOver(modelCentre(scene.current.positions), () => session.apply({ kind: 'turnOver' }));
    },
    notify: (message) => notice.show(message),
    reportError: (error) => folding.reportError(error),
  });

  const creasePatternPanel = new CreasePatternToggle(element('stage'), toolbar, window.innerWidth);
  const runCommand = (command: PageCommand) =>
    runPageCommand(command, {
      setTool: (tool) => manager.setTool(tool),
      toggleHelp: () => help.toggle(),
      toggleCreasePattern: () => creasePatternPanel.toggle(),
      resetView: () => scene.resetView(),
      share: () => sequences.share(),
      queue: commands,
    });
  wireInput({
    container: element('view'),
    canvas,
    manager,
    onShortcut: (shortcut) => void runCommand(shortcut),
    // Not behind a modal dialog (help, a question, a recording): S would squash the paper being shown.
    keysEnabled: () => !help.open && document.querySelector('dialog[open]') === null,
  });

  // ---------------------------------------------------------------- the session
  scene.warmUp();
  session.listen({
    ...displayPaper(session, { scene, creasePattern, status }),
    onHistory: () => historyChanged(),
    onReplayProgress: (done, total) => stepList.showReplayProgress(done, total),
    onCrash: (crash, restored) => {
      manager.cancel();
      reportSolverCrash(notice, crash, restored, session.failure); // after the cancel: the crash is the message left on screen
      emit('crash');
    },
  });
  function historyChanged(): void {
    const h = session.history;
    toolbar.showHistory(Boolean(h?.canUndo) || sequences.canUndoReplace, Boolean(h?.canRedo));
    stepList.update();
    sequences.save();
  }
  historyChanged();
  followPastedLinks(window, address, sequences);
  if (!kiosk) void sequences.start(address.take).catch((error: unknown) => folding.reportError(error));
  mountGalleryMenu(element<HTMLSelectElement>('gallery'), galleryModels, (name) => void sequences.openModel(name));

  // ---------------------------------------------------------------- files and automation
  const files = mountFileMenu(fileMenuElements(), {
    session,
    canvas,
    confirm,
    sequences,
    renderImage: (type) => scene.toImage(type),
    requestFrame: () => scene.requestRender(),
    play: playSequenceForVideo(player),
    notify: (message, options) => notice.show(message, options),
    beforeChange: async () => {
      await commands.whenIdle();
      await cancelGesture();
    },
  });
  window.tsuru = createAutomationApi({
    session, scene, probe, canvas, manager, folding, creasePattern, player, sequences, commands, files,
    frontColor: () => frontColor().hex,
  });
  reportSolverStart(session.hello(), notice);

  return {
    session,
    player,
    sequences,
    canvas,
    requestRender: () => scene.requestRender(),
    activeTool: () => manager.activeTool,
    setTool: (tool) => manager.setTool(tool),
    command: (command) => runCommand(command),
    settle: async () => {
      await cancelGesture();
      await commands.whenIdle();
      await sequences.whenIdle();
      await folding.pendingCommit;
    },
    on: (event, listener) => void listeners[event].add(listener),
  };
}
