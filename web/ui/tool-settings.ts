// The tools' settings on the toolbar, for the mouse and for touch alike
// (a phone has no modifier keys): what a fold line makes (a plain crease, or
// a valley or mountain precrease), which layers a fold turns, what a fold
// makes (a fold, or a reverse fold of the point beyond the line), and
// whether folds go behind.

import type { ToolOptions } from '../tools/tool';

export interface ToolSettingsElements {
  creaseSense: HTMLSelectElement;
  foldLayers: HTMLSelectElement;
  foldKind: HTMLSelectElement;
  foldBehind: HTMLButtonElement;
}

type Setter = <K extends 'creaseSense' | 'foldLayers' | 'foldKind' | 'foldBehind'>(key: K, value: ToolOptions[K]) => void;

const creaseSenses: readonly ToolOptions['creaseSense'][] = ['plain', 'valley', 'mountain'];
const foldLayers: readonly ToolOptions['foldLayers'][] = ['lifted', 'flap', 'all'];
const foldKinds: readonly ToolOptions['foldKind'][] = ['fold', 'insideReverse', 'outsideReverse', 'petal', 'squash', 'rabbitEar', 'openSink', 'collapse'];

/** Wires the controls to `set`. */
export function mountToolSettings(elements: ToolSettingsElements, set: Setter): void {
  elements.creaseSense.addEventListener('change', () => {
    const value = creaseSenses.find((s) => s === elements.creaseSense.value);
    if (value) set('creaseSense', value);
  });
  elements.foldLayers.addEventListener('change', () => {
    const value = foldLayers.find((l) => l === elements.foldLayers.value);
    if (value) set('foldLayers', value);
  });
  elements.foldKind.addEventListener('change', () => {
    const value = foldKinds.find((k) => k === elements.foldKind.value);
    if (value) set('foldKind', value);
  });
  elements.foldBehind.addEventListener('click', () => {
    const behind = elements.foldBehind.getAttribute('aria-pressed') !== 'true';
    elements.foldBehind.setAttribute('aria-pressed', String(behind));
    set('foldBehind', behind);
  });
}
