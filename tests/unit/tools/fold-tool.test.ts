import { describe, expect, it } from 'vitest';
import { FoldTool, foldMessages } from '../../../web/tools/fold-tool';
import type { Vec3 } from '../../../web/tools/vec3';
import { FakeContext, fakeFoldRecord, flush, topView } from './support/fake-context';

// A camera looking along −x: world (y, z) → screen (100 + 100y, 200 − 100z).
// The axis is the crease (0, 0.5, 0) → (1, 0.5, 0) (edge 4, direction +x);
// face 1 is pressed at (0.5, 1, 0), so the disc has centre (0.5, 0.5, 0),
// radius 0.5, and angle 0 towards +y. A cursor at angle θ on the disc is
// on screen at (150 + 50 cos θ, 200 − 50 sin θ).

const deg = (d: number) => (d * Math.PI) / 180;
const pressed: Vec3 = [0.5, 1, 0];
const press = { x: 200, y: 200 };

function at(degrees: number, extra: Record<string, unknown> = {}) {
  const a = deg(degrees);
  return { x: 150 + 50 * Math.cos(a), y: 200 - 50 * Math.sin(a), ...extra };
}

function setup() {
  const ctx = new FakeContext();
  ctx.projectFn = (p) => ({ x: 100 + 100 * p[1], y: 200 - 100 * p[2] });
  ctx.rayFn = (s) => ({ origin: [10, (s.x - 100) / 100, (200 - s.y) / 100], direction: [-1, 0, 0] });
  ctx.viewDirectionFn = () => [-1, 0, 0];
  ctx.pickFn = (s) => (Math.hypot(s.x - press.x, s.y - press.y) < 5 ? { face: 1, world: pressed, creasePattern: [0.5, 1] } : null);
  ctx.axisAnswer = 4;
  ctx.edges.set(4, [
    [0, 0.5, 0],
    [1, 0.5, 0],
  ]);
  const tool = new FoldTool(ctx);
  return { ctx, tool };
}

function setAngles(ctx: FakeContext): number[] {
  return ctx.callsOf('setRotation').map((c) => c.args[0] as number);
}

describe('the fold tool', () => {
  it('presses a face, finds its axis, rotates live and commits the recorded fold', async () => {
    const { ctx, tool } = setup();
    expect(tool.pointerDown(press)).toBe(true);
    expect(tool.state).toBe('fold.pressing');
    await flush();
    expect(ctx.calls.slice(0, 2)).toEqual([
      { kind: 'hinges', args: [1, pressed] },
      { kind: 'beginRotation', args: [1, 4, 'lifted', true] },
    ]);
    expect(tool.state).toBe('fold.rotating');
    expect(ctx.lastDisc).toMatchObject({ face: 1, edge: 4, centre: [0.5, 0.5, 0], radius: 0.5, start: [0, 1, 0], angle: 0, label: '0°' });

    tool.pointerMove(at(45));
    expect(setAngles(ctx)).toHaveLength(1);
    expect(setAngles(ctx)[0]).toBeCloseTo(deg(45), 12);
    expect(ctx.lastDisc!.label).toBe('Valley 45°');
    await flush();
    tool.pointerMove(at(91)); // snaps to 90°
    expect(setAngles(ctx)[1]).toBe(Math.PI / 2);
    expect(ctx.lastDisc).toMatchObject({ snappedTo: 90, label: 'Valley 90°' });
    tool.pointerUp(at(91));
    expect(tool.state).toBe('fold.committing');
    await tool.whenIdle();
    expect(ctx.callKinds).toEqual(['hinges', 'beginRotation', 'setRotation', 'setRotation', 'endRotation']);
    expect(ctx.commits).toEqual([{ operation: fakeFoldRecord(1, 4, Math.PI / 2), snapshot: Uint8Array.of(1) }]);
    expect(ctx.lastDisc).toBeNull();
    expect(tool.state).toBe('fold.idle');
  });

  it('says "Draw a fold line first" on a face without a crease, and suggests the crease tool', async () => {
    const { ctx, tool } = setup();
    ctx.axisAnswer = -1;
    tool.pointerDown(press);
    await tool.whenIdle();
    expect(ctx.messages).toEqual([foldMessages.noCrease]);
    expect(ctx.suggestions).toEqual(['crease']);
    expect(ctx.callKinds).toEqual(['hinges']);
    expect(tool.state).toBe('fold.idle');
    tool.pointerUp(press);
    // The pointer was let go of: the next press is a new gesture.
    ctx.axisAnswer = 4;
    expect(tool.pointerDown(press)).toBe(true);
  });

  it('does not take a press off the paper (the page may orbit the camera instead)', () => {
    const { ctx, tool } = setup();
    expect(tool.pointerDown({ x: 10, y: 10 })).toBe(false);
    expect(tool.state).toBe('fold.idle');
    expect(ctx.calls).toEqual([]);
  });

  it('keeps at most one setRotation in flight, then sends the latest angle', async () => {
    const { ctx, tool } = setup();
    tool.pointerDown(press);
    await flush();
    ctx.holdKinds.add('setRotation');
    for (const d of [30, 40, 50, 60]) tool.pointerMove(at(d));
    expect(setAngles(ctx)).toHaveLength(1);
    expect(setAngles(ctx)[0]).toBeCloseTo(deg(30), 12);
    ctx.release('setRotation');
    await flush();
    expect(setAngles(ctx)).toHaveLength(2);
    expect(setAngles(ctx)[1]).toBeCloseTo(deg(60), 12);
    ctx.release('setRotation');
    await flush();
    tool.pointerMove(at(60)); // no change: nothing to send
    expect(setAngles(ctx)).toHaveLength(2);
    expect(ctx.heldCount()).toBe(0);
  });

  it('sends the final angle and ends at once on release, even with a setRotation in flight', async () => {
    const { ctx, tool } = setup();
    tool.pointerDown(press);
    await flush();
    ctx.holdKinds.add('setRotation');
    tool.pointerMove(at(30));
    tool.pointerMove(at(120));
    tool.pointerUp(at(120));
    expect(ctx.callKinds).toEqual(['hinges', 'beginRotation', 'setRotation', 'setRotation', 'endRotation']);
    expect(setAngles(ctx)[1]).toBeCloseTo(deg(120), 12);
    ctx.release('setRotation');
    ctx.release('setRotation');
    await tool.whenIdle();
    expect(ctx.commits).toHaveLength(1);
    // The solver had the final angle when the rotation ended.
    expect(ctx.commits[0]!.operation).toEqual(fakeFoldRecord(1, 4, deg(120)));
  });

  it('cancels on Escape while rotating: the rotation is cancelled, nothing is committed', async () => {
    const { ctx, tool } = setup();
    tool.pointerDown(press);
    await flush();
    tool.pointerMove(at(70));
    tool.keyDown({ key: 'Escape' });
    expect(tool.state).toBe('fold.idle');
    expect(ctx.lastDisc).toBeNull();
    tool.pointerUp(at(70));
    await tool.whenIdle();
    expect(ctx.callKinds).toEqual(['hinges', 'beginRotation', 'setRotation', 'cancelRotation']);
    expect(ctx.commits).toEqual([]);
  });

  it('cancels on Escape before the axis is known: nothing is begun', async () => {
    const { ctx, tool } = setup();
    ctx.holdKinds.add('hinges');
    tool.pointerDown(press);
    tool.keyDown({ key: 'Escape' });
    expect(tool.state).toBe('fold.idle');
    ctx.release('hinges');
    await tool.whenIdle();
    expect(ctx.callKinds).toEqual(['hinges']);
    expect(tool.state).toBe('fold.idle');
  });

  it('cancels on Escape while the rotation is beginning: cancelRotation follows beginRotation', async () => {
    const { ctx, tool } = setup();
    ctx.holdKinds.add('beginRotation');
    tool.pointerDown(press);
    await flush();
    tool.pointerMove(at(50));
    tool.keyDown({ key: 'Escape' });
    expect(ctx.callKinds).toEqual(['hinges', 'beginRotation', 'cancelRotation']);
    ctx.release('beginRotation');
    await tool.whenIdle();
    expect(ctx.callKinds).toEqual(['hinges', 'beginRotation', 'cancelRotation']);
    expect(tool.state).toBe('fold.idle');
  });

  it('makes no fold of a press without a drag (or a drag back to 0°)', async () => {
    const { ctx, tool } = setup();
    tool.pointerDown(press);
    await flush();
    tool.pointerMove(at(40));
    await flush();
    tool.pointerMove(at(2)); // snaps to 0°
    tool.pointerUp(at(2));
    await tool.whenIdle();
    expect(ctx.callKinds).toEqual(['hinges', 'beginRotation', 'setRotation', 'setRotation', 'cancelRotation']);
    expect(setAngles(ctx)[1]).toBe(0);
    expect(ctx.commits).toEqual([]);
  });

  it('keeps a quick drag released before the solver answered', async () => {
    const { ctx, tool } = setup();
    ctx.holdKinds.add('hinges');
    tool.pointerDown(press);
    tool.pointerMove(at(45));
    tool.pointerMove(at(90));
    tool.pointerUp(at(90));
    expect(tool.state).toBe('fold.pressing');
    ctx.release('hinges');
    await tool.whenIdle();
    expect(ctx.callKinds).toEqual(['hinges', 'beginRotation', 'setRotation', 'endRotation']);
    expect(setAngles(ctx)).toEqual([Math.PI / 2]);
    expect(ctx.commits[0]!.operation).toEqual(fakeFoldRecord(1, 4, Math.PI / 2));
  });

  it('does not snap the angle while the modifier is held, also when it changes without a move', async () => {
    const { ctx, tool } = setup();
    tool.pointerDown(press);
    await flush();
    tool.pointerMove(at(88, { altKey: true }));
    expect(setAngles(ctx)[0]).toBeCloseTo(deg(88), 12);
    expect(ctx.lastDisc!.snappedTo).toBeNull();
    await flush();
    tool.keyUp({ key: 'Alt' });
    expect(setAngles(ctx)[1]).toBe(Math.PI / 2);
    expect(ctx.lastDisc!.snappedTo).toBe(90);
  });

  it('keeps the last angle while the cursor ray runs parallel to the disc', async () => {
    const { ctx, tool } = setup();
    const camera = ctx.rayFn;
    ctx.rayFn = (s) => (s.x > 1000 ? { origin: [0.5, 0, 0], direction: [0, 1, 0] } : camera(s));
    tool.pointerDown(press);
    await flush();
    tool.pointerMove(at(45));
    await flush();
    tool.pointerMove({ x: 2000, y: 0 });
    expect(ctx.lastDisc!.angle).toBeCloseTo(deg(45), 12);
    expect(setAngles(ctx)).toHaveLength(1);
  });

  it('rotates continuously past the flat fold instead of jumping a turn, and stops at 180°', async () => {
    const { ctx, tool } = setup();
    tool.pointerDown(press);
    await flush();
    for (const d of [60, 120, 170, 190, 200]) {
      tool.pointerMove(at(d));
      await flush();
    }
    expect(ctx.lastDisc!.angle).toBe(Math.PI);
    expect(Math.min(...setAngles(ctx))).toBeGreaterThan(0);
  });

  describe('seen from above (the disc edge-on): the pressed point follows the pointer', () => {
    // The top view: world (x, y) → screen (100 + 100x, 300 − 100y), looking down −z.
    // The crease runs along y = 0.5; the press at (0.5, 1) is on screen (150, 200),
    // the point it lands on when folded flat, (0.5, 0), is (150, 300).
    function fromAbove() {
      const { ctx, tool } = setup();
      ctx.projectFn = topView.project;
      ctx.rayFn = topView.ray;
      ctx.viewDirectionFn = topView.viewDirection;
      ctx.pickFn = () => ({ face: 1, world: pressed, creasePattern: [0.5, 1] });
      return { ctx, tool };
    }

    it('a straight drag onto where the point must land folds it flat towards the viewer (a valley fold), with no tilt', async () => {
      const { ctx, tool } = fromAbove();
      tool.pointerDown({ x: 150, y: 200 });
      await flush();
      expect(tool.state).toBe('fold.rotating');
      // Halfway to the crease on screen: the point is raised by 60° (cos 60° = ½ of the radius left).
      tool.pointerMove({ x: 150, y: 225 });
      await flush();
      expect(setAngles(ctx).at(-1)).toBeCloseTo(deg(60), 9);
      expect(ctx.lastDisc!.label).toBe('Valley 60°');
      // Over the crease: standing up.
      tool.pointerMove({ x: 150, y: 250 });
      await flush();
      expect(setAngles(ctx).at(-1)).toBeCloseTo(deg(90), 9);
      // 10 px short of the landing point: snapped flat.
      tool.pointerMove({ x: 153, y: 290 });
      await flush();
      expect(ctx.lastDisc).toMatchObject({ snappedTo: 180, angle: Math.PI, label: 'Valley 180°' });
      tool.pointerUp({ x: 153, y: 290 });
      await tool.whenIdle();
      expect(ctx.commits).toEqual([{ operation: fakeFoldRecord(1, 4, Math.PI), snapshot: Uint8Array.of(1) }]);
    });

    it('past the landing point it stays flat, and does not snap 13 px away', async () => {
      const { ctx, tool } = fromAbove();
      tool.pointerDown({ x: 150, y: 200 });
      await flush();
      tool.pointerMove({ x: 150, y: 380 });
      await flush();
      expect(setAngles(ctx).at(-1)).toBe(Math.PI);
      tool.pointerMove({ x: 150, y: 287 });
      await flush();
      expect(ctx.lastDisc!.snappedTo).toBeNull();
      expect(setAngles(ctx).at(-1)).toBeCloseTo(Math.acos(-0.74), 9);
    });

    it('with Shift held the same drag folds behind (a mountain fold)', async () => {
      const { ctx, tool } = fromAbove();
      tool.pointerDown({ x: 150, y: 200, shiftKey: true });
      await flush();
      tool.pointerMove({ x: 150, y: 250, shiftKey: true });
      await flush();
      expect(setAngles(ctx).at(-1)).toBeCloseTo(deg(-90), 9);
      expect(ctx.lastDisc!.label).toBe('Mountain 90°');
      tool.pointerUp({ x: 151, y: 298, shiftKey: true });
      await tool.whenIdle();
      expect(ctx.commits).toEqual([{ operation: fakeFoldRecord(1, 4, -Math.PI), snapshot: Uint8Array.of(1) }]);
    });

    it('a twitch of a few pixels records nothing, though from above it turns the face by tens of degrees', async () => {
      const { ctx, tool } = fromAbove();
      tool.pointerDown({ x: 150, y: 200 });
      await flush();
      tool.pointerMove({ x: 151, y: 205 });
      await flush();
      expect(Math.abs(setAngles(ctx).at(-1)!)).toBeGreaterThan(deg(20));
      tool.pointerUp({ x: 151, y: 205 });
      await tool.whenIdle();
      expect(ctx.commits).toEqual([]);
      expect(ctx.callKinds.at(-1)).toBe('cancelRotation');
    });
  });

  describe('with several lines to fold about, the drag chooses', () => {
    // From above: the crease y = 0.5 (edge 4) and the crease x = 0.5 (edge 7); the press at (0.8, 0.9).
    const press3: Vec3 = [0.8, 0.9, 0];
    function twoLines() {
      const ctx = new FakeContext();
      ctx.pickFn = () => ({ face: 2, world: press3, creasePattern: [0.8, 0.9] });
      ctx.edges.set(4, [
        [0, 0.5, 0],
        [1, 0.5, 0],
      ]);
      ctx.edges.set(7, [
        [0.5, 0, 0],
        [0.5, 1, 0],
      ]);
      ctx.hingesAnswer = {
        hinges: [
          { edge: 4, ends: [[0, 0.5, 0], [1, 0.5, 0]] },
          { edge: 7, ends: [[0.5, 0, 0], [0.5, 1, 0]] },
        ],
        preferred: 0,
      };
      return { ctx, tool: new FoldTool(ctx) };
    }
    const at3 = (p: Vec3) => topView.project(p);

    it('waits for the drag, then folds about the line the drag goes across', async () => {
      const { ctx, tool } = twoLines();
      tool.pointerDown(at3(press3));
      await flush();
      expect(tool.state).toBe('fold.pressing');
      expect(ctx.callKinds).toEqual(['hinges']);
      // Towards the left: across the vertical line.
      tool.pointerMove({ x: at3(press3).x - 8, y: at3(press3).y + 1 });
      await flush();
      expect(ctx.callsOf('beginRotation')[0]!.args).toEqual([2, 7, 'lifted', true]);
      expect(tool.state).toBe('fold.rotating');
      tool.pointerMove(at3([0.2, 0.9, 0]));
      tool.pointerUp(at3([0.2, 0.9, 0]));
      await tool.whenIdle();
      expect(ctx.commits).toEqual([{ operation: fakeFoldRecord(2, 7, -Math.PI), snapshot: Uint8Array.of(1) }]);
    });

    it('a drag down folds about the horizontal line; Ctrl at the press takes all layers, Shift folds behind', async () => {
      const { ctx, tool } = twoLines();
      tool.pointerDown({ ...at3(press3), ctrlKey: true, shiftKey: true });
      await flush();
      tool.pointerMove({ x: at3(press3).x, y: at3(press3).y + 10, shiftKey: true });
      await flush();
      expect(ctx.callsOf('beginRotation')[0]!.args).toEqual([2, 4, 'all', false]);
    });

    it('pressed and let go before the drag chose a line: nothing is begun', async () => {
      const { ctx, tool } = twoLines();
      tool.pointerDown(at3(press3));
      await flush();
      tool.pointerUp({ x: at3(press3).x + 2, y: at3(press3).y });
      await tool.whenIdle();
      expect(ctx.callKinds).toEqual(['hinges']);
      expect(tool.state).toBe('fold.idle');
    });

    it('hovering shows the line of the axis rule and the faces that would turn', async () => {
      const { ctx, tool } = twoLines();
      tool.pointerMove(at3(press3));
      await tool.whenIdle();
      expect(ctx.hovers.at(-1)).toEqual({ line: [[0, 0.5, 0], [1, 0.5, 0]], faces: [2] });
      expect(ctx.callsOf('movingFaces')[0]!.args).toEqual([2, 4, 'lifted', true]);
      ctx.pickFn = () => null;
      tool.pointerMove({ x: 5, y: 5 });
      expect(ctx.hovers.at(-1)).toBeNull();
    });
  });

  it('a release below the smallest fold (4° on a disc seen face-on) records nothing', async () => {
    const { ctx, tool } = setup();
    tool.pointerDown(press);
    await flush();
    tool.pointerMove(at(30));
    tool.pointerUp(at(6, { altKey: true })); // unsnapped, but still a twitch
    await tool.whenIdle();
    expect(ctx.commits).toEqual([]);
    expect(ctx.callKinds.at(-1)).toBe('cancelRotation');
  });

  it('reports a failing solver call, cancels the rotation and idles', async () => {
    const { ctx, tool } = setup();
    ctx.failKinds.add('setRotation');
    tool.pointerDown(press);
    await flush();
    tool.pointerMove(at(45));
    await tool.whenIdle();
    expect(ctx.errors).toHaveLength(1);
    expect(ctx.callKinds).toEqual(['hinges', 'beginRotation', 'setRotation', 'cancelRotation']);
    expect(tool.state).toBe('fold.idle');
    expect(tool.capturedPointer).toBeNull();
  });
});
