// Fold tool, pressing: the face is pressed; the solver is asked for the lines
// it can turn about (its hinges). With one, the rotation begins at once;
// with several, the drag chooses: once the pointer has gone a few pixels,
// the line whose flat fold sends the pressed point that way (see
// ../hinge-choice.ts). The cursor is followed meanwhile, so that nothing of a
// quick drag is lost; a release before any line is chosen folds nothing.
// A petal fold, a squash fold or a rabbit ear on paper without its lines
// creases them first (one step), then finds the lines again on the
// creased paper.

import type { FoldGesture, FoldTool } from '../fold-tool';
import { chooseByLanding, chooseHinge } from '../hinge-choice';
import type { RecordedOperation } from '../../sequence/recorded-operation';
import type { Vec3 } from '../vec3';
import { axisThrough, discFor } from '../rotation-angle';
import { ToolState, type ToolPointerEvent } from '../tool';
import { foldMessages } from './messages';
import type { Hinge } from '../../solver/paper';
import type { PaperOperation } from '../../solver/protocol';

export class FoldPressing extends ToolState<FoldTool> {
  readonly id = 'pressing';

  /** The collapses planned for the press (the Fold tool collapsing), until one is chosen. */
  private collapses: { operation: RecordedOperation; landing: Vec3 }[] | null = null;
  /** A petal fold or a rabbit ear pressed: its lines are made (if there are none) once the press becomes a drag. */
  private linesWaiting = false;
  /** A squash fold: its flap's lines have been asked for (once its line is chosen). */
  private squashLinesAsked = false;

  override onEnter(): void {
    const g = this.tool.gesture;
    this.collapses = null;
    this.linesWaiting = false;
    this.squashLinesAsked = false;
    if (g && this.tool.options.foldKind === 'collapse') void this.findCollapses(g);
    else if (g && (this.tool.options.foldKind === 'petal' || this.tool.options.foldKind === 'rabbitEar')) this.linesWaiting = true; // made once the press becomes a drag
    else if (g) void this.findHinges(g);
  }

  override onPointerMove(event: ToolPointerEvent): void {
    this.tool.updateAngle(event);
    const g = this.tool.gesture;
    if (g && this.linesWaiting) {
      // A press that is not yet a drag leaves the paper as it is.
      if (Math.hypot(event.x - g.press.x, event.y - g.press.y) < this.tool.options.hingeChoicePx) return;
      this.linesWaiting = false;
      const lines: PaperOperation =
        this.tool.options.foldKind === 'rabbitEar'
          ? { kind: 'rabbitEarLines', face: g.hit.face, point: g.hit.world, towards: this.onPressPlane(g, event) }
          : { kind: 'petalLines', face: g.hit.face, point: g.hit.world };
      void this.creaseLinesFirst(g, lines).then((made) => (made ? this.findHinges(g) : undefined));
      return;
    }
    if (g) this.chooseWhenReady(g);
  }

  override onModifiersChanged(event: ToolPointerEvent): void {
    this.tool.updateAngle(event);
  }

  override onPointerUp(event: ToolPointerEvent): void {
    const g = this.tool.gesture;
    if (!g) return;
    this.tool.updateAngle(event);
    g.released = true; // finished once the rotation has begun
    if (this.linesWaiting) {
      this.linesWaiting = false;
      this.tool.finish(); // pressed and let go: nothing made
      return;
    }
    this.chooseWhenReady(g);
  }

  override onCancel(): void {
    this.tool.abandon();
  }

  /**
   * A petal fold dragged from a flap with no creases of its own but its
   * centre line, a squash fold of a flap without its squash lines, a rabbit
   * ear of a triangle without its lines: the lines the fold takes are
   * creased first (one step of the log, as the diagram's folds and unfolds
   * leave them), and the press is on the face under it now. Whether they
   * were ('creased'; 'unchanged' when there were none to make), or null when
   * the gesture is over. (Let go before the fold is made, the lines stay:
   * creases, as paper keeps them.)
   */
  private async creaseLinesFirst(g: FoldGesture, lines: PaperOperation): Promise<'creased' | 'unchanged' | null> {
    const { ctx } = this.tool;
    try {
      const { snapshot, recorded } = await this.tool.track(ctx.apply(lines));
      if (recorded) {
        ctx.commit(recorded, snapshot);
        const hit = ctx.pick({ x: g.press.x, y: g.press.y });
        if (hit) g.hit = hit;
      }
      if (!this.tool.isCurrent(g)) return null;
      return recorded ? 'creased' : 'unchanged';
    } catch (error) {
      if (this.tool.isCurrent(g)) this.tool.fail(error);
      return null;
    }
  }

  /** Where the pointer is on the plane through the pressed point facing the table's normal (the way a rabbit ear's drag heads). */
  private onPressPlane(g: FoldGesture, event: ToolPointerEvent): Vec3 {
    const { origin, direction } = this.tool.ctx.ray({ x: event.x, y: event.y });
    const z = g.hit.world[2];
    const t = Math.abs(direction[2]) > 1e-9 ? (z - origin[2]) / direction[2] : 0;
    return [origin[0] + t * direction[0], origin[1] + t * direction[1], z];
  }

  private async findHinges(g: FoldGesture): Promise<void> {
    const { ctx } = this.tool;
    try {
      const { hinges, preferred } = await this.tool.track(ctx.hinges(g.hit.face, g.hit.world, this.tool.turnsFaceOver));
      if (!this.tool.isCurrent(g)) return;
      if (hinges.length === 0) {
        ctx.message(foldMessages.noCrease);
        this.tool.releasePointer();
        this.tool.finish();
        ctx.suggestTool('crease');
        return;
      }
      g.hinges = hinges;
      g.preferred = preferred;
      this.chooseWhenReady(g);
    } catch (error) {
      if (this.tool.isCurrent(g)) this.tool.fail(error);
    }
  }

  private async findCollapses(g: FoldGesture): Promise<void> {
    const { ctx } = this.tool;
    try {
      const collapses = await this.tool.track(ctx.planCollapses(g.hit.face, g.hit.world));
      if (!this.tool.isCurrent(g)) return;
      if (collapses.length === 0) {
        ctx.message(foldMessages.nothingToCollapse);
        this.tool.releasePointer();
        this.tool.finish();
        return;
      }
      this.collapses = collapses;
      this.chooseWhenReady(g);
    } catch (error) {
      if (this.tool.isCurrent(g)) this.tool.fail(error);
    }
  }

  /** Chooses the line (or the collapse) once it can be told (one, or a drag long enough), and begins. */
  private chooseWhenReady(g: FoldGesture): void {
    if (this.collapses && !g.planned) {
      const collapses = this.collapses;
      const drag = { from: { x: g.press.x, y: g.press.y }, to: { x: g.lastEvent.x, y: g.lastEvent.y } };
      const far = Math.hypot(drag.to.x - drag.from.x, drag.to.y - drag.from.y) >= this.tool.options.hingeChoicePx;
      const chosen = collapses.length === 1 ? collapses[0] : far ? chooseByLanding(collapses, (c) => c.landing, g.hit.world, drag, (p) => this.tool.ctx.project(p)) : null;
      if (chosen) {
        g.planned = chosen.operation;
        g.landing = chosen.landing;
        this.tool.transition('compounding');
      } else if (g.released) this.tool.finish();
      return;
    }
    if (!g.hinges || g.hinge) return;
    const { ctx, options } = this.tool;
    const drag = { from: { x: g.press.x, y: g.press.y }, to: { x: g.lastEvent.x, y: g.lastEvent.y } };
    let hinge: Hinge | undefined;
    if (g.hinges.length === 1) hinge = g.hinges[0];
    else if (Math.hypot(drag.to.x - drag.from.x, drag.to.y - drag.from.y) >= options.hingeChoicePx) {
      hinge = chooseHinge(g.hinges, g.hit.world, drag, (p) => ctx.project(p)) ?? g.hinges[Math.max(0, g.preferred)];
    }
    if (hinge) void this.begin(g, hinge);
    else if (g.released) this.tool.finish(); // pressed and let go: no fold
  }

  private async begin(g: FoldGesture, hinge: Hinge): Promise<void> {
    const { ctx, options } = this.tool;
    g.hinge = hinge;
    if (options.foldKind === 'squash' && !this.squashLinesAsked) {
      // The flap's squash lines first, if it has none; then the line is found again on the creased paper.
      this.squashLinesAsked = true;
      const made = await this.creaseLinesFirst(g, { kind: 'squashLines', face: g.hit.face, edge: hinge.edge, point: g.hit.world });
      if (made === null) return;
      if (made === 'creased') {
        Object.assign(g, { hinge: null, hinges: null });
        void this.findHinges(g);
        return;
      }
    }
    try {
      const ends = ctx.edgeEndpoints(hinge.edge);
      const axis = ends ? axisThrough(ends[0], ends[1]) : null;
      const disc = axis ? discFor(axis, g.hit.world) : null;
      if (!ends || !axis || !disc) {
        ctx.message(foldMessages.onAxis);
        this.tool.releasePointer();
        this.tool.finish();
        return;
      }
      Object.assign(g, { edge: hinge.edge, axisEnds: ends, axis });
      this.tool.setDisc(g, disc);
      this.tool.updateAngle(g.lastEvent); // moves made while the line was being found
      const kind = options.foldKind;
      if (kind !== 'fold' && kind !== 'collapse') {
        // A compound fold: planned by the solver, previewed along the drag, made on release.
        g.planned = await this.tool.track(ctx.planFold(g.hit.face, hinge.edge, kind));
        if (!this.tool.isCurrent(g)) return;
        this.tool.transition('compounding'); // a release meanwhile is taken up there
        return;
      }
      g.beginSent = true;
      const layers = g.press[options.allLayersModifier] ? 'all' : options.foldLayers;
      const upward = !this.tool.foldsBehind(g.lastEvent);
      await this.tool.track(ctx.beginRotation(g.hit.face, hinge.edge, layers, upward));
      if (!this.tool.isCurrent(g)) return; // cancelled meanwhile: abandon() has sent cancelRotation
      g.begun = true;
      this.tool.transition(g.released ? 'committing' : 'rotating');
    } catch (error) {
      if (this.tool.isCurrent(g)) this.tool.fail(error);
    }
  }
}
