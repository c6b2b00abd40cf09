// The one message protocol between the page and the solver worker.
//
// The page sends requests, each with an id; the worker answers each with a
// response carrying the same id, or an error. On its own the worker also posts
// events: new positions while the paper relaxes, a new model after a change of
// topology, and `fatal` when the WASM module has panicked (after which the
// worker is unusable and the client respawns it from the last snapshot).
//
// Bulk data travels as flat typed arrays, transferred rather than copied; the
// strides are those of the WASM `Paper` and are written next to each field.
// Recorded operations travel as bytes, a log in the share link's binary
// format (one operation, or the whole log for a replay): web/sequence
// encodes and decodes them; the worker hands them to the solver as they are.

import { modelBuffersOf, type FoldModel, type ModelBuffers } from './model-buffers';
import type { CompoundFold, CreaseSense, Hinge, Layers } from './paper';

// ------------------------------------------------------------------ model data

export type { FoldModel, ModelBuffers, PaperPose } from './model-buffers';

/** The edge kinds of `ModelBuffers.edges`, as the solver numbers them. */
export const EdgeKind = {
  boundary: 0,
  flat: 1,
  mountain: 2,
  valley: 3,
} as const;
export type EdgeKind = (typeof EdgeKind)[keyof typeof EdgeKind];

/**
 * How a line is drawn: its `EdgeKind`, or for an unfolded crease made with a
 * sense (a precrease) that sense, seen from the paper's front.
 */
export const DrawnKind = { ...EdgeKind, valleyPrecrease: 4, mountainPrecrease: 5 } as const;
export type DrawnKind = (typeof DrawnKind)[keyof typeof DrawnKind];

/** The drawn kind of edge `e` of a model. */
export function drawnKind(model: Pick<ModelBuffers, 'edges' | 'edgeSenses'>, e: number): DrawnKind {
  const kind = model.edges[e * 3 + 2]! as EdgeKind;
  if (kind !== EdgeKind.flat) return kind;
  const sense = model.edgeSenses[e]!;
  return sense > 0 ? DrawnKind.valleyPrecrease : sense < 0 ? DrawnKind.mountainPrecrease : kind;
}

/** How far the spring relaxation has got. */
export interface RelaxStatus {
  /** The largest |length − rest length| / rest length over all springs. */
  maxSpringError: number;
  /** True once the relaxation has converged; the worker is then idle. */
  settled: boolean;
  /** Relaxation iterations run since the last operation. */
  iterations: number;
  /**
   * True when the relaxation stopped at its iteration budget without
   * converging (`settled` is then true as well: the worker is idle). A
   * replay stops at the same budget, so the state is still what a replay gives.
   */
  stuck?: boolean;
}

export type Vec3 = readonly [number, number, number];

// ------------------------------------------------------------------ operations

/**
 * A gesture, as data, in the solver's handles and the camera's geometry; the
 * solver records it as a recorded operation (crease-pattern geometry on a
 * grid: what the log, undo and share links are made of). Rotations are
 * committed whole (face, edge, final angle) even though a drag previews them
 * live with the `rotation*` requests.
 */
export type PaperOperation =
  | {
      kind: 'splitPerspective';
      /** The eye, and the directions of the two rays through the ends of the drawn line. */
      eye: Vec3;
      rayA: Vec3;
      rayB: Vec3;
      /** A precrease of this sense, as the viewer sees it; none: a plain crease. */
      sense?: CreaseSense;
    }
  | {
      kind: 'splitOrthographic';
      /** The two ends of the drawn line on the near plane, and the view direction. */
      pointA: Vec3;
      pointB: Vec3;
      viewDirection: Vec3;
      /** A precrease of this sense, as the viewer sees it; none: a plain crease. */
      sense?: CreaseSense;
    }
  | { kind: 'rotate'; face: number; edge: number; angleRadians: number }
  | {
      kind: 'squash';
      /** Move every vertex towards the plane through `point` perpendicular to `direction` (the view depth) by `factor` of its distance (1 = flat). */
      direction: Vec3;
      point: Vec3;
      factor: number;
    }
  | { kind: 'turnOver' }
  | {
      kind: 'petalLines';
      /** The face a petal fold is pressed on and the world point pressed: its flap's kite lines and top line, creased as one fold line when it has none of its own (else nothing changes). */
      face: number;
      point: Vec3;
    }
  | {
      kind: 'squashLines';
      /** The face a squash fold is pressed on, the crease of the line its flap turns over, and the world point pressed: the flap's squash lines, creased as one fold line when it has none (else nothing changes). */
      face: number;
      edge: number;
      point: Vec3;
    }
  | {
      kind: 'rabbitEarLines';
      /** The face a rabbit ear is pressed on, the world point pressed and the world point the drag heads for: the triangle's lines, creased as one fold line when it has none (else nothing changes). */
      face: number;
      point: Vec3;
      towards: Vec3;
    }
  | {
      kind: 'recorded';
      /** An operation the solver planned (a compound fold), committed as it is: a log of one operation's bytes. */
      operation: Uint8Array;
    };

// ------------------------------------------------------------------ requests

/** Page → worker. Every request has an id; the response repeats it. */
export type SolverRequest =
  | { kind: 'hello'; id: number }
  | { kind: 'load'; id: number; /** null: a fresh unit square. */ snapshot: Uint8Array | null }
  | { kind: 'snapshot'; id: number }
  | { kind: 'apply'; id: number; operation: PaperOperation }
  | {
      kind: 'hinges';
      id: number;
      /** The pressed face and the world point pressed on it. */
      face: number;
      point: Vec3;
      /** The lines of the face's own creases, for a compound fold. */
      own?: boolean;
    }
  | {
      kind: 'movingFaces';
      id: number;
      /** The faces that would turn with `face` about the line of its hinge crease `edge`. */
      face: number;
      edge: number;
      layers: Layers;
      /** Folding towards the viewer (false: behind). */
      upward: boolean;
    }
  | { kind: 'beginHingeRotation'; id: number; face: number; edge: number; layers: Layers; upward: boolean }
  | {
      kind: 'planCollapses';
      id: number;
      /** The pressed face and the world point pressed on it. */
      face: number;
      point: Vec3;
    }
  | {
      kind: 'planFold';
      id: number;
      /** A compound fold of `face` about its crease `edge` (see `CompoundFold`). */
      face: number;
      edge: number;
      fold: CompoundFold;
    }
  | { kind: 'setRotation'; id: number; angleRadians: number }
  | { kind: 'endRotation'; id: number }
  | { kind: 'cancelRotation'; id: number }
  | {
      kind: 'previewSplit';
      id: number;
      /** A split operation (perspective or orthographic): what it would crease, without creasing. */
      operation: Extract<PaperOperation, { kind: 'splitPerspective' | 'splitOrthographic' }>;
    }
  | {
      kind: 'replay';
      id: number;
      /** A whole log's bytes, replayed from a fresh sheet on a temporary Paper (the live paper is untouched), with the solver's face limit; progress comes as `replayProgress` events. */
      log: Uint8Array;
    }
  | {
      kind: 'cancelReplay';
      id: number;
      /** Stops the replay under way before its next step (it rejects with `replayCancelledReason`); answered at once, ahead of the requests queued behind the replay. */
    }
  | {
      kind: 'beginFold';
      id: number;
      /** Opens a rotation gesture for a recorded fold (a log of one fold's bytes), to animate it with `setRotation`; answers the solver-sense angle it reaches. */
      operation: Uint8Array;
    }
  | {
      kind: 'collapseFrame';
      id: number;
      /** Shows (as a `positions` event) the paper `t` (0–1) of the way through this collapse (a log of one collapse's bytes), without making it. */
      operation: Uint8Array;
      t: number;
    }
  | {
      kind: 'modelsOf';
      id: number;
      /** States to read (history snapshots); each is loaded into a temporary Paper, read and freed. The live paper is untouched. */
      snapshots: Uint8Array[];
      /** Also the live paper's face orders (an export's "now"), in `faceOrders`. */
      faceOrders?: boolean;
    }
  | {
      kind: 'crashForTesting';
      id: number;
      /** 'panic' throws what a wasm-bindgen panic throws; 'uncaught' throws outside any handler. */
      how: 'panic' | 'uncaught';
    };

export type SolverRequestKind = SolverRequest['kind'];

/** The `reason` a replay stopped by `cancelReplay` rejects with, to tell it from a step that failed. */
export const replayCancelledReason = 'cancelled';

/** What each request kind answers with (besides `id` and `kind`). */
export interface ResponsePayloads {
  hello: { /** Proof that the WASM module was instantiated: a fresh Paper's vertex count. */ wasmVertexCount: number };
  load: { snapshot: Uint8Array };
  snapshot: { snapshot: Uint8Array };
  apply: {
    /** Faces split by a split operation, 0 otherwise. */
    facesSplit: number;
    snapshot: Uint8Array;
    /** What the operation log records, a log of one operation's bytes (null: nothing changed). */
    recorded: Uint8Array | null;
  };
  hinges: {
    /** Every line of creases the pressed face can turn about. */
    hinges: Hinge[];
    /** The one the paper's axis rule names (the line of the face's crease opposite the press), or −1. */
    preferred: number;
  };
  movingFaces: { /** Sorted face handles. */ faces: Uint32Array };
  beginHingeRotation: Record<string, never>;
  planCollapses: {
    /** Each collapse of the precreases that moves the press: its recorded operation (a log of one) and where it lands the press. */
    plans: { operation: Uint8Array; landing: Vec3 }[];
  };
  planFold: { /** The planned compound fold, a log of one operation's bytes. */ operation: Uint8Array };
  /** `stopped`: the flap met paper in its way and turns no further towards it. */
  setRotation: { stopped: boolean };
  endRotation: { snapshot: Uint8Array; /** The fold, as the operation log records it (a log of one operation's bytes). */ recorded: Uint8Array };
  cancelRotation: Record<string, never>;
  previewSplit: {
    /** x0, y0, x1, y1 per face the line would cut (stride 4), crease-pattern coordinates, every layer. */
    segments: Float32Array;
  };
  replay: {
    /** The fresh sheet the replay started from. */
    initial: Uint8Array;
    /** The settled state after each operation, in order. */
    snapshots: Uint8Array[];
    /** Set when a step failed: its index, the solver's reason code and the message; `snapshots` then holds the steps before it. */
    failed: { step: number; reason: string; message: string } | null;
  };
  cancelReplay: { /** Whether a replay was under way (and now stops). */ stopping: boolean };
  beginFold: { angleRadians: number };
  collapseFrame: Record<string, never>;
  modelsOf: {
    /** One per snapshot, in order, as an export writes them (with their face orders). */
    models: FoldModel[];
    /** The live paper's FOLD faceOrders [f, g, s] (stride 3), when asked for. */
    faceOrders?: Int32Array;
  };
  crashForTesting: Record<string, never>;
}

export type ResponseFor<K extends SolverRequestKind> = { kind: K; id: number; ok: true } & ResponsePayloads[K];

/** A request without its id: what callers of the client pass. */
export type RequestBody<K extends SolverRequestKind> = Omit<Extract<SolverRequest, { kind: K }>, 'id'>;

// ------------------------------------------------------------------ worker → page

export type SolverResponse = { [K in SolverRequestKind]: ResponseFor<K> }[SolverRequestKind];

export interface SolverErrorResponse {
  kind: 'error';
  id: number;
  ok: false;
  /** The solver's stable code for what went wrong ('not-there', 'bad-snapshot', …; 'error' when it has none). */
  reason: string;
  message: string;
}

export type SolverEvent =
  | { kind: 'model'; model: ModelBuffers; status: RelaxStatus }
  | {
      kind: 'positions';
      /** With `faceNormals`: a `PaperPose`. */
      positions: Float32Array;
      faceNormals: Float32Array;
      status: RelaxStatus;
      /** A preview's frame: the layers to draw the faces at (past half of a planned fold's way, those it makes). */
      faceLayers?: Int32Array;
    }
  | {
      kind: 'settled';
      status: RelaxStatus;
      /** The settled state, when no gesture is open: the page's new restore point. */
      snapshot: Uint8Array | null;
    }
  | { kind: 'replayProgress'; /** Operations replayed so far. */ done: number; total: number }
  | { kind: 'fatal'; message: string };

export type WorkerMessage = SolverResponse | SolverErrorResponse | SolverEvent;

export function isResponse(message: WorkerMessage): message is SolverResponse | SolverErrorResponse {
  return 'id' in message;
}

// ------------------------------------------------------------------ transfers

/** The buffers of a message that can be transferred rather than copied. */
export function transferablesOf(message: SolverRequest | WorkerMessage): ArrayBuffer[] {
  const buffers: ArrayBufferLike[] = [];
  switch (message.kind) {
    case 'model':
      buffers.push(...modelBuffersOf(message.model));
      break;
    case 'modelsOf':
      if ('snapshots' in message) buffers.push(...message.snapshots.map((s) => s.buffer));
      else {
        for (const model of message.models) buffers.push(...modelBuffersOf(model));
        if (message.faceOrders) buffers.push(message.faceOrders.buffer);
      }
      break;
    case 'positions':
      buffers.push(message.positions.buffer, message.faceNormals.buffer);
      break;
    case 'settled':
      if (message.snapshot) buffers.push(message.snapshot.buffer);
      break;
    case 'previewSplit':
      if ('segments' in message) buffers.push(message.segments.buffer);
      break;
    case 'load':
    case 'snapshot':
    case 'apply':
    case 'endRotation':
      if ('snapshot' in message && message.snapshot) buffers.push(message.snapshot.buffer);
      if ('recorded' in message && message.recorded) buffers.push(message.recorded.buffer);
      break;
    case 'replay':
      if ('snapshots' in message) buffers.push(message.initial.buffer, ...message.snapshots.map((snapshot) => snapshot.buffer));
      else buffers.push(message.log.buffer);
      break;
    case 'beginFold':
    case 'collapseFrame':
      if ('operation' in message) buffers.push(message.operation.buffer);
      break;
    case 'movingFaces':
      if ('faces' in message) buffers.push(message.faces.buffer);
      break;
    case 'planFold':
      if ('operation' in message) buffers.push(message.operation.buffer);
      break;
    case 'planCollapses':
      if ('plans' in message) buffers.push(...message.plans.map((plan) => plan.operation.buffer));
      break;
    case 'hinges':
    case 'hello':
    case 'cancelReplay':
    case 'replayProgress':
    case 'beginHingeRotation':
    case 'setRotation':
    case 'cancelRotation':
    case 'crashForTesting':
    case 'error':
    case 'fatal':
      break;
    default:
      assertNever(message);
  }
  // A buffer can be listed once only, and a view of WASM memory must never be
  // transferred (it would detach the module's memory): only plain, distinct
  // ArrayBuffers qualify.
  return [...new Set(buffers)].filter((b): b is ArrayBuffer => b instanceof ArrayBuffer);
}

export function assertNever(value: never): never {
  throw new Error(`unexpected message: ${JSON.stringify(value)}`);
}
