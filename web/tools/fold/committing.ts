// Fold tool, committing: the final angle is set and the rotation ended; the
// solver's snapshot and its recorded fold become one history entry. A gesture that ends below the
// tool's smallest fold (a twitch of the hand) is no fold: it is cancelled instead, and leaves no entry.
// Escape is too late here.

import type { FoldTool } from '../fold-tool';
import { ToolState } from '../tool';

export class FoldCommitting extends ToolState<FoldTool> {
  readonly id = 'committing';

  override onEnter(): void {
    const g = this.tool.gesture;
    const operation = this.tool.operation();
    if (!g || !operation) {
      this.tool.finish();
      return;
    }
    const { minFoldDegrees, minFoldPx } = this.tool.options;
    const moved = Math.hypot(g.lastEvent.x - g.press.x, g.lastEvent.y - g.press.y);
    if (Math.abs(g.angle) < (minFoldDegrees * Math.PI) / 180 || moved < minFoldPx) {
      this.tool.abandon();
      return;
    }
    const { ctx } = this.tool;
    // Sent right away: the solver answers in order, so this lands before endRotation.
    if (g.sentAngle !== g.angle) {
      g.sentAngle = g.angle;
      this.tool.track(ctx.setRotation(g.angle)).catch(() => {
        // endRotation fails too, or commits the last angle the solver had; reported there.
      });
    }
    this.tool.track(ctx.endRotation()).then(
      ({ snapshot, recorded }) => {
        if (!this.tool.isCurrent(g)) return;
        ctx.commit(recorded, snapshot);
        this.tool.finish();
      },
      (error: unknown) => {
        if (!this.tool.isCurrent(g)) return;
        // The rotation may still be open in the solver: fail() cancels it.
        this.tool.fail(error);
      },
    );
  }
}
