// Fold tool, idle: a press on a face starts a rotation. A press off the paper
// is not taken (pointerDown returns false), so the page can orbit the camera.
// Hovering shows what a press would fold: the line of the paper's axis rule
// and the faces that would turn about it.

import type { FoldTool } from '../fold-tool';
import { ToolState, type ToolPointerEvent } from '../tool';

export class FoldIdle extends ToolState<FoldTool> {
  readonly id = 'idle';

  override onPointerDown(event: ToolPointerEvent): boolean {
    const hit = this.tool.ctx.pick({ x: event.x, y: event.y });
    if (!hit) return false;
    this.tool.hover(null);
    this.tool.startGesture(event, hit);
    this.tool.transition('pressing');
    return true;
  }

  override onPointerMove(event: ToolPointerEvent): void {
    this.tool.hover(event);
  }

  override onExit(): void {
    this.tool.hover(null);
  }
}
