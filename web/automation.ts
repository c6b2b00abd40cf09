// `window.tsuru`: the small automation API used by the end-to-end tests and
// by pages that embed Tsuru. Documented in README.md (Automation API).

import { takeMainThreadWork, type MainThreadWork } from './main-thread-meter';
import type { FoldFile } from './fold-export';
import type { FileActions } from './files/file-menu';
import type { CommandQueue } from './interaction/command-queue';
import type { FoldingContext } from './interaction/folding-context';
import type { PaperProbe } from './interaction/paper-probe';
import type { TsuruKioskApi } from './kiosk/kiosk-api';
import type { PaperSession } from './paper-session';
import { faceLoops, locateOnSheet } from './render/paper-geometry';
import type { PaperScene } from './render/paper-scene';
import type { SequencePlayer } from './sequence/player';
import type { RecordedOperation } from './sequence/recorded-operation';
import type { Sequences } from './sequence/sequences';
import type { PaperOperation } from './solver/protocol';
import type { ToolManager } from './tools/tool-manager';
import type { PickHit, RotationDiscView, ToolId } from './tools/tool';
import type { CreasePatternView } from './ui/crease-pattern-view';

/** The folding tools as `tsuru.tool()` reports them. */
export interface TsuruToolState {
  active: ToolId;
  /** "crease.idle", "crease.drawing", "fold.rotating", … */
  state: string;
  /** The rotation disc while a face is being turned (world space, radians), else null. */
  disc: RotationDiscView | null;
  /** True while the camera tilts for an edge-on disc, or back. */
  viewAnimating: boolean;
}

/** One face, as `tsuru.faces()` reports it. */
export interface TsuruFace {
  id: number;
  /** The solver's stacking offset along the face's own front normal (see ModelBuffers.faceLayers). */
  layer: number;
  /** The unit normal of the face's front side, world space. */
  normal: [number, number, number];
  /** The centroid of its vertices, on the unfolded sheet and in the world. */
  creasePatternCentroid: [number, number];
  worldCentroid: [number, number, number];
}

export interface TsuruState {
  faces: number;
  vertices: number;
  creases: number;
  /** The largest relative spring length error: 0 for perfectly rigid faces. */
  maxSpringError: number;
  /** Committed operations so far. */
  operations: number;
  /** True when the solver is idle: converged, or stopped at its budget (`stuck`). */
  settled: boolean;
  /** True when the springs stopped at the relaxation budget without converging (the state is still what a replay gives). */
  stuck: boolean;
  /** Worker crashes recovered from since the page loaded. */
  crashes: number;
}

export interface TsuruApi {
  /** Resolves when the paper is loaded and the solver has settled. */
  ready(): Promise<void>;
  state(): TsuruState;
  /**
   * Where the crease-pattern point [x, y] (the unfolded sheet is [0,1]²) is on
   * screen now, on its topmost layer, in CSS pixels of the page (what
   * page.mouse takes); null when the point is off the sheet.
   */
  screenOf(point: readonly [number, number]): [number, number] | null;
  /** FOLD 1.2: frame 0 the crease pattern, then the folded form, then one frame per step; the log under `tsuru:ops`. Waits for the paper to settle. */
  exportFold(): Promise<FoldFile>;
  /** The crease pattern as an SVG document, in diagram line styles. */
  exportSvg(): string;
  /** The view as a PNG image. */
  exportPng(): Promise<Blob>;
  /** A WebM video of the replay (what File → Video saves). */
  recordVideo(): Promise<Blob>;
  /** Opens the text of a .fold file as if it had been dropped on the page; resolves when done. */
  openFold(text: string, fileName?: string): Promise<'opened' | 'cancelled' | 'failed'>;
  /** The operation log of the current state (what undo, replay and share links are made of). */
  ops(): RecordedOperation[];
  /**
   * Opens a share link (a whole URL or its fragment `#v1.…`) without asking,
   * replays it and shows its last step (`play: true` plays it through from
   * the start instead). Resolves to false, with the message on screen, for a
   * link that cannot be opened; the paper is then as it was.
   */
  loadSequence(linkOrFragment: string, options?: { play?: boolean }): Promise<boolean>;
  /** The link that replays the current state's steps. */
  shareLink(): string;
  /** Shows step n (0: the sheet before the first step) of the whole sequence, redo steps included. */
  gotoStep(n: number): Promise<void>;
  /** Where the paper is in its sequence: steps shown, steps in all, and whether it is playing. */
  steps(): { position: number; length: number; playing: boolean };
  /** Undo / redo one gesture; resolve once the snapshot is loaded (await ready() for the settle). */
  undo(): Promise<void>;
  redo(): Promise<void>;
  /** Squash along the current view, as the S key does. */
  squash(): Promise<void>;
  /** The active tool, its state, and the rotation disc during a fold. */
  tool(): TsuruToolState;
  setTool(tool: ToolId): void;
  /** Every face's layer, normal and centroid. */
  faces(): TsuruFace[];
  /** The vertex positions now, xyz per vertex (float32 values, exactly as drawn without layer offsets). */
  positions(): number[];
  /** The topmost face under a page point in CSS pixels (what page.mouse takes), with its crease-pattern point; null off the paper. */
  pickAt(x: number, y: number): PickHit | null;
  /** Test hooks: not for embedding pages. */
  debug: {
    /** Makes the solver worker fail ('panic': as a WASM panic does; 'uncaught': an uncaught error). */
    crashSolver(how: 'panic' | 'uncaught'): Promise<void>;
    /** The front colour picked, '#rrggbb'. */
    frontColor(): string;
    /** Messages the solver has posted so far; it stays constant while the solver is idle. */
    solverEventCount(): number;
    /** Applies an operation as the folding tools will (logged, committed). */
    apply(operation: PaperOperation): Promise<{ facesSplit: number; recorded: RecordedOperation | null }>;
    /** The face under a crease-pattern point (the one seen first), or null off the sheet. */
    faceAt(point: readonly [number, number]): number | null;
    /** Where a world point is on the page, CSS pixels (to steer the mouse along the rotation disc). */
    worldToScreen(point: readonly [number, number, number]): [number, number];
    /** Segments of the fold-line preview shown in the crease-pattern view now. */
    previewCount(): number;
    /** Frames drawn so far that showed new solver positions (the bench's update rate). */
    positionFramesDrawn(): number;
    /** The longest and total main-thread work (solver messages handled, frames drawn) since the last call. */
    mainThreadWork(): MainThreadWork;
    /** Draws on every frame for `ms` with nothing else going on: the frames per second this machine's WebGL reaches. */
    renderRate(ms: number): Promise<number>;
    /** three.js renderer.info: geometries and textures held, shader programs, and the last frame's draw calls and triangles. */
    renderInfo(): { geometries: number; textures: number; programs: number; calls: number; triangles: number };
  };
  /** Kiosk mode only (`?kiosk`): the exhibit's state and test hooks. */
  kiosk?: TsuruKioskApi;
}

declare global {
  interface Window {
    tsuru: TsuruApi;
  }
}

/** The parts of the page that window.tsuru reads and drives (app.ts puts them together). */
export interface AutomationParts {
  session: PaperSession;
  scene: PaperScene;
  probe: PaperProbe;
  canvas: HTMLCanvasElement;
  manager: ToolManager;
  folding: FoldingContext;
  creasePattern: CreasePatternView;
  player: SequencePlayer;
  sequences: Sequences;
  commands: CommandQueue;
  files: FileActions;
  frontColor(): string;
}

export function createAutomationApi(app: AutomationParts): TsuruApi {
  const { session, scene, manager, player } = app;
  /** Resolves when no open, commit, command, tool or camera animation is pending. */
  const whenIdle = async () => {
    await app.sequences.whenIdle();
    await app.folding.pendingCommit;
    await app.commands.whenIdle();
    await manager.whenIdle();
    await scene.viewSettled();
  };
  const nearness = (point: readonly [number, number, number]) => scene.nearness(point);
  const worldToCss = (point: readonly [number, number, number]) => scene.worldToCss(point);
  return {
    async ready() {
      await whenIdle();
      await session.ready();
    },
    state() {
      const model = session.model;
      return {
        faces: model?.faceCount ?? 0,
        vertices: model?.vertexCount ?? 0,
        creases: model?.creaseCount ?? 0,
        maxSpringError: session.status.maxSpringError,
        operations: session.operations.length,
        settled: session.status.settled,
        stuck: session.status.stuck === true,
        crashes: session.crashCount,
      };
    },
    screenOf(point) {
      const model = session.model;
      if (!model) return null;
      const located = locateOnSheet(model, model, point, nearness);
      return located ? worldToCss(located.point) : null;
    },
    exportFold: () => app.files.exportFold(),
    exportSvg: () => app.files.exportSvg(),
    exportPng: () => app.files.exportPng(),
    recordVideo: () => app.files.recordVideo(),
    openFold: (text, fileName = 'file.fold') => app.files.openText(text, fileName),
    ops: () => structuredClone(session.operations),
    loadSequence: (linkOrFragment, options) => app.sequences.openLink(linkOrFragment, { ask: false, play: options?.play ?? false }),
    shareLink: () => app.sequences.shareLink(),
    gotoStep: (n) => player.goto(n),
    steps: () => ({ position: player.position, length: player.length, playing: player.playing }),
    undo: () => app.commands.run('undo').then(() => undefined),
    redo: () => app.commands.run('redo').then(() => undefined),
    squash: () => app.commands.run('squash').then(() => undefined),
    tool: () => ({
      active: manager.activeTool,
      state: manager.state,
      disc: app.folding.currentDisc,
      viewAnimating: scene.viewAnimating,
    }),
    setTool: (tool) => manager.setTool(tool),
    faces() {
      const model = session.model;
      if (!model) return [];
      const p = model.positions;
      const cp = model.creasePatternPositions;
      const normals = model.faceNormals;
      return faceLoops(model.faceVertices).map((loop, id) => {
        const mean = (values: ArrayLike<number>, stride: number, axis: number) =>
          Array.from(loop).reduce((sum, v) => sum + values[v * stride + axis]!, 0) / loop.length;
        return {
          id,
          layer: model.faceLayers[id] ?? 0,
          normal: [normals[id * 3]!, normals[id * 3 + 1]!, normals[id * 3 + 2]!],
          creasePatternCentroid: [mean(cp, 2, 0), mean(cp, 2, 1)],
          worldCentroid: [mean(p, 3, 0), mean(p, 3, 1), mean(p, 3, 2)],
        };
      });
    },
    positions: () => Array.from(session.model?.positions ?? []),
    pickAt: (x, y) => {
      const box = app.canvas.getBoundingClientRect();
      return app.probe.pick({ x: x - box.left, y: y - box.top });
    },
    debug: {
      crashSolver: async (how) => {
        await session.crashForTesting(how);
      },
      frontColor: () => app.frontColor(),
      solverEventCount: () => session.eventCount,
      apply: (operation) => session.apply(operation),
      faceAt(point) {
        const model = session.model;
        return model ? (locateOnSheet(model, model, point, nearness)?.face ?? null) : null;
      },
      worldToScreen: (point) => worldToCss(point),
      previewCount: () => app.creasePattern.previewCount,
      positionFramesDrawn: () => scene.positionFramesDrawn,
      mainThreadWork: () => takeMainThreadWork(),
      renderRate: (ms) => scene.renderRate(ms),
      renderInfo: () => scene.renderInfo(),
    },
  };
}
