// Fold tool, pressing: the face is pressed; the solver is asked for the axis
// (its axis rule) and to begin the rotation. The cursor is followed meanwhile,
// so that nothing of a quick drag is lost.

import type { FoldGesture, FoldTool } from '../fold-tool';
import { axisThrough, discFor } from '../rotation-angle';
import { ToolState, type ToolPointerEvent } from '../tool';
import { foldMessages } from './messages';

export class FoldPressing extends ToolState<FoldTool> {
  readonly id = 'pressing';

  override onEnter(): void {
    const g = this.tool.gesture;
    if (g) void this.begin(g);
  }

  override onPointerMove(event: ToolPointerEvent): void {
    this.tool.updateAngle(event);
  }

  override onModifiersChanged(event: ToolPointerEvent): void {
    this.tool.updateAngle(event);
  }

  override onPointerUp(event: ToolPointerEvent): void {
    const g = this.tool.gesture;
    if (!g) return;
    this.tool.updateAngle(event);
    g.released = true; // finished once the rotation has begun
  }

  override onCancel(): void {
    this.tool.abandon();
  }

  private async begin(g: FoldGesture): Promise<void> {
    const { ctx } = this.tool;
    try {
      const edge = await this.tool.track(ctx.axisFor(g.hit.face, g.hit.world));
      if (!this.tool.isCurrent(g)) return;
      if (edge < 0) {
        ctx.message(foldMessages.noCrease);
        this.tool.releasePointer();
        this.tool.finish();
        ctx.suggestTool('crease');
        return;
      }
      const ends = ctx.edgeEndpoints(edge);
      const axis = ends ? axisThrough(ends[0], ends[1]) : null;
      const disc = axis ? discFor(axis, g.hit.world) : null;
      if (!ends || !axis || !disc) {
        ctx.message(foldMessages.onAxis);
        this.tool.releasePointer();
        this.tool.finish();
        return;
      }
      Object.assign(g, { edge, axisEnds: ends, axis });
      this.tool.setDisc(g, disc);
      this.tool.updateAngle(g.lastEvent); // moves made while the axis was being found
      g.beginSent = true;
      await this.tool.track(ctx.beginRotation(g.hit.face, edge));
      if (!this.tool.isCurrent(g)) return; // cancelled meanwhile: abandon() has sent cancelRotation
      g.begun = true;
      this.tool.transition(g.released ? 'committing' : 'rotating');
    } catch (error) {
      if (this.tool.isCurrent(g)) this.tool.fail(error);
    }
  }
}
