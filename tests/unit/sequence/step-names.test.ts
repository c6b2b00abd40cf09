// Step names follow the sign convention of recorded folds: valley positive.

import { describe, expect, it } from 'vitest';
import { stepDetail, stepName } from '../../../web/sequence/step-names';

describe('step names', () => {
  it('names each kind, valley and mountain by the sign of the angle', () => {
    expect(stepName({ kind: 'crease', segments: [0, 0, 1, 1] })).toBe('Crease');
    expect(stepName({ kind: 'fold', face: [0.2, 0.8], axis: [0.5, 0.5], angle: 18000 })).toBe('Valley fold');
    expect(stepName({ kind: 'fold', face: [0.2, 0.8], axis: [0.5, 0.5], angle: -9000 })).toBe('Mountain fold');
    expect(stepName({ kind: 'squash', direction: [0, 0, -1], point: [0, 0, 0], factor: 1000 })).toBe('Squash');
    // The compound folds by what the person chose (the flattening above is the paper's own "squash").
    expect(stepName({ kind: 'compoundFold', fold: 'petal', face: [0.1, 0.1], axis: [0.3, 0.3] })).toBe('Petal fold');
    expect(stepName({ kind: 'compoundFold', fold: 'openSink', face: [0.1, 0.1], axis: [0.3, 0.3] })).toBe('Open sink');
    expect(stepName({ kind: 'compoundFold', fold: 'squash', face: [0.1, 0.1], axis: [0.3, 0.3] })).toBe('Squash fold');
    expect(stepName({ kind: 'compoundFold', fold: 'rabbitEar', face: [0.1, 0.1], axis: [0.3, 0.3] })).toBe('Rabbit-ear fold');
  });

  it('details: layers cut, degrees turned, how flat', () => {
    expect(stepDetail({ kind: 'crease', segments: [0, 0, 1, 1, 1, 0, 0, 1] })).toBe('2 layers');
    expect(stepDetail({ kind: 'fold', face: [0.2, 0.8], axis: [0.5, 0.5], angle: -9000 })).toBe('90°');
    expect(stepDetail({ kind: 'squash', direction: [0, 0, -1], point: [0, 0, 0], factor: 500 })).toBe('50%');
  });
});
