import { describe, expect, it } from 'vitest';
import type { ModelBuffers } from '../../../web/solver/protocol';
import { statusText } from '../../../web/ui/status-line';

describe('the status line', () => {
  const model = { faceCount: 1, creaseCount: 2 } as ModelBuffers;
  it('counts faces and creases and says how the solver is', () => {
    expect(statusText(null, { maxSpringError: 0, settled: false, iterations: 0 })).toBe('loading…');
    expect(statusText(model, { maxSpringError: 0.1, settled: false, iterations: 3 })).toBe('1 face · 2 creases · settling…');
    expect(statusText(model, { maxSpringError: 0, settled: true, iterations: 9 })).toBe('1 face · 2 creases · settled');
    expect(statusText(model, { maxSpringError: 0.01, settled: true, iterations: 99, stuck: true })).toBe('1 face · 2 creases · could not settle fully');
  });
});
