// The colour of the front of the paper: the swatches, and the choice kept
// on this device (localStorage) for the next visit.

import { paperColorById, type PaperColor } from '../paper-colors';
import { mountColorPicker } from './color-picker';

const frontColorKey = 'tsuru:front-color';

function storedColor(): PaperColor {
  try {
    return paperColorById(localStorage.getItem(frontColorKey));
  } catch {
    return paperColorById(null); // storage can be disabled; the default colour will do
  }
}

/** Mounts the swatches in `element`; `apply` gets the stored colour at once and every colour picked. Returns the colour now. */
export function mountFrontColor(element: HTMLElement, apply: (hex: string) => void): () => PaperColor {
  let color = storedColor();
  apply(color.hex);
  mountColorPicker(element, color, (picked) => {
    color = picked;
    apply(picked.hex);
    try {
      localStorage.setItem(frontColorKey, picked.id);
    } catch {
      // not persisted; the choice still holds for this visit
    }
  });
  return () => color;
}
