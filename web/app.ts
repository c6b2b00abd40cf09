// The composition root: the scene, the folding tools and their overlays, the
// sequence, the files and window.tsuru, made from the page's elements and
// wired together. What each part does lives in its own module.

import { createAutomationApi } from './automation';
import { mountFileMenu } from './files/file-menu';
import { followPastedLinks, pageAddress } from './files/page-address';
import { playSequenceForVideo } from './files/step-playback';
import { CommandQueue } from './interaction/command-queue';
import { FoldingContext } from './interaction/folding-context';
import { mountPageControls } from './interaction/page-controls';
import { PaperProbe, probeSourceOf } from './interaction/paper-probe';
import { modelCentre, squashAlongView } from './interaction/squash';
import type { AppHandle } from './kiosk/app-handle';
import { element, fileMenuElements, stepListElements, toolbarElements, toolSettingsElements } from './page-elements';
import type { PaperSession } from './paper-session';
import { PaperScene } from './render/paper-scene';
import { FoldHoverView } from './render/fold-hover';
import { RotationDisc } from './render/rotation-disc';
import { startPageAutosave } from './sequence/autosave';
import { galleryModels } from './sequence/gallery';
import { ConfirmDialog } from './ui/confirm-dialog';
import { CreasePatternView } from './ui/crease-pattern-view';
import { mountFrontColor } from './ui/front-color';
import { mountGalleryMenu } from './ui/gallery-menu';
import { GuidesOverlay } from './ui/guides-overlay';
import { displayPaper } from './ui/paper-display';
import { Notice } from './ui/notice';
import { mountSequencePanel } from './ui/sequence-widgets';
import { reportSolverCrash, reportSolverStart } from './ui/solver-notices';
import { StatusLine } from './ui/status-line';

export interface AppOptions {
  /** Kiosk mode: the kiosk drives the screen; no autosave, nothing opened from the address, no question before a fold drops later steps. */
  kiosk?: boolean;
}

export function startApp(session: PaperSession, { kiosk = false }: AppOptions = {}): AppHandle {
  const listeners = { crash: new Set<() => void>(), tool: new Set<() => void>() };
  const emit = (event: keyof typeof listeners) => listeners[event].forEach((listener) => listener());
  const canvas = element<HTMLCanvasElement>('paper');
  const notice = new Notice(element('notice'));
  const confirm = new ConfirmDialog(element<HTMLDialogElement>('confirm-dialog'));

  // ---------------------------------------------------------------- the scene and the tools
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
  const creasePattern = new CreasePatternView(element<SVGSVGElement>('crease-pattern'));
  const probe = new PaperProbe(probeSourceOf(scene, canvas));
  const guides = new GuidesOverlay(element<SVGSVGElement>('guides'));
  const folding = new FoldingContext(probe, session, { scene, guides, disc, hover, creasePattern, notice }, {
    mayCommit: () => (kiosk ? Promise.resolve(true) : sequences.mayDropLaterSteps()),
  });
  const controls = mountPageControls({
    toolbar: toolbarElements(), toolSettings: toolSettingsElements(), view: element('view'), canvas, stage: element('stage'),
    helpDialog: element<HTMLDialogElement>('help-dialog'), folding, notice,
    resetView: () => scene.resetView(),
    share: () => sequences.share(),
    queue: () => commands,
    onToolChange: () => emit('tool'),
  });
  const { manager, toolbar } = controls;

  // ---------------------------------------------------------------- the sequence and the commands
  const cancelGesture = async () => {
    manager.cancel();
    await manager.whenIdle();
  };
  const address = pageAddress(window);
  const { player, stepList, sequences, historyChanged } = mountSequencePanel({
    session, steps: stepListElements(), notice, confirm,
    autosave: kiosk ? null : startPageAutosave(window),
    pageAddress: address.href,
    beforeMove: cancelGesture,
    showHistory: (canUndo, canRedo) => toolbar.showHistory(canUndo, canRedo),
  });
  const commands = new CommandQueue({
    manager, player, session, sequences,
    squash: () => (scene.current ? squashAlongView(scene.current.positions, probe.viewDirection()) : null),
    turnOver: async () => {
      if (scene.current) await scene.turnOver(modelCentre(scene.current.positions), () => session.apply({ kind: 'turnOver' }));
    },
    notify: (message) => notice.show(message),
    reportError: (error) => folding.reportError(error),
  });

  // ---------------------------------------------------------------- the session
  scene.warmUp();
  session.listen({
    ...displayPaper(session, { scene, creasePattern, status: new StatusLine(element('status')) }),
    onHistory: () => historyChanged(),
    onReplayProgress: (done, total) => stepList.showReplayProgress(done, total),
    onCrash: (crash, restored) => {
      manager.cancel();
      reportSolverCrash(notice, crash, restored, session.failure); // after the cancel: the crash is the message left on screen
      emit('crash');
    },
  });
  historyChanged();
  followPastedLinks(window, address, sequences);
  if (!kiosk) void sequences.start(address.take).catch((error: unknown) => folding.reportError(error));
  mountGalleryMenu(element<HTMLSelectElement>('gallery'), galleryModels, (name) => void sequences.openModel(name));

  // ---------------------------------------------------------------- files and automation
  const files = mountFileMenu(fileMenuElements(), {
    session, canvas, confirm, sequences,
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
    session, player, sequences, canvas,
    requestRender: () => scene.requestRender(),
    activeTool: () => manager.activeTool,
    setTool: (tool) => manager.setTool(tool),
    command: (command) => controls.run(command),
    settle: async () => {
      await cancelGesture();
      await commands.whenIdle();
      await sequences.whenIdle();
      await folding.pendingCommit;
    },
    on: (event, listener) => void listeners[event].add(listener),
  };
}
