import { describe, expect, it } from 'vitest';
import { CreaseTool, creaseMessages } from '../../../web/tools/crease-tool';
import { FakeContext, flush } from './support/fake-context';

// The unit square from above: corner (0,0) at (100,300), corner (1,1) at (200,200).

function setup() {
  const ctx = new FakeContext();
  const tool = new CreaseTool(ctx);
  return { ctx, tool };
}

describe('the crease tool', () => {
  it('draws a line corner to corner, both ends snapped, and creases along the camera rays', async () => {
    const { ctx, tool } = setup();
    expect(tool.state).toBe('crease.idle');
    expect(tool.pointerDown({ x: 104, y: 296 })).toBe(true);
    expect(tool.state).toBe('crease.pointing');
    tool.pointerMove({ x: 150, y: 250 });
    expect(tool.state).toBe('crease.drawing');
    tool.pointerMove({ x: 196, y: 205 });
    const live = ctx.lastGuides!;
    expect(live.line).toEqual({ from: { x: 100, y: 300 }, to: { x: 200, y: 200 } });
    expect(live.start?.guide.kind).toBe('vertex');
    expect(live.cursor.guide).toMatchObject({ kind: 'vertex', vertex: 2 });
    expect(live.operation).toEqual({ kind: 'splitOrthographic', pointA: [0, 0, 10], pointB: [1, 1, 10], viewDirection: [0, 0, -1] });

    tool.pointerUp({ x: 197, y: 204 });
    expect(tool.state).toBe('crease.applying');
    expect(ctx.callKinds).toEqual(['apply']);
    expect(ctx.calls[0]!.args[0]).toEqual({ kind: 'splitOrthographic', pointA: [0, 0, 10], pointB: [1, 1, 10], viewDirection: [0, 0, -1] });
    await tool.whenIdle();
    expect(tool.state).toBe('crease.idle');
    expect(ctx.commits).toHaveLength(1);
    // The recorded crease, as the solver answered it, not the rays of the gesture.
    expect(ctx.commits[0]!.operation).toEqual({ kind: 'crease', segments: [0, 0, 1, 1] });
    expect(ctx.commits[0]!.snapshot).toEqual(Uint8Array.of(1));
    expect(ctx.suggestions).toEqual(['fold']);
    expect(ctx.lastGuides).toBeNull();
    expect(ctx.messages).toEqual([]);
  });

  it('stays the Crease tool after a precrease (folded and unfolded, nothing follows it): the next line of the series needs no tool choice', async () => {
    const ctx = new FakeContext();
    const tool = new CreaseTool(ctx, { creaseSense: 'valley' });
    tool.pointerDown({ x: 104, y: 296 });
    tool.pointerMove({ x: 150, y: 250 });
    tool.pointerMove({ x: 196, y: 205 });
    tool.pointerUp({ x: 197, y: 204 });
    await tool.whenIdle();
    expect(ctx.calls[0]!.args[0]).toMatchObject({ kind: 'splitOrthographic', sense: 'valley' });
    expect(ctx.commits).toHaveLength(1);
    expect(ctx.suggestions).toEqual([]);
  });

  it('snaps the end live while it moves, then lets go of the snap', () => {
    const { ctx, tool } = setup();
    tool.pointerDown({ x: 100, y: 300 });
    tool.pointerMove({ x: 152, y: 303 }); // near the bottom edge's midpoint
    expect(ctx.lastGuides!.cursor.guide).toMatchObject({ kind: 'division', label: '1/2' });
    expect(ctx.lastGuides!.line!.to).toEqual({ x: 150, y: 300 });
    tool.pointerMove({ x: 170, y: 245 }); // inside the sheet, off every edge and angle ray
    expect(ctx.lastGuides!.cursor.guide.kind).toBe('free');
    expect(ctx.lastGuides!.line!.to).toEqual({ x: 170, y: 245 });
  });

  it('snaps the end to the angle sections of the start vertex', () => {
    const { ctx, tool } = setup();
    tool.pointerDown({ x: 101, y: 299 }); // the corner (0,0)
    // Near the corner's bisector (towards (1,1)), 3 px off it.
    tool.pointerMove({ x: 152, y: 252 });
    const guide = ctx.lastGuides!.cursor.guide;
    expect(guide).toMatchObject({ kind: 'angle', n: 2, vertex: 0 });
    const to = ctx.lastGuides!.line!.to;
    expect(to.x - 100).toBeCloseTo(300 - to.y, 9);
  });

  it('says so, and commits nothing, when the line crosses no face', async () => {
    const { ctx, tool } = setup();
    ctx.facesSplitAnswer = 0;
    tool.pointerDown({ x: 20, y: 20 });
    tool.pointerMove({ x: 60, y: 20 });
    tool.pointerUp({ x: 60, y: 20 });
    await tool.whenIdle();
    expect(ctx.callKinds).toEqual(['apply']);
    expect(ctx.messages).toEqual([creaseMessages.crossesNoFace]);
    expect(ctx.commits).toEqual([]);
    expect(ctx.suggestions).toEqual([]);
    expect(tool.state).toBe('crease.idle');
  });

  it('cancels on Escape: no split, guides hidden, and the next press starts afresh', async () => {
    const { ctx, tool } = setup();
    tool.pointerDown({ x: 100, y: 300 });
    tool.pointerMove({ x: 180, y: 220 });
    expect(tool.state).toBe('crease.drawing');
    tool.keyDown({ key: 'Escape' });
    expect(tool.state).toBe('crease.idle');
    expect(ctx.lastGuides).toBeNull();
    tool.pointerUp({ x: 180, y: 220 }); // the release after Escape does nothing
    await tool.whenIdle();
    expect(ctx.calls).toEqual([]);
    expect(tool.pointerDown({ x: 100, y: 300 })).toBe(true);
    expect(tool.state).toBe('crease.pointing');
  });

  it('treats a press and release without a drag as a click that makes nothing', async () => {
    const { ctx, tool } = setup();
    tool.pointerDown({ x: 150, y: 250 });
    tool.pointerMove({ x: 152, y: 251 }); // within the 3 px drag threshold
    expect(tool.state).toBe('crease.pointing');
    tool.pointerUp({ x: 152, y: 251 });
    await tool.whenIdle();
    expect(tool.state).toBe('crease.idle');
    expect(ctx.calls).toEqual([]);
  });

  it('refuses a line whose snapped ends coincide', async () => {
    const { ctx, tool } = setup();
    tool.pointerDown({ x: 97, y: 300 });
    tool.pointerMove({ x: 104, y: 302 }); // dragged 7 px, but both ends snap to the same corner
    tool.pointerUp({ x: 104, y: 302 });
    await tool.whenIdle();
    expect(ctx.calls).toEqual([]);
    expect(ctx.messages).toEqual([creaseMessages.tooShort]);
  });

  it('lets an unsnapped end reach 1 px further along the line, so an end drawn on the edge reaches it', () => {
    const { ctx, tool } = setup();
    // Alt: no snapping. From the left edge's middle (100, 250) to the right edge's (200, 250), drawn exactly on them.
    tool.pointerDown({ x: 100, y: 250, altKey: true });
    tool.pointerMove({ x: 200, y: 250, altKey: true });
    const guides = ctx.lastGuides!;
    expect(guides.line).toEqual({ from: { x: 100, y: 250 }, to: { x: 200, y: 250 } });
    // The line shown is what was drawn; the split reaches 1 px (0.01 of the sheet here) past both ends.
    expect(guides.operation).toMatchObject({ kind: 'splitOrthographic', pointA: [-0.01, 0.5, 10], pointB: [1.01, 0.5, 10] });
    // A snapped end is used exactly as snapped.
    tool.keyUp({ key: 'Alt' });
    expect(ctx.lastGuides!.cursor.guide.kind).not.toBe('free');
    expect(ctx.lastGuides!.operation).toMatchObject({ pointB: [1, 0.5, 10] });
  });

  it('does not snap while the modifier is held, and re-snaps when it is pressed or let go without moving', () => {
    const { ctx, tool } = setup();
    tool.pointerDown({ x: 103, y: 297, altKey: true });
    expect(ctx.lastGuides!.start!.point).toEqual({ x: 103, y: 297 });
    tool.pointerMove({ x: 196, y: 203, altKey: true });
    expect(ctx.lastGuides!.line!.to).toEqual({ x: 196, y: 203 });
    tool.keyUp({ key: 'Alt' });
    expect(ctx.lastGuides!.line!.to).toEqual({ x: 200, y: 200 });
    tool.keyDown({ key: 'Alt', altKey: true });
    expect(ctx.lastGuides!.line!.to).toEqual({ x: 196, y: 203 });
  });

  it('builds a perspective split from the eye and the rays through both ends', async () => {
    const { ctx, tool } = setup();
    ctx.isPerspective = true;
    ctx.rayFn = (s) => ({ origin: [0.5, 0.5, 3], direction: [(s.x - 150) / 100, (250 - s.y) / 100, -3] });
    tool.pointerDown({ x: 100, y: 300 });
    tool.pointerMove({ x: 200, y: 200 });
    tool.pointerUp({ x: 200, y: 200 });
    await tool.whenIdle();
    expect(ctx.calls[0]!.args[0]).toEqual({ kind: 'splitPerspective', eye: [0.5, 0.5, 3], rayA: [-0.5, -0.5, -3], rayB: [0.5, 0.5, -3] });
  });

  it('follows only the primary button of the captured pointer', async () => {
    const { ctx, tool } = setup();
    expect(tool.pointerDown({ x: 100, y: 300, button: 2 })).toBe(false);
    expect(tool.pointerDown({ x: 100, y: 300, isPrimary: false, pointerId: 5 })).toBe(false);
    expect(tool.state).toBe('crease.idle');
    expect(tool.pointerDown({ x: 100, y: 300, pointerId: 7 })).toBe(true);
    expect(tool.capturedPointer).toBe(7);
    expect(tool.pointerDown({ x: 10, y: 10, pointerId: 8 })).toBe(false);
    tool.pointerMove({ x: 200, y: 200, pointerId: 7 });
    tool.pointerMove({ x: 10, y: 10, pointerId: 8 }); // another finger: ignored
    expect(ctx.lastGuides!.line!.to).toEqual({ x: 200, y: 200 });
    tool.pointerUp({ x: 10, y: 10, pointerId: 8 });
    tool.pointerUp({ x: 200, y: 200, pointerId: 7, button: 2 });
    expect(tool.state).toBe('crease.drawing');
    tool.pointerUp({ x: 200, y: 200, pointerId: 7 });
    await tool.whenIdle();
    expect(ctx.callKinds).toEqual(['apply']);
    expect(tool.capturedPointer).toBeNull();
  });

  it('gives way to the camera when a second finger lands during a touch gesture', async () => {
    const { ctx, tool } = setup();
    tool.pointerDown({ x: 100, y: 300, pointerId: 11, pointerType: 'touch' });
    tool.pointerMove({ x: 200, y: 200, pointerId: 11, pointerType: 'touch' });
    expect(tool.pointerDown({ x: 250, y: 250, pointerId: 12, pointerType: 'touch', isPrimary: false })).toBe(false);
    expect(tool.state).toBe('crease.idle');
    tool.pointerUp({ x: 200, y: 200, pointerId: 11, pointerType: 'touch' });
    await tool.whenIdle();
    expect(ctx.calls).toEqual([]);
  });

  it('cancels the gesture when the browser cancels the pointer', async () => {
    const { ctx, tool } = setup();
    tool.pointerDown({ x: 100, y: 300, pointerId: 3 });
    tool.pointerMove({ x: 200, y: 200, pointerId: 3 });
    tool.pointerCancel({ pointerId: 4 });
    expect(tool.state).toBe('crease.drawing');
    tool.pointerCancel({ pointerId: 3 });
    expect(tool.state).toBe('crease.idle');
    tool.pointerUp({ x: 200, y: 200, pointerId: 3 });
    await tool.whenIdle();
    expect(ctx.calls).toEqual([]);
  });

  it('shows the snap under a hovering mouse before the press, but not for touch', () => {
    const { ctx, tool } = setup();
    tool.pointerMove({ x: 198, y: 301 });
    expect(ctx.lastGuides).toMatchObject({ line: null, cursor: { guide: { kind: 'vertex', vertex: 1 } } });
    const count = ctx.guides.length;
    tool.pointerMove({ x: 198, y: 301, pointerType: 'touch' });
    expect(ctx.guides).toHaveLength(count);
  });

  it('ignores presses while the split is being applied, and Escape cannot undo it', async () => {
    const { ctx, tool } = setup();
    ctx.holdKinds.add('apply');
    tool.pointerDown({ x: 100, y: 300 });
    tool.pointerMove({ x: 200, y: 200 });
    tool.pointerUp({ x: 200, y: 200 });
    expect(tool.state).toBe('crease.applying');
    expect(tool.pointerDown({ x: 100, y: 300 })).toBe(false);
    tool.keyDown({ key: 'Escape' });
    expect(tool.state).toBe('crease.applying');
    ctx.release('apply');
    await flush();
    expect(tool.state).toBe('crease.idle');
    expect(ctx.commits).toHaveLength(1);
  });

  it('reports a failed split and returns to idle', async () => {
    const { ctx, tool } = setup();
    ctx.failKinds.add('apply');
    tool.pointerDown({ x: 100, y: 300 });
    tool.pointerMove({ x: 200, y: 200 });
    tool.pointerUp({ x: 200, y: 200 });
    await tool.whenIdle();
    await flush();
    expect(tool.state).toBe('crease.idle');
    expect(ctx.errors).toHaveLength(1);
    expect(ctx.commits).toEqual([]);
  });
});
