// The FOLD export's faceOrders agree with its creases' senses at every flat
// state of every gallery model: two faces hinged on a folded crease lie
// front to front for a valley (each on the other's front side, s = +1) and
// back to back for a mountain (s = −1), and every such pair is listed. This
// is the check the FOLD format's layer solvers make first (a "taco" whose
// order contradicts its crease), run on each step's state as the page's
// export writes it. And Rabbit Ear's layer solver, given the same exported
// state (folded coordinates, faces, creases and their senses), accepts the
// order: every order it finds forced is Tsuru's, and each of its
// independent choices has a solution Tsuru's order agrees with.

import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { describe, expect, it } from 'vitest';
import { toFold } from '../../web/fold-export';
import { galleryModels, parseGallerySequence } from '../../web/sequence/gallery';
import { readFoldModel } from '../../web/solver/model-buffers';
import { replayed } from './support/real-wasm';

interface LayerSolution {
  /**
   * Orders forced: "f g" → +1 when f lies above g, −1 below, in the folded
   * form's own up (Rabbit Ear 0.9's convention; FOLD's faceOrders count
   * along g's normal instead, which a face turned over reverses).
   */
  root: Record<string, number>;
  /** Each independent part's solutions. */
  branches: Record<string, number>[][];
}
const ear = createRequire(import.meta.url)('rabbit-ear') as {
  graph: { populate<G extends object>(graph: G): G };
  layer: { solver(graph: object, epsilon?: number): LayerSolution | undefined };
};

interface Hinged {
  faces: [number, number];
  assignment: 'M' | 'V';
}

/** Every crease folded flat (M or V, folded to ±180°: not a precrease lying open) with the two faces on either side of it. */
function hingedPairs(edges: number[][], assignments: string[], angles: number[], faces: number[][]): Hinged[] {
  const sides = new Map<string, number[]>();
  faces.forEach((loop, f) =>
    loop.forEach((u, k) => {
      const v = loop[(k + 1) % loop.length]!;
      const key = `${Math.min(u, v)},${Math.max(u, v)}`;
      sides.set(key, [...(sides.get(key) ?? []), f]);
    }),
  );
  return edges.flatMap(([u, v], e): Hinged[] => {
    const assignment = assignments[e];
    const pair = sides.get(`${Math.min(u!, v!)},${Math.max(u!, v!)}`);
    const folded = Math.abs(Math.abs(angles[e]!) - 180) < 1e-3;
    return (assignment === 'M' || assignment === 'V') && folded && pair?.length === 2 ? [{ faces: [pair[0]!, pair[1]!], assignment }] : [];
  });
}

/** Hinged pairs each model's flat states hold at least, summed (a check that found none would be empty). */
const minimumChecked: Record<string, number> = { crane: 100 };

describe('faceOrders against the creases', () => {
  for (const name of galleryModels) {
    it(`${name}: no hinged pair in an order its crease contradicts, and Rabbit Ear accepts the order, at every flat state`, { timeout: 120_000 }, () => {
      const json: unknown = JSON.parse(readFileSync(new URL(`../../public/gallery/${name}.json`, import.meta.url), 'utf8'));
      const ops = parseGallerySequence(json).steps.map((s) => s.operation);
      let [flatStates, checked, reSolved] = [0, 0, 0];
      for (let k = 1; k <= ops.length; k++) {
        const paper = replayed(ops.slice(0, k));
        const file = toFold(readFoldModel(paper));
        paper.free();
        const coords = file.file_frames[0]!.vertices_coords!;
        const z = coords.map((p) => p[2]!);
        if (Math.max(...z) - Math.min(...z) > 1e-6) continue; // a 3D state: its faces are not all stacked
        flatStates++;
        const orders = new Map((file.file_frames[0]!.faceOrders ?? []).map(([f, g, s]) => [`${f},${g}`, s]));
        const hinged = hingedPairs(file.edges_vertices!, file.edges_assignment!, file.edges_foldAngle!, file.faces_vertices!);
        const wrong = hinged.filter(({ faces: [f, g], assignment }) => {
          const want = assignment === 'V' ? 1 : -1;
          const listed = [orders.get(`${f},${g}`), orders.get(`${g},${f}`)].filter((s) => s !== undefined);
          return listed.length === 0 || listed.some((s) => s !== want);
        });
        checked += hinged.length;
        // Rabbit Ear's solver on the exported state, its points read to 1e-4 of the sheet: the crane's
        // reverse-folded head lies as reflections across many spring-settled layers put it, its layers'
        // points some 1e-5 apart (read to 1e-5, Rabbit Ear finds no order there; Tsuru's solver merges them).
        const graph = ear.graph.populate({
          vertices_coords: coords.map((p) => [p[0]!, p[1]!]),
          faces_vertices: file.faces_vertices!.map((loop) => [...loop]),
          edges_vertices: file.edges_vertices!.map((pair) => [...pair]),
          edges_assignment: [...file.edges_assignment!],
          edges_foldAngle: [...file.edges_foldAngle!],
        });
        const solved = ear.layer.solver(graph, 1e-4);
        expect(solved, `step ${k}: Rabbit Ear finds an order`).toBeDefined();
        // Tsuru's orders in Rabbit Ear's convention: along g's normal, times which way up g lies.
        const up = file.faces_vertices!.map((loop) => Math.sign(loop.reduce((sum, v, i) => {
          const [p, q] = [coords[v]!, coords[loop[(i + 1) % loop.length]!]!];
          return sum + p[0]! * q[1]! - q[0]! * p[1]!;
        }, 0)));
        const tsuru = (key: string) => {
          const [f, g] = key.split(' ').map(Number) as [number, number];
          const s = orders.get(`${f},${g}`) ?? (orders.has(`${g},${f}`) ? -orders.get(`${g},${f}`)! * up[f]! * up[g]! : undefined);
          return s === undefined ? undefined : s * up[g]!;
        };
        const agrees = (solution: Record<string, number>) => Object.entries(solution).every(([key, s]) => tsuru(key) === s);
        expect(agrees(solved!.root), `step ${k}: Rabbit Ear's forced orders are Tsuru's`).toBe(true);
        for (const branch of solved!.branches) expect(branch.some(agrees), `step ${k}: a choice of Rabbit Ear's that Tsuru's order makes`).toBe(true);
        reSolved++;
        expect(wrong, `step ${k} (${ops[k - 1]!.kind}): ${wrong.length} of ${hinged.length} hinged pairs`).toEqual([]);
      }
      expect(flatStates).toBeGreaterThan(0);
      expect(reSolved).toBe(flatStates);
      // Folded creases were there to check (edges_foldAngle in degrees): a model's last flat state has some.
      expect(checked, `${flatStates} flat states`).toBeGreaterThan(minimumChecked[name] ?? 1);
    });
  }
});
