// FOLD export of a fold made by hand: frame 0 is the final crease pattern
// (what the folds made: a valley at +180°, counter-clockwise faces), then the
// folded form, then one frame per step of the log; the reference `fold`
// library reads it all. File → Save FOLD downloads the same file.

import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import { expect, test } from '@playwright/test';
import type { FoldFile } from '../../../web/fold-export';
import { openTsuru } from '../support/app';
import { drawLine, foldOnto, settle } from '../support/folding';

const require = createRequire(import.meta.url);
// The FOLD authors' own library (CommonJS).
const fold = require('fold') as {
  filter: {
    numVertices(f: object): number;
    numEdges(f: object): number;
    numFaces(f: object): number;
    boundaryEdges(f: object): number[];
    valleyEdges(f: object): number[];
    mountainEdges(f: object): number[];
    flatEdges(f: object): number[];
  };
  convert: { faces_vertices_to_edges(f: object): { edges_vertices: number[][]; edges_assignment: (string | null)[] } };
};
const edgeSet = (edges: number[][]) => new Set(edges.map(([a, b]) => `${Math.min(a!, b!)}-${Math.max(a!, b!)}`));

test.describe.configure({ timeout: 120_000 });

test('a fresh sheet exports as one boundary square the fold library reads, with no steps', async ({ page }) => {
  await openTsuru(page);
  const [file, state] = await page.evaluate(async () => [await window.tsuru.exportFold(), window.tsuru.state()] as const);
  expect(file.file_spec).toBe(1.2);
  expect(file.frame_classes).toEqual(['creasePattern']);
  expect(fold.filter.numVertices(file)).toBe(state.vertices);
  expect(fold.filter.numFaces(file)).toBe(state.faces);
  expect(fold.filter.boundaryEdges(file).length).toBe(fold.filter.numEdges(file));
  const derived = fold.convert.faces_vertices_to_edges({ faces_vertices: file.faces_vertices!.map((f) => [...f]) });
  expect(edgeSet(derived.edges_vertices)).toEqual(edgeSet(file.edges_vertices!));
  const xs = file.vertices_coords!.map((v) => v[0]!);
  expect([Math.min(...xs), Math.max(...xs)]).toEqual([0, 1]);
  expect(file.file_frames).toHaveLength(1);
  expect(file['tsuru:ops']).toEqual([]);
});

test('crease, valley fold and squash by hand: the crease pattern, the folded form and a frame per step', async ({ page }) => {
  const log = await openTsuru(page);
  await drawLine(page, [0.5, 0], [0.5, 1]);
  expect(Math.abs((await foldOnto(page, [0.85, 0.5], [0.15, 0.5]))!)).toBe(180);
  await page.keyboard.press('s');
  await settle(page);

  const [file, state, ops] = await page.evaluate(
    async () => [await window.tsuru.exportFold(), window.tsuru.state(), window.tsuru.ops()] as const,
  );
  expect(state.operations).toBe(3);

  // Frame 0: the crease pattern, 2D, what the folds made.
  expect(file.frame_classes).toEqual(['creasePattern']);
  expect(fold.filter.numFaces(file)).toBe(state.faces);
  expect(fold.filter.numVertices(file)).toBe(state.vertices);
  for (const v of file.vertices_coords!) expect(v).toHaveLength(2);
  const valleys = fold.filter.valleyEdges(file);
  expect(valleys).toHaveLength(1);
  expect(fold.filter.mountainEdges(file)).toHaveLength(0);
  expect(fold.filter.boundaryEdges(file)).toHaveLength(fold.filter.numEdges(file) - 1);
  const [a, b] = file.edges_vertices![valleys[0]!]!;
  expect([file.vertices_coords![a]![0], file.vertices_coords![b]![0]]).toEqual([0.5, 0.5]);
  expect(file.edges_foldAngle![valleys[0]!]).toBeCloseTo(180, 0);
  for (const face of file.faces_vertices!) {
    let area = 0;
    face.forEach((v, i) => {
      const [x0, y0] = file.vertices_coords![v]!;
      const [x1, y1] = file.vertices_coords![face[(i + 1) % face.length]!]!;
      area += x0! * y1! - x1! * y0!;
    });
    expect(area).toBeGreaterThan(0);
  }

  // Frame 1: the folded form, 3D, the right half lying on the left.
  const folded = file.file_frames[0]!;
  expect(folded).toMatchObject({ frame_classes: ['foldedForm'], frame_inherit: true, frame_parent: 0 });
  expect(Math.max(...folded.vertices_coords!.map((v) => v[0]!))).toBeCloseTo(0.5, 3);
  // The two halves lie on each other: one pair, naming both faces.
  expect(folded.faceOrders).toHaveLength(1);
  expect(folded.faceOrders![0]!.slice(0, 2).sort()).toEqual([0, 1]);
  expect(Math.abs(folded.faceOrders![0]![2]!)).toBe(1);

  // One frame per step, each with its own topology.
  const steps = file.file_frames.slice(1);
  expect(steps).toHaveLength(ops.length);
  expect(steps.map((s) => s.frame_title)).toEqual(['Crease', 'Valley fold', 'Squash']);
  expect(fold.filter.flatEdges(steps[0]!)).toHaveLength(1);
  expect(fold.filter.valleyEdges(steps[1]!)).toHaveLength(1);
  for (const step of steps) {
    expect(step.frame_inherit).toBe(false);
    expect(fold.filter.numFaces(step)).toBe(2);
    const derived = fold.convert.faces_vertices_to_edges({ faces_vertices: step.faces_vertices });
    expect(edgeSet(derived.edges_vertices)).toEqual(edgeSet(step.edges_vertices!));
  }
  expect(file['tsuru:ops']).toEqual(ops);

  // File → Save FOLD downloads that same file.
  await page.locator('#file-menu summary').click();
  const downloading = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Save FOLD' }).click();
  const download = await downloading;
  expect(download.suggestedFilename()).toBe('tsuru.fold');
  const saved = JSON.parse(await readFile((await download.path())!, 'utf8')) as FoldFile;
  expect(saved).toEqual(JSON.parse(JSON.stringify(file)));
  expect(log.errors).toEqual([]);
});
