// Fold tool, compounding: a compound fold planned by the solver — a reverse
// fold for the line the drag chose, or a collapse of the precreases — is
// previewed as the drag goes: the pointer's angle on the disc over a half
// turn, or for a collapse how far it has gone towards where the pressed
// point lands, is how far along the fold the paper is shown (the solver's
// frames, the springs bending the paper between). Released past `compoundCommitShare` of the way it is made
// (one recorded operation); before, the paper goes back. Escape goes back.
//
// Frames are coalesced as rotations are: one request in flight, the latest
// share sent next.

import type { FoldTool } from '../fold-tool';
import { ToolState, type ToolPointerEvent } from '../tool';
import { operationBytes } from '../../sequence/share-link';

export class FoldCompounding extends ToolState<FoldTool> {
  readonly id = 'compounding';
  private inFlight = false;
  private sentShare = 0;

  override onEnter(): void {
    this.inFlight = false;
    this.sentShare = 0;
    if (this.tool.gesture?.released) this.release();
    else this.send();
  }

  override onPointerMove(event: ToolPointerEvent): void {
    this.tool.updateAngle(event);
    this.send();
  }

  override onModifiersChanged(event: ToolPointerEvent): void {
    this.onPointerMove(event);
  }

  override onPointerUp(event: ToolPointerEvent): void {
    this.tool.updateAngle(event);
    this.release();
  }

  /** Made past the share of the way that commits it, or back to as it was. */
  private release(): void {
    const g = this.tool.gesture;
    const planned = g?.planned;
    if (!g || !planned) return this.tool.finish();
    const { ctx } = this.tool;
    if (this.share() < this.tool.options.compoundCommitShare) {
      this.goBack();
      return;
    }
    this.tool.track(ctx.apply({ kind: 'recorded', operation: operationBytes(planned) })).then(
      ({ snapshot, recorded }) => {
        if (!this.tool.isCurrent(g)) return;
        if (recorded) ctx.commit(recorded, snapshot);
        this.tool.finish();
      },
      (error: unknown) => {
        if (this.tool.isCurrent(g)) this.tool.fail(error);
      },
    );
  }

  override onCancel(): void {
    this.goBack();
  }

  /**
   * How far along the fold the pointer asks for (0–1): for a collapse, how
   * far the pointer has gone on screen towards where the pressed point
   * lands; for a reverse fold, the angle on the disc over a half turn.
   */
  private share(): number {
    const g = this.tool.gesture;
    if (!g) return 0;
    if (g.landing) {
      const { ctx } = this.tool;
      const [from, to] = [ctx.project(g.hit.world), ctx.project(g.landing)];
      const [wx, wy] = [to.x - from.x, to.y - from.y];
      const length = wx * wx + wy * wy;
      if (length === 0) return 0;
      const along = ((g.lastEvent.x - from.x) * wx + (g.lastEvent.y - from.y) * wy) / length;
      return Math.min(1, Math.max(0, along));
    }
    return Math.min(1, Math.abs(g.angle) / Math.PI);
  }

  private send(): void {
    const g = this.tool.gesture;
    const planned = g?.planned;
    if (!g || !planned || this.inFlight) return;
    const share = this.share();
    if (share === this.sentShare) return;
    this.inFlight = true;
    this.sentShare = share;
    this.tool.track(this.tool.ctx.previewFold(planned, share)).then(
      () => {
        this.inFlight = false;
        if (this.tool.isCurrent(g) && this.tool.state === 'fold.compounding') this.send();
      },
      (error: unknown) => {
        this.inFlight = false;
        if (this.tool.isCurrent(g)) this.tool.fail(error);
      },
    );
  }

  /** The paper as it was (the preview at 0), and the tool idle. */
  private goBack(): void {
    const planned = this.tool.gesture?.planned;
    if (planned) void this.tool.track(this.tool.ctx.previewFold(planned, 0)).catch((error: unknown) => this.tool.ctx.reportError?.(error));
    this.tool.releasePointer();
    this.tool.finish();
  }
}
