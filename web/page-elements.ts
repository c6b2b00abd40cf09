// index.html's elements, found by id, in the shapes the widgets take them.
// A missing one is a broken page: it throws at start, naming the id.

import type { FileMenuElements } from './files/file-menu';
import type { StepListElements } from './ui/step-list';
import type { ToolSettingsElements } from './ui/tool-settings';
import type { ToolbarElements } from './ui/toolbar';

export function element<T extends Element>(id: string): T {
  const found = document.getElementById(id);
  if (!found) throw new Error(`index.html is missing #${id}`);
  return found as unknown as T;
}

export function toolbarElements(): ToolbarElements {
  return {
    tools: { crease: element('tool-crease'), fold: element('tool-fold') },
    commands: {
      'turn-over': element('turn-over'),
      squash: element('squash'),
      undo: element('undo'),
      redo: element('redo'),
      'toggle-crease-pattern': element('toggle-crease-pattern'),
      help: element('help'),
      share: element('share'),
      'new-sheet': element('new-sheet'),
      'reset-view': element('reset-view'),
    },
  };
}

export function toolSettingsElements(): ToolSettingsElements {
  return { creaseSense: element('crease-sense'), foldLayers: element('fold-layers'), foldKind: element('fold-kind'), foldBehind: element('fold-behind') };
}

export function stepListElements(): StepListElements {
  return {
    root: element('sequence'),
    list: element('steps'),
    previous: element('step-previous'),
    play: element('step-play'),
    next: element('step-next'),
    skip: element('step-skip'),
    speed: element('step-speed'),
    scrubber: element('step-scrubber'),
    position: element('step-position'),
    progress: element('replay-progress'),
    cancelReplay: element('replay-cancel'),
  };
}

export function fileMenuElements(): FileMenuElements {
  return {
    menu: element('file-menu'),
    open: element('file-open'),
    input: element('file-input'),
    exportFold: element('export-fold'),
    exportSvg: element('export-svg'),
    exportPng: element('export-png'),
    exportVideo: element('export-video'),
    videoDialog: element('video-dialog'),
    dropTarget: document.body,
  };
}
