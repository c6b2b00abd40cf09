// The Crease tool (paper §3.3): drag a straight rubber-band line, both ends
// snapped live; on release the line creases every layer under it (the wedge
// between the camera rays through its ends). States, one file each:
//
//   idle ──press──▶ pointing ──drag──▶ drawing ──release──▶ applying ──▶ idle
//                      │ release (a click)  │ Escape
//                      ▼                    ▼
//                     idle                 idle

import type { PaperOperation } from '../solver/protocol';
import { CreaseApplying } from './crease/applying';
export { creaseMessages } from './crease/messages';
import { CreaseDrawing } from './crease/drawing';
import { CreaseIdle } from './crease/idle';
import { CreasePointing } from './crease/pointing';
import { splitOperation } from './operations';
import { snapPoint, snapStartFor, type ScreenPoint, type SnapResult, type SnapStart } from './snapping';
import { Tool, type ToolContext, type ToolOptions, type ToolPointerEvent } from './tool';

/** Snapped ends closer than this (CSS pixels) make no line. */
const minimumLinePx = 1;
/**
 * How far past where it was drawn an unsnapped end reaches along the line
 * (CSS px): an end drawn right on the paper's edge on screen, a hair short
 * of it in 3D, still reaches the edge; an end inside a face changes nothing.
 */
const freeEndReachPx = 1;

export type CreaseStateId = 'idle' | 'pointing' | 'drawing' | 'applying';

export class CreaseTool extends Tool<CreaseStateId> {
  readonly id = 'crease' as const;
  protected readonly states = {
    idle: new CreaseIdle(this),
    pointing: new CreasePointing(this),
    drawing: new CreaseDrawing(this),
    applying: new CreaseApplying(this),
  };

  /** The gesture in progress: where it was pressed, and both snapped ends. */
  press: ToolPointerEvent | null = null;
  start: SnapResult | null = null;
  startInfo: SnapStart | null = null;
  end: SnapResult | null = null;

  constructor(ctx: ToolContext, options: Partial<ToolOptions> = {}) {
    super(ctx, options);
    this.transition('idle');
  }

  /** The cursor snapped against the visible paper; with the line's start, for the angle sections. */
  snap(event: ToolPointerEvent, start: SnapStart | null): SnapResult {
    return snapPoint({
      cursor: { x: event.x, y: event.y },
      geometry: this.ctx.visibleGeometry(),
      start,
      thresholdPx: this.options.snapThresholdPx,
      enabled: this.snappingEnabled(event),
    });
  }

  beginLine(event: ToolPointerEvent): void {
    this.press = event;
    this.start = this.snap(event, null);
    this.startInfo = snapStartFor(this.start, this.ctx.visibleGeometry());
    this.end = null;
  }

  clearLine(): void {
    this.press = this.start = this.startInfo = this.end = null;
  }

  /** The split the line between two snapped ends makes, or null when it is too short to be a line. */
  operationFor(start: SnapResult, end: SnapResult): PaperOperation | null {
    const [a, b] = [start.point, end.point];
    const length = Math.hypot(b.x - a.x, b.y - a.y);
    if (length < minimumLinePx) return null;
    const [ux, uy] = [(b.x - a.x) / length, (b.y - a.y) / length];
    const reach = (r: SnapResult, outwards: number): ScreenPoint =>
      r.guide.kind === 'free' ? { x: r.point.x + outwards * ux * freeEndReachPx, y: r.point.y + outwards * uy * freeEndReachPx } : r.point;
    const sense = this.options.creaseSense === 'plain' ? undefined : this.options.creaseSense;
    return splitOperation(this.ctx.ray(reach(start, -1)), this.ctx.ray(reach(end, 1)), this.ctx.isPerspective, sense);
  }

  /** Sends the split; the tool waits in `applying` for the answer. */
  applyLine(operation: PaperOperation): void {
    this.transition('applying');
    this.states.applying.run(operation);
  }

  showLine(): void {
    const { start, end } = this;
    if (!start) return;
    this.ctx.showGuides({
      line: end ? { from: start.point, to: end.point } : null,
      start,
      cursor: end ?? start,
      operation: end ? this.operationFor(start, end) : null,
    });
  }

  protected override onDeactivate(): void {
    this.ctx.showGuides(null);
  }
}
