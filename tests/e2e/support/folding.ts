// Folding with the real mouse, as a person does: positions come from
// window.tsuru (screenOf: where a point of the sheet is seen now), a fold is
// a straight drag from the point pressed to where it must land, and every
// step waits for the paper to settle.

import { expect, type Page } from '@playwright/test';
import { convexHullArea } from '../../unit/support/hull';
import type { FoldFile } from '../../../web/fold-export';

type Point2 = readonly [number, number];

export async function settle(page: Page): Promise<void> {
  await page.evaluate(() => window.tsuru.ready());
}

export async function screenOf(page: Page, point: Point2): Promise<[number, number]> {
  const at = await page.evaluate((p) => window.tsuru.screenOf(p), point as [number, number]);
  expect(at, `crease-pattern point ${point.join(', ')} is on screen`).not.toBeNull();
  return at!;
}

/**
 * Drags a fold line with the Crease tool from near one sheet point to near
 * another: each end is put `miss` CSS pixels off the point, so that snapping
 * has to bring it back.
 */
export async function drawLine(page: Page, from: Point2, to: Point2, miss: [number, number] = [4, -3]): Promise<void> {
  const a = await screenOf(page, from);
  const b = await screenOf(page, to);
  await page.mouse.move(a[0] + miss[0], a[1] + miss[1]);
  await page.mouse.down();
  await page.mouse.move((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, { steps: 4 });
  await page.mouse.move(b[0] - miss[1], b[1] + miss[0], { steps: 4 });
  await page.mouse.up();
  await settle(page);
}

/**
 * Folds as a person does with the Fold tool: presses the sheet point `press`
 * (on its layer, where it is seen now) and drags in a straight line to where
 * the sheet point `onto` is seen, then lets go. Returns the angle the fold
 * snapped to just before the release (±180 for a flat fold), or null.
 */
export async function foldOnto(page: Page, press: Point2, onto: Point2, options: { shift?: boolean } = {}): Promise<number | null> {
  const a = await screenOf(page, press);
  const b = await screenOf(page, onto);
  await page.mouse.move(a[0], a[1]);
  if (options.shift) await page.keyboard.down('Shift');
  await page.mouse.down();
  await page.mouse.move(b[0], b[1], { steps: 12 });
  // Turning (a fold), or previewing a compound fold.
  await expect.poll(() => page.evaluate(() => window.tsuru.tool().state), { timeout: 20_000 }).toMatch(/^fold\.(rotating|compounding)$/);
  const snapped = await page.evaluate(() => window.tsuru.tool().disc?.snappedTo ?? null);
  await page.mouse.up();
  if (options.shift) await page.keyboard.up('Shift');
  await settle(page);
  return snapped;
}

/**
 * Folds part way, as a person lifts a flap until the disc reads the angle:
 * presses the sheet point `press` and drags it a pixel at a time in a
 * straight line towards where the sheet point `towards` is seen (best: the
 * foot of the press on the fold line, so that the drag chooses that line);
 * if the disc does not read `degrees` on the way, the pointer goes on from
 * there across the drag, to and fro, as a hand feels for the angle. The
 * angle snaps within a few degrees of it. Shift folds behind. Returns the
 * disc's label at the release.
 */
export async function foldUntil(page: Page, press: Point2, towards: Point2, degrees: number, options: { shift?: boolean } = {}): Promise<string> {
  const a = await screenOf(page, press);
  const b = await screenOf(page, towards);
  const length = Math.hypot(b[0] - a[0], b[1] - a[1]);
  const along = [(b[0] - a[0]) / length, (b[1] - a[1]) / length] as const;
  const label = new RegExp(`^(Valley|Mountain) ${degrees}°$`);
  // The disc's label, once the drag has chosen the line and the rotation has begun.
  const reading = () => page.evaluate(() => (window.tsuru.tool().state === 'fold.rotating' ? (window.tsuru.tool().disc?.label ?? '') : ''));
  const path: [number, number][] = [];
  for (let px = 1; px <= length; px++) path.push([a[0] + px * along[0], a[1] + px * along[1]]);
  for (let k = 1; k <= 60; k++) {
    const across = (k % 2 === 1 ? 1 : -1) * Math.ceil(k / 2);
    path.push([b[0] - across * along[1], b[1] + across * along[0]]);
  }
  await page.mouse.move(a[0], a[1]);
  if (options.shift) await page.keyboard.down('Shift');
  await page.mouse.down();
  let read = '';
  for (const [x, y] of path) {
    await page.mouse.move(x, y);
    read = await reading();
    if (label.test(read)) break;
  }
  expect(read, `the disc reads ${degrees}°`).toMatch(label);
  await page.mouse.up();
  if (options.shift) await page.keyboard.up('Shift');
  await settle(page);
  return read;
}

/** The foot of sheet point `p` on the line through sheet points `a` and `b`. */
export function footOn(p: Point2, a: Point2, b: Point2): [number, number] {
  const [dx, dy] = [b[0] - a[0], b[1] - a[1]];
  const t = ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy);
  return [a[0] + t * dx, a[1] + t * dy];
}

/** The sheet point `p` mirrored across the line through sheet points `a` and `b`: where a flat fold along that line puts it. */
export function mirrored(p: Point2, a: Point2, b: Point2): [number, number] {
  const foot = footOn(p, a, b);
  return [2 * foot[0] - p[0], 2 * foot[1] - p[1]];
}

/** Where the vertex at a crease-pattern point lies now: its coordinates in the exported folded form. */
export async function whereIs(page: Page, point: Point2): Promise<[number, number, number]> {
  const file = await page.evaluate(() => window.tsuru.exportFold());
  const v = file.vertices_coords!.findIndex((c) => Math.hypot(c[0]! - point[0], c[1]! - point[1]) < 1e-9);
  expect(v, `a vertex at ${point.join(', ')}`).toBeGreaterThanOrEqual(0);
  return foldedCoords(file)[v] as [number, number, number];
}

/** The folded form's vertex coordinates (3D): frame 1 of the export; its faces are frame 0's. */
export function foldedCoords(file: FoldFile): number[][] {
  const folded = file.file_frames[0]!;
  expect(folded.frame_classes).toEqual(['foldedForm']);
  return folded.vertices_coords!;
}

/** Every vertex of the folded form within `tolerance` of one plane (the best of the faces' planes). */
export function isFlat(file: FoldFile, tolerance: number): boolean {
  const coords = foldedCoords(file);
  const face = file.faces_vertices![0]!;
  const [a, b, c] = [coords[face[0]!]!, coords[face[1]!]!, coords[face[2]!]!];
  const u = [b[0]! - a[0]!, b[1]! - a[1]!, b[2]! - a[2]!];
  const v = [c[0]! - a[0]!, c[1]! - a[1]!, c[2]! - a[2]!];
  const n = [u[1]! * v[2]! - u[2]! * v[1]!, u[2]! * v[0]! - u[0]! * v[2]!, u[0]! * v[1]! - u[1]! * v[0]!];
  const length = Math.hypot(n[0]!, n[1]!, n[2]!);
  return coords.every((p) => Math.abs(n.reduce((sum, nk, k) => sum + (nk / length) * (p[k]! - a[k]!), 0)) <= tolerance);
}

/**
 * The area the flat model covers: the convex hull of its vertices in the xy
 * plane. (Every footprint in these scenarios is convex: a square, triangles.)
 */
export function footprintArea(file: FoldFile): number {
  return convexHullArea(foldedCoords(file).map((p) => [p[0]!, p[1]!] as const));
}

/** How many faces of the folded form cover the xy point (the model lying flat in the xy plane). */
export function layersAt(file: FoldFile, [x, y]: Point2): number {
  const coords = foldedCoords(file);
  return file.faces_vertices!.filter((face) => {
    let inside = false;
    for (let i = 0, j = face.length - 1; i < face.length; j = i++) {
      const [a, b] = [coords[face[i]!]!, coords[face[j]!]!];
      if (a[1]! > y !== b[1]! > y && x < ((b[0]! - a[0]!) * (y - a[1]!)) / (b[1]! - a[1]!) + a[0]!) inside = !inside;
    }
    return inside;
  }).length;
}

/**
 * The affine map of the plane that sends three points `from` (x, y) to three
 * points `to`: how the table (z = 0) is seen from above, fitted to three of
 * its points and where they are on screen.
 */
export function affineFit(from: readonly (readonly number[])[], to: readonly (readonly number[])[]): (point: readonly number[]) => [number, number] {
  const [a, b, c] = from as [readonly number[], readonly number[], readonly number[]];
  const [p, q, r] = to as [readonly number[], readonly number[], readonly number[]];
  const [ux, uy, vx, vy] = [b[0]! - a[0]!, b[1]! - a[1]!, c[0]! - a[0]!, c[1]! - a[1]!];
  const det = ux * vy - uy * vx;
  expect(Math.abs(det), 'three points not on one line').toBeGreaterThan(1e-3);
  return (point) => {
    // point = a + s (b − a) + t (c − a), then s and t mapped across.
    const [dx, dy] = [point[0]! - a[0]!, point[1]! - a[1]!];
    const s = (dx * vy - dy * vx) / det;
    const t = (ux * dy - uy * dx) / det;
    return [p[0]! + s * (q[0]! - p[0]!) + t * (r[0]! - p[0]!), p[1]! + s * (q[1]! - p[1]!) + t * (r[1]! - p[1]!)];
  };
}
