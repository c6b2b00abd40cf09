// The Fold tool (paper §3.2): press on a face, and the solver's axis rule picks
// the crease it turns about (the one opposite the press, seen from the face's
// centre); drag, and the cursor's angle on the disc through the pressed point
// perpendicular to that axis rotates the face, live; release commits.
//
//   idle ──press on a face──▶ pressing ──rotation begun──▶ rotating ──release──▶ committing ──▶ idle
//                               │ no crease / Escape          │ Escape
//                               ▼                             ▼ (cancelRotation)
//                              idle                          idle
//
// Live updates are coalesced: at most one setRotation is in flight; when it is
// answered, the latest angle (if it changed) is sent next. The solver answers
// in order, so the final setRotation, endRotation and cancelRotation are sent
// without waiting.

import type { RecordedOperation } from '../sequence/recorded-operation';
import type { Hinge } from '../solver/paper';
import type { PaperOperation } from '../solver/protocol';
import { FoldCommitting } from './fold/committing';
import { foldMessages } from './fold/messages';
import { FoldCompounding } from './fold/compounding';
import { FoldIdle } from './fold/idle';
import { FoldPressing } from './fold/pressing';
import { FoldRotating } from './fold/rotating';
import {
  angleOnDisc,
  continueAngle,
  followPointer,
  formatAngle,
  pointOnDisc,
  snapAngle,
  towardViewerSign,
  type Axis,
  type Disc,
} from './rotation-angle';
import { dot, normalize, scale, sub } from './vec3';
import { Tool, type PickHit, type ToolContext, type ToolOptions, type ToolPointerEvent } from './tool';
import type { Vec3 } from './vec3';

export { foldMessages } from './fold/messages';

export type FoldStateId = 'idle' | 'pressing' | 'rotating' | 'committing' | 'compounding';

/** Everything about the rotation in progress. */
export interface FoldGesture {
  /** Increases with every gesture; answers for an older one are ignored. */
  id: number;
  press: ToolPointerEvent;
  hit: PickHit;
  edge: number | null;
  axisEnds: readonly [Vec3, Vec3] | null;
  axis: Axis | null;
  disc: Disc | null;
  /** Unit direction from the pressed point towards the eye, at the press. */
  towardEye: Vec3;
  /**
   * +1 or −1: the sign of the angles that lift the pressed point towards the
   * viewer (a valley fold as the viewer sees it); 0 when the disc is seen
   * nearly face-on and the cursor's angle on it says which way.
   */
  side: -1 | 0 | 1;
  /** The continuous (unwrapped, unsnapped) angle of the cursor, radians. */
  rawAngle: number;
  /** The angle to apply (snapped), radians. */
  angle: number;
  snappedTo: number | null;
  cursor: Vec3 | null;
  /** The latest pointer event, replayed once the disc is known. */
  lastEvent: ToolPointerEvent;
  /** beginRotation has been sent / answered. */
  beginSent: boolean;
  begun: boolean;
  /** The pointer went up before the rotation had begun. */
  released: boolean;
  /** The last angle sent with setRotation (0: the pose at beginRotation). */
  sentAngle: number;
  setInFlight: boolean;
  /** The flap stopped against paper in its way, and the page said so. */
  stopShown: boolean;
  /** The lines the pressed face can turn about (null until the solver answers), and the axis rule's. */
  hinges: readonly Hinge[] | null;
  preferred: number;
  /** The one chosen (by the drag when there are several), once chosen. */
  hinge: Hinge | null;
  /** A compound fold the solver planned for that line (the tool's fold kind is not a plain fold). */
  planned: RecordedOperation | null;
  /** For a collapse, where it lands the pressed point (its preview follows the pointer's way there). */
  landing: Vec3 | null;
}

export class FoldTool extends Tool<FoldStateId> {
  readonly id = 'fold' as const;
  protected readonly states = {
    idle: new FoldIdle(this),
    pressing: new FoldPressing(this),
    rotating: new FoldRotating(this),
    committing: new FoldCommitting(this),
    compounding: new FoldCompounding(this),
  };

  gesture: FoldGesture | null = null;
  private gestureCount = 0;
  /** The hover highlight: the point asked about (one request at a time), and the latest one waiting. */
  private hoverAsked: ToolPointerEvent | null = null;
  private hoverNext: ToolPointerEvent | null = null;
  private hoverShown = false;

  constructor(ctx: ToolContext, options: Partial<ToolOptions> = {}) {
    super(ctx, options);
    this.transition('idle');
  }

  startGesture(press: ToolPointerEvent, hit: PickHit): FoldGesture {
    this.gesture = {
      id: ++this.gestureCount,
      press,
      hit,
      edge: null,
      axisEnds: null,
      axis: null,
      disc: null,
      towardEye: [0, 0, 1],
      side: 0,
      rawAngle: 0,
      angle: 0,
      snappedTo: null,
      cursor: null,
      lastEvent: press,
      beginSent: false,
      begun: false,
      released: false,
      sentAngle: 0,
      setInFlight: false,
      stopShown: false,
      hinges: null,
      preferred: -1,
      hinge: null,
      planned: null,
      landing: null,
    };
    return this.gesture;
  }

  /** Whether `gesture` is still the one in progress (not cancelled, failed or finished). */
  isCurrent(gesture: FoldGesture): boolean {
    return this.gesture === gesture;
  }

  /**
   * Shows what a press at the hovered point would fold (null: nothing, the
   * pointer left the paper or a gesture starts). One request at a time; the
   * latest point waiting is asked next.
   */
  hover(event: ToolPointerEvent | null): void {
    const { ctx } = this;
    if (!ctx.showHover) return;
    if (!event) {
      this.hoverNext = null;
      this.hoverAsked = null;
      if (this.hoverShown) ctx.showHover(null);
      this.hoverShown = false;
      return;
    }
    if (this.hoverAsked) {
      this.hoverNext = event;
      return;
    }
    const hit = ctx.pick({ x: event.x, y: event.y });
    if (!hit) {
      if (this.hoverShown) ctx.showHover(null);
      this.hoverShown = false;
      return;
    }
    this.hoverAsked = event;
    const layers = event[this.options.allLayersModifier] ? 'all' : this.options.foldLayers;
    const upward = !this.foldsBehind(event);
    const asked = event;
    const show = async () => {
      const own = this.turnsFaceOver;
      const { hinges, preferred } = await ctx.hinges(hit.face, hit.world, own);
      const hinge = hinges[Math.max(0, preferred)];
      if (!hinge) return null;
      // A compound fold turns the face over: what else moves is planned at the press.
      const faces = own ? [hit.face] : await ctx.movingFaces(hit.face, hinge.edge, layers, upward);
      return { line: hinge.ends, faces };
    };
    this.track(show()).then(
      (hover) => {
        if (this.hoverAsked !== asked) return; // withdrawn meanwhile
        this.hoverAsked = null;
        ctx.showHover?.(hover);
        this.hoverShown = hover !== null;
        const next = this.hoverNext;
        this.hoverNext = null;
        if (next && this.state === 'fold.idle') this.hover(next);
      },
      () => {
        // A layer in the way is held, or the paper changed meanwhile: no highlight.
        if (this.hoverAsked !== asked) return;
        this.hoverAsked = null;
        ctx.showHover?.(null);
        this.hoverShown = false;
      },
    );
  }

  /** Sets the disc of the gesture, and which way is towards the viewer. */
  setDisc(g: FoldGesture, disc: Disc): void {
    g.disc = disc;
    const view = this.ctx.ray({ x: g.press.x, y: g.press.y }).direction;
    g.towardEye = normalize(scale(view, -1)) ?? [0, 0, 1];
    g.side = towardViewerSign(disc, g.towardEye);
  }

  /**
   * The angle the pointer asks for, snapped unless the snapping modifier is
   * held; the disc is redrawn.
   *
   * Seen nearly face-on, the angle is the cursor's on the disc (paper §3.2).
   * Otherwise the pressed point follows the pointer: the angle is the one
   * that puts it nearest the pointer on screen, over the half-turn that
   * lifts it towards the viewer (a valley fold as the viewer sees it), or
   * with the fold-behind modifier the half-turn that takes it away (a
   * mountain fold), so that a straight drag from above to where the point
   * must land folds it there. Within `flatSnapPx` of where the point lies
   * flat, the fold snaps flat.
   */
  updateAngle(event: ToolPointerEvent): void {
    const g = this.gesture;
    if (!g) return;
    g.lastEvent = event;
    const disc = g.disc;
    if (!disc) return;
    const pointer = { x: event.x, y: event.y };
    let flat: number;
    if (g.side === 0) {
      const hit = angleOnDisc(disc, this.ctx.ray(pointer));
      // A ray parallel to the disc (or through its centre) keeps the last angle.
      if (hit) {
        g.rawAngle = continueAngle(g.rawAngle, hit.angle);
        g.cursor = hit.point;
      }
      flat = g.rawAngle >= 0 ? Math.PI : -Math.PI;
    } else {
      const sign = this.foldsBehind(event) ? -g.side : g.side;
      const hit = followPointer(disc, (p) => this.ctx.project(p), pointer, sign > 0 ? 0 : -Math.PI, sign > 0 ? Math.PI : 0, g.rawAngle);
      g.rawAngle = hit.angle;
      g.cursor = hit.point;
      flat = sign * Math.PI;
    }
    const snapping = this.snappingEnabled(event);
    const flatOnScreen = this.ctx.project(pointOnDisc(disc, flat));
    if (snapping && Math.hypot(flatOnScreen.x - pointer.x, flatOnScreen.y - pointer.y) <= this.options.flatSnapPx) {
      g.angle = flat;
      g.snappedTo = flat > 0 ? 180 : -180;
    } else {
      const snapped = snapAngle(g.rawAngle, { enabled: snapping, toleranceDegrees: this.options.angleSnapDegrees });
      g.angle = snapped.angle;
      g.snappedTo = snapped.snappedTo;
    }
    this.showDisc();
  }

  /**
   * Whether the gesture's angle carries the pressed point towards the viewer
   * (a valley fold as the viewer sees it) rather than away (a mountain fold).
   */
  towardViewer(g: FoldGesture): boolean {
    if (!g.disc) return g.angle >= 0;
    const moved = sub(pointOnDisc(g.disc, g.angle / 2), g.hit.world);
    return dot(moved, g.towardEye) >= 0;
  }

  showDisc(): void {
    const g = this.gesture;
    if (!g?.disc || g.edge === null || !g.axisEnds) return;
    this.ctx.showDisc({
      ...g.disc,
      face: g.hit.face,
      edge: g.edge,
      axis: g.axisEnds,
      angle: g.angle,
      snappedTo: g.snappedTo,
      label: g.angle === 0 ? formatAngle(0) : `${this.towardViewer(g) ? 'Valley' : 'Mountain'} ${formatAngle(Math.abs(g.angle))}`,
      cursor: g.cursor,
    });
  }

  /** Sends the latest angle unless a setRotation is still in flight (then it goes when that one is answered). */
  sendAngle(): void {
    const g = this.gesture;
    if (!g?.begun || g.setInFlight || g.angle === g.sentAngle) return;
    g.setInFlight = true;
    g.sentAngle = g.angle;
    this.track(this.ctx.setRotation(g.angle)).then(
      (answer) => {
        g.setInFlight = false;
        // Stopped against paper in its way: said once a gesture (the paper turns no further that way).
        if (answer?.stopped && !g.stopShown && this.isCurrent(g)) {
          g.stopShown = true;
          this.ctx.message(foldMessages.stopped);
        }
        if (this.isCurrent(g) && this.state === 'fold.rotating') this.sendAngle();
      },
      (error: unknown) => {
        g.setInFlight = false;
        if (this.isCurrent(g)) this.fail(error);
      },
    );
  }

  /** The gesture's operation, as logged. */
  operation(): PaperOperation | null {
    const g = this.gesture;
    if (!g || g.edge === null) return null;
    return { kind: 'rotate', face: g.hit.face, edge: g.edge, angleRadians: g.angle };
  }

  /** Ends the gesture (committed, cancelled or failed): the disc goes, the tool idles. */
  finish(): void {
    this.gesture = null;
    this.ctx.showDisc(null);
    this.transition('idle');
  }

  /** Cancels the rotation in the solver (if one was begun) and ends the gesture: the paper is as before. */
  abandon(): void {
    const g = this.gesture;
    if (g?.beginSent) void this.track(this.ctx.cancelRotation()).catch((error: unknown) => this.ctx.reportError?.(error));
    this.finish();
  }

  fail(error: unknown): void {
    this.releasePointer();
    this.abandon();
    this.ctx.reportError?.(error);
  }

  protected override onDeactivate(): void {
    this.ctx.showDisc(null);
  }
}
