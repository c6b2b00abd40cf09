// What a step of a sequence is called in the step list, the FOLD frames and
// the share dialog: the diagram words a folder reads.

import type { RecordedOperation } from './recorded-operation';

export type StepName = 'Crease pattern' | 'Crease' | 'Valley crease' | 'Mountain crease' | 'Valley fold' | 'Mountain fold' | 'Collapse' | 'Squash' | 'Turn over' | 'Inside reverse fold' | 'Outside reverse fold' | 'Petal fold' | 'Open sink' | 'Squash fold' | 'Rabbit-ear fold';

/**
 * A hand fold's recorded angle is as the viewer saw it: positive towards the
 * viewer, a valley fold; negative behind, a mountain fold. An older `fold`'s
 * angle is valley-positive about the crease as the face's loop runs (seen
 * from the paper's front).
 */
export function stepName(op: RecordedOperation): StepName {
  switch (op.kind) {
    case 'creasePattern':
      return 'Crease pattern';
    case 'crease':
      return 'Crease';
    case 'precrease':
      return op.sense === 'valley' ? 'Valley crease' : 'Mountain crease';
    case 'fold':
    case 'hingeFold':
      return op.angle >= 0 ? 'Valley fold' : 'Mountain fold';
    case 'turnOver':
      return 'Turn over';
    case 'reverseFold':
      return op.side === 'inside' ? 'Inside reverse fold' : 'Outside reverse fold';
    case 'compoundFold':
      return ({ petal: 'Petal fold', openSink: 'Open sink', squash: 'Squash fold', rabbitEar: 'Rabbit-ear fold' } as const)[op.fold];
    case 'collapse':
      return 'Collapse';
    case 'squash':
      return 'Squash';
  }
}

/** The angle of a fold in whole degrees, for the step list ("Valley fold 180°"). */
export function stepDetail(op: RecordedOperation): string {
  switch (op.kind) {
    case 'creasePattern': {
      const n = op.segments.length / 4;
      return n === 1 ? '1 crease' : `${n} creases`;
    }
    case 'crease':
    case 'precrease': {
      const n = op.segments.length / 4;
      return n === 1 ? '1 layer' : `${n} layers`;
    }
    case 'fold':
      return `${Math.round(Math.abs(op.angle) / 100)}°`;
    case 'hingeFold': {
      const layers = { lifted: '', flap: ' · this flap', all: ' · all layers' }[op.layers];
      return `${Math.round(Math.abs(op.angle) / 100)}°${layers}`;
    }
    case 'turnOver':
    case 'reverseFold':
    case 'compoundFold':
      return '';
    case 'collapse': {
      const n = op.segments.length / 4;
      return n === 1 ? '1 crease' : `${n} creases`;
    }
    case 'squash':
      return op.factor >= 1000 ? 'flat' : `${Math.round(op.factor / 10)}%`;
  }
}
