// The operation log's entries as TypeScript sees them: what a committed
// gesture did to the paper, as data that refers to the paper only by
// crease-pattern geometry (points and segments on the unfolded sheet), never
// by the solver's internal handles, and on a fixed grid so that it encodes
// compactly and replays exactly.
//
// The solver records, applies and replays them (solver-rs/core/src/
// recording.rs, operation.rs: the same type as a Rust enum on grid
// integers); they cross into it as bytes in the share link's binary format
// (./share-link.ts `encodeLog`, `operationOf`), so this file holds only the
// type, its grid and what the page builds itself (a crease pattern opened
// from a file).

import type { CompoundFoldKind } from '../solver/paper';

/** Crease-pattern coordinates are kept on a grid of 2⁻²⁰ of the sheet's side. */
export const GRID = 2 ** 20;
/** Fold angles are kept in hundredths of a degree. */
export const ANGLE_STEPS_PER_DEGREE = 100;
/** Squash factors are kept in thousandths. */
export const FACTOR_STEPS = 1000;

export type Point2 = readonly [number, number];
export type Point3 = readonly [number, number, number];

export type RecordedOperation =
  | {
      kind: 'creasePattern';
      /**
       * x0, y0, x1, y1 per crease of a pattern laid on a fresh sheet (a file
       * from another tool), on the grid; only ever the first step of a log.
       */
      segments: readonly number[];
    }
  | {
      kind: 'crease';
      /** x0, y0, x1, y1 per face the fold line cut, in crease-pattern coordinates on the grid. */
      segments: readonly number[];
    }
  | {
      kind: 'fold';
      /** A crease-pattern point inside the face that was turned. */
      face: Point2;
      /** A crease-pattern point on the crease it turned about. */
      axis: Point2;
      /**
       * The angle in hundredths of a degree, right-handed about the crease as
       * it runs in the face's counter-clockwise loop: positive turns the face
       * towards its front side (a valley fold seen from the front).
       */
      angle: number;
    }
  | {
      kind: 'squash';
      /** The view direction, on the grid (need not be unit length). */
      direction: Point3;
      /** A point on the plane the paper is squashed towards, on the grid. */
      point: Point3;
      /** Thousandths of the distance to the plane each vertex moves (1000 = flat). */
      factor: number;
    }
  | {
      /**
       * A collapse: several creases driven to their fold angles together
       * (a waterbomb or square base, a petal fold, a reverse fold), the
       * face at `face` staying where it is and every crease not named
       * keeping its angle.
       */
      kind: 'collapse';
      /** A crease-pattern point inside the face that stays still. */
      face: Point2;
      /**
       * x0, y0, x1, y1 per crease-pattern segment on the grid: every crease
       * lying on segment k is driven to angles[k].
       */
      segments: readonly number[];
      /** Hundredths of a degree per segment, positive valley (as `fold`). */
      angles: readonly number[];
    }
  | {
      /**
       * A flap turned about a line of creases, as a hand folds it: the flap
       * of the pressed face, and the layers `layers` takes along.
       */
      kind: 'hingeFold';
      /** A crease-pattern point inside the pressed face. */
      face: Point2;
      /** A crease-pattern point on a crease of the line (in any layer). */
      axis: Point2;
      /**
       * Hundredths of a degree as the viewer sees it: positive towards the
       * viewer (a valley fold), negative behind (a mountain fold).
       */
      angle: number;
      /** Which layers turned. */
      layers: FoldLayers;
    }
  | {
      /** The model turned over, as diagrams do (half a turn about the vertical). */
      kind: 'turnOver';
    }
  | {
      /**
       * A fold line made as paper is precreased (folded and unfolded): the
       * segments as a `crease`'s, each crease keeping the sense as the viewer
       * saw it.
       */
      kind: 'precrease';
      segments: readonly number[];
      sense: 'valley' | 'mountain';
    }
  | {
      /**
       * A reverse fold: the tip of the pressed face's flap beyond a line of
       * creases mirrored across it, in between the flap's layers (inside) or
       * round them (outside), its spine turning over.
       */
      kind: 'reverseFold';
      /** A crease-pattern point inside the pressed face. */
      face: Point2;
      /** A crease-pattern point on a crease of the line. */
      axis: Point2;
      side: 'inside' | 'outside';
    }
  | {
      /**
       * A compound fold by hand: the pressed face turned over a crease,
       * flat, the paper round it folding and unfolding as little as it must
       * (solver-rs/core/src/compound_folds.rs); `fold` is what the person
       * chose it as, the name of the step.
       */
      kind: 'compoundFold';
      fold: CompoundFoldKind;
      /** A crease-pattern point inside the pressed face. */
      face: Point2;
      /** A crease-pattern point on the crease it turns over. */
      axis: Point2;
    };

/** The compound folds planned as the least motion, in the order of their share-link codes (0: petal, 1: open sink, 2: squash, 3: rabbit ear). */
export const compoundFoldKinds = ['petal', 'openSink', 'squash', 'rabbitEar'] as const satisfies readonly CompoundFoldKind[];

/**
 * Which layers a hand fold turns: `lifted`, the pressed flap and the layers
 * on its way (above it, folding towards the viewer); `flap`, the pressed flap
 * alone; `all`, every layer on its side of the line.
 */
export type FoldLayers = 'lifted' | 'flap' | 'all';

/** The codes the log keeps for `FoldLayers` (solver-rs/core/src/hinges.rs `Layers`). */
export const foldLayersCodes: readonly FoldLayers[] = ['lifted', 'flap', 'all'];

export const onGrid = (x: number): number => Math.round(x * GRID) / GRID;

/** A crease pattern from a file, as the first step of a log: its segments on the grid. */
export function recordCreasePattern(segments: ArrayLike<number>): RecordedOperation {
  return { kind: 'creasePattern', segments: Array.from(segments, onGrid) };
}
