// The tools' ToolContext in the page: the scene through the PaperProbe
// (three.js raycasting and projection), the solver through the PaperSession,
// and the sinks drawn by the overlays (guides, the rotation disc, the
// crease-pattern preview, messages, what a fold would turn under the cursor).

import type { PaperSession } from '../paper-session';
import type { FoldLayers, RecordedOperation } from '../sequence/recorded-operation';
import type { Hinge } from '../solver/paper';
import type { PaperOperation, Vec3 } from '../solver/protocol';
import type { PaperScene } from '../render/paper-scene';
import type { RotationDisc } from '../render/rotation-disc';
import type { FoldHoverView } from '../render/fold-hover';
import { pointOnDisc, type Ray } from '../tools/rotation-angle';
import type { ScreenGeometry, ScreenPoint } from '../tools/snapping';
import type { CommittedGesture, CompoundFold, CreaseGuides, FoldHover, PickHit, RotationDiscView, ToolContext, ToolId } from '../tools/tool';
import type { CreasePatternView } from '../ui/crease-pattern-view';
import type { GuidesOverlay } from '../ui/guides-overlay';
import type { Notice } from '../ui/notice';
import { LatestOnly } from './latest-only';
import type { PaperProbe } from './paper-probe';

type SplitOperation = Extract<PaperOperation, { kind: 'splitPerspective' | 'splitOrthographic' }>;

export interface FoldingHooks {
  /** Asked before a gesture is committed; false discards it (the paper goes back to where it was). */
  mayCommit?: () => Promise<boolean>;
}

export interface FoldingViews {
  scene: PaperScene;
  guides: GuidesOverlay;
  disc: RotationDisc;
  hover: FoldHoverView;
  creasePattern: CreasePatternView;
  notice: Notice;
}

export class FoldingContext implements ToolContext {
  /** The disc on screen, kept to re-place its angle label when the camera moves. */
  private disc: RotationDiscView | null = null;
  private readonly preview: LatestOnly<SplitOperation, Float32Array>;
  private lastPreviewKey = '';

  constructor(
    private readonly probe: PaperProbe,
    private readonly session: PaperSession,
    private readonly views: FoldingViews,
    private readonly hooks: FoldingHooks = {},
  ) {
    this.preview = new LatestOnly(
      (operation) => session.previewSplit(operation),
      (segments) => views.creasePattern.showPreview(segments),
      (error) => console.warn('crease-pattern preview failed', error),
    );
  }

  /** The disc being shown (tests and the automation API), or null. */
  get currentDisc(): RotationDiscView | null {
    return this.disc;
  }

  // --- the scene
  pick(screen: ScreenPoint): PickHit | null {
    return this.probe.pick(screen);
  }
  ray(screen: ScreenPoint): Ray {
    return this.probe.ray(screen);
  }
  project(world: Vec3): ScreenPoint {
    return this.probe.project(world);
  }
  visibleGeometry(): ScreenGeometry {
    return this.probe.visibleGeometry();
  }
  viewDirection(): Vec3 {
    return this.probe.viewDirection();
  }
  get isPerspective(): boolean {
    return this.views.scene.camera.isPerspectiveCamera;
  }
  edgeEndpoints(edge: number): readonly [Vec3, Vec3] | null {
    return this.probe.edgeEndpoints(edge);
  }

  // --- the solver
  hinges(face: number, world: Vec3, own: boolean): Promise<{ hinges: Hinge[]; preferred: number }> {
    return this.session.hinges(face, world, own);
  }
  movingFaces(face: number, edge: number, layers: FoldLayers, upward: boolean): Promise<readonly number[]> {
    return this.session.movingFaces(face, edge, layers, upward);
  }
  planCollapses(face: number, world: Vec3): Promise<{ operation: RecordedOperation; landing: Vec3 }[]> {
    return this.session.planCollapses(face, world);
  }
  planFold(face: number, edge: number, kind: CompoundFold): Promise<RecordedOperation> {
    return this.session.planFold(face, edge, kind);
  }
  previewFold(operation: RecordedOperation, t: number): Promise<void> {
    if (operation.kind !== 'reverseFold' && operation.kind !== 'collapse' && operation.kind !== 'compoundFold') return Promise.reject(new Error(`no preview of a ${operation.kind}`));
    return this.session.collapseFrame(operation, t);
  }
  beginRotation(face: number, edge: number, layers: FoldLayers, upward: boolean): Promise<void> {
    return this.session.beginHingeRotation(face, edge, layers, upward);
  }
  setRotation(angleRadians: number): Promise<{ stopped: boolean }> {
    return this.session.setRotation(angleRadians);
  }
  endRotation(): Promise<CommittedGesture> {
    return this.session.endRotation();
  }
  cancelRotation(): Promise<void> {
    return this.session.cancelRotation();
  }
  apply(operation: PaperOperation): Promise<{ facesSplit: number; snapshot: Uint8Array; recorded: RecordedOperation | null }> {
    return this.session.applyGesture(operation);
  }
  commit(operation: RecordedOperation, snapshot: Uint8Array): void {
    const ask = this.hooks.mayCommit;
    if (!ask || !this.session.history?.canRedo) {
      this.session.commit(operation, snapshot);
      return;
    }
    // Folding from a past step: the later steps go only if the user says so.
    this.pendingCommit = ask().then(
      (yes) => (yes ? this.session.commit(operation, snapshot) : this.session.discardGesture()),
      (error: unknown) => this.reportError(error),
    );
  }

  /** A commit waiting for the answer to "drop the later steps?" (resolved when answered). */
  pendingCommit: Promise<void> = Promise.resolve();

  // --- the sinks
  showGuides(guides: CreaseGuides | null): void {
    this.views.guides.showGuides(guides);
    const operation = guides?.operation;
    if (operation && (operation.kind === 'splitPerspective' || operation.kind === 'splitOrthographic')) {
      const key = JSON.stringify(operation);
      if (key !== this.lastPreviewKey) {
        this.lastPreviewKey = key;
        this.preview.request(operation);
      }
    } else if (this.lastPreviewKey !== '') {
      this.lastPreviewKey = '';
      this.preview.clear();
    }
  }

  showDisc(disc: RotationDiscView | null): void {
    this.disc = disc;
    this.views.disc.show(disc);
    this.placeAngleLabel();
    this.views.scene.requestRender();
  }

  message(text: string): void {
    this.views.notice.show(text);
  }

  suggestTool(_tool: ToolId): void {
    // The ToolManager switches (and the toolbar shows the switch); nothing else to do here.
  }

  showHover(hover: FoldHover | null): void {
    const current = this.views.scene.current;
    this.views.hover.show(hover, current?.model ?? null, current?.positions ?? new Float32Array(0));
    this.views.scene.requestRender();
  }

  reportError(error: unknown): void {
    console.warn('folding tool error', error);
    this.views.notice.show(`That did not work: ${error instanceof Error ? error.message : String(error)}`, { tone: 'error' });
  }

  /** The camera moved: screen-space overlays that follow the scene are placed again. */
  placeAngleLabel(): void {
    const disc = this.disc;
    if (!disc) {
      this.views.guides.showAngle(null);
      return;
    }
    // The label rides on the rim where the pressed point has turned to.
    const rim = pointOnDisc(disc, disc.angle);
    this.views.guides.showAngle({ point: this.probe.project(rim), label: disc.label, snapped: disc.snappedTo !== null });
  }
}
