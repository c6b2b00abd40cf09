// Crease tool, applying: the split has been sent; the line stays on screen
// until the solver answers. Input is ignored meanwhile, and Escape is too late.

import type { PaperOperation } from '../../solver/protocol';
import type { CreaseTool } from '../crease-tool';
import { creaseMessages } from './messages';
import { ToolState } from '../tool';

export class CreaseApplying extends ToolState<CreaseTool> {
  readonly id = 'applying';

  run(operation: PaperOperation): void {
    const { ctx } = this.tool;
    this.tool.track(ctx.apply(operation)).then(
      ({ facesSplit, snapshot, recorded }) => {
        this.tool.transition('idle');
        if (facesSplit === 0 || !recorded) {
          ctx.message(creaseMessages.crossesNoFace);
        } else {
          ctx.commit(recorded, snapshot);
          // A plain line is there to be folded about next; a precrease is done (folded and unfolded): the next
          // line of the series is drawn with the same tool.
          if (!('sense' in operation) || operation.sense === undefined) ctx.suggestTool('fold');
        }
      },
      (error: unknown) => {
        this.tool.transition('idle');
        ctx.reportError?.(error);
      },
    );
  }
}
