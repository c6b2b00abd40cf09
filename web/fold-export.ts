// The paper as FOLD 1.2 (Demaine, Ku, Lang), the interchange format that
// Origami Simulator, Rabbit Ear, ORIPA and Flat-Folder read
// (https://github.com/edemaine/fold/blob/main/doc/spec.md).
//
// - Frame 0 (the top level) is the final crease pattern: 2D coordinates,
//   every edge with its assignment (B, M, V, F) and fold angle, faces
//   counter-clockwise. Tools that read only the top level get what they
//   expect from a .fold file: a crease pattern.
// - Frame 1 is the folded form as it is now: it inherits the topology from
//   frame 0 and overrides the coordinates with 3D ones, plus `faceOrders`.
// - Frames 2 … n+1 are the n steps of the operation log, each the folded
//   state after that step. A step changes the topology (a crease splits
//   faces), so each carries its own vertices, edges and faces
//   (`frame_inherit: false`), and a title naming the step ("Crease",
//   "Valley fold", "Mountain fold", "Squash").
// - The operation log rides along under `tsuru:ops`: Tsuru opens the file
//   as that sequence (older files used `tsuru:operations`).

import { OPS_KEY } from './sequence/fold-import';
import { stepName } from './sequence/step-names';
import type { RecordedOperation } from './sequence/recorded-operation';
import { DrawnKind, drawnKind, EdgeKind, type FoldModel, type ModelBuffers } from './solver/protocol';
import { faceLoops } from './render/paper-geometry';

export type FoldAssignment = 'B' | 'M' | 'V' | 'F' | 'U';

export interface FoldFrame {
  frame_title?: string;
  frame_classes?: string[];
  frame_attributes?: string[];
  frame_unit?: string;
  frame_parent?: number;
  frame_inherit?: boolean;
  vertices_coords?: number[][];
  edges_vertices?: [number, number][];
  edges_assignment?: FoldAssignment[];
  edges_foldAngle?: number[];
  faces_vertices?: number[][];
  /** [f, g, s]: s = +1, f lies above g on the side g's normal points to; −1 below. */
  faceOrders?: [number, number, number][];
  /** Per face: the solver's stacking offset along the face's front normal (see ModelBuffers.faceLayers). */
  'tsuru:faceLayers'?: number[];
}

export interface FoldFile extends FoldFrame {
  file_spec: number;
  file_creator: string;
  file_title?: string;
  file_classes: string[];
  file_frames: FoldFrame[];
  'tsuru:ops': RecordedOperation[];
}

/** One entry of the operation log with the state right after it. */
export interface FoldStep {
  operation: RecordedOperation;
  model: FoldModel;
}


/** FOLD's assignment of each drawn kind: an unfolded precrease keeps its sense (at fold angle 0). */
const assignmentOfKind: Record<DrawnKind, FoldAssignment> = {
  [DrawnKind.boundary]: 'B',
  [DrawnKind.flat]: 'F',
  [DrawnKind.mountain]: 'M',
  [DrawnKind.valley]: 'V',
  [DrawnKind.valleyPrecrease]: 'V',
  [DrawnKind.mountainPrecrease]: 'M',
};

/** Rounds away float32 noise (0.30000001192 → 0.3) so files diff and read cleanly. */
function tidy(value: number): number {
  return Number(value.toPrecision(7));
}

function triples(values: Int32Array): [number, number, number][] {
  const out: [number, number, number][] = [];
  for (let i = 0; i + 2 < values.length; i += 3) out.push([values[i]!, values[i + 1]!, values[i + 2]!]);
  return out;
}

function creasePatternCoords(model: ModelBuffers): number[][] {
  const out: number[][] = [];
  const cp = model.creasePatternPositions;
  for (let v = 0; v < cp.length / 2; v++) out.push([tidy(cp[v * 2]!), tidy(cp[v * 2 + 1]!)]);
  return out;
}

function foldedCoords(model: ModelBuffers): number[][] {
  const out: number[][] = [];
  const p = model.positions;
  for (let v = 0; v < p.length / 3; v++) out.push([tidy(p[v * 3]!), tidy(p[v * 3 + 1]!), tidy(p[v * 3 + 2]!)]);
  return out;
}

/** Vertices, edges (with assignment and angle) and faces: what every frame of its own carries. */
function topology(model: ModelBuffers): Required<Pick<FoldFrame, 'edges_vertices' | 'edges_assignment' | 'edges_foldAngle' | 'faces_vertices'>> {
  const edgesVertices: [number, number][] = [];
  const assignments: FoldAssignment[] = [];
  const angles: number[] = [];
  for (let e = 0; e < model.edges.length / 3; e++) {
    edgesVertices.push([model.edges[e * 3]!, model.edges[e * 3 + 1]!]);
    const assignment = assignmentOfKind[drawnKind(model, e)] ?? 'U';
    assignments.push(assignment);
    // FOLD: positive valley, negative mountain, 0 for flat and boundary, always written.
    angles.push(assignment === 'M' || assignment === 'V' ? tidy(model.foldAngles[e] ?? 0) : 0);
  }
  return {
    edges_vertices: edgesVertices,
    edges_assignment: assignments,
    edges_foldAngle: angles,
    faces_vertices: faceLoops(model.faceVertices).map((loop) => Array.from(loop)),
  };
}

/** The kind of the crease whose crease-pattern segment passes through `point`, or null. */
function creaseKindAt(model: ModelBuffers, point: readonly [number, number]): EdgeKind | null {
  const cp = model.creasePatternPositions;
  for (let e = 0; e < model.edges.length / 3; e++) {
    const kind = model.edges[e * 3 + 2]! as EdgeKind;
    if (kind === EdgeKind.boundary) continue;
    const [a, b] = [model.edges[e * 3]!, model.edges[e * 3 + 1]!];
    const [ax, ay, bx, by] = [cp[a * 2]!, cp[a * 2 + 1]!, cp[b * 2]!, cp[b * 2 + 1]!];
    const [dx, dy] = [bx - ax, by - ay];
    const lengthSquared = dx * dx + dy * dy;
    if (lengthSquared === 0) continue;
    const t = ((point[0] - ax) * dx + (point[1] - ay) * dy) / lengthSquared;
    if (t < 0 || t > 1) continue;
    const [px, py] = [ax + t * dx - point[0], ay + t * dy - point[1]];
    if (px * px + py * py < 1e-10) return kind;
  }
  return null;
}

/**
 * What a step is called in diagrams. A fold is named after what its crease
 * became (valley or mountain, seen from the paper's front), so that turning
 * a face back flat reads "Unfold".
 */
export function stepTitle(operation: RecordedOperation, after: ModelBuffers | null = null): string {
  switch (operation.kind) {
    case 'creasePattern':
    case 'collapse':
    case 'crease':
    case 'precrease':
    case 'squash':
    case 'turnOver':
    case 'reverseFold':
    case 'compoundFold':
      return stepName(operation);
    case 'hingeFold':
      // Named as the viewer saw it; a flap turned back flat is unfolded.
      return after && creaseKindAt(after, operation.axis) === EdgeKind.flat ? 'Unfold' : stepName(operation);
    case 'fold': {
      const kind = after ? creaseKindAt(after, operation.axis) : null;
      if (kind === EdgeKind.valley) return 'Valley fold';
      if (kind === EdgeKind.mountain) return 'Mountain fold';
      if (kind === EdgeKind.flat) return 'Unfold';
      return stepName(operation);
    }
  }
}

/**
 * The FOLD file of a model (the current state) and the steps that made it
 * (oldest first; each step's model is the state after it).
 */
export function toFold(model: FoldModel, steps: readonly FoldStep[] = [], title?: string): FoldFile {
  const stepFrames: FoldFrame[] = steps.map(({ operation, model: after }) => ({
    frame_title: stepTitle(operation, after),
    frame_classes: ['foldedForm'],
    frame_attributes: ['3D'],
    frame_unit: 'unit',
    frame_inherit: false,
    vertices_coords: foldedCoords(after),
    ...topology(after),
    faceOrders: triples(after.faceOrders),
  }));
  return {
    file_spec: 1.2,
    file_creator: 'Tsuru',
    ...(title ? { file_title: title } : {}),
    file_classes: steps.length > 0 ? ['singleModel', 'diagrams'] : ['singleModel'],
    frame_title: 'Crease pattern',
    frame_classes: ['creasePattern'],
    frame_attributes: ['2D'],
    frame_unit: 'unit',
    vertices_coords: creasePatternCoords(model),
    ...topology(model),
    file_frames: [
      {
        frame_title: 'Folded form',
        frame_classes: ['foldedForm'],
        frame_attributes: ['3D'],
        frame_parent: 0,
        frame_inherit: true,
        vertices_coords: foldedCoords(model),
        faceOrders: triples(model.faceOrders),
        'tsuru:faceLayers': Array.from(model.faceLayers),
      },
      ...stepFrames,
    ],
    [OPS_KEY]: steps.map(({ operation }) => structuredClone(operation)),
  };
}
