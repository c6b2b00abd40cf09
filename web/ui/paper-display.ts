// The paper on screen follows the session: a new model or new positions go
// to the 3D scene and the crease-pattern view, the solver's status to the
// status line.

import type { PaperSession, PaperSessionListener } from '../paper-session';
import type { PaperScene } from '../render/paper-scene';
import type { ModelBuffers } from '../solver/protocol';
import type { CreasePatternView } from './crease-pattern-view';
import type { StatusLine } from './status-line';

export interface PaperDisplay {
  scene: PaperScene;
  creasePattern: CreasePatternView;
  status: StatusLine;
}

/** Draws what the session holds now (what the solver sent before the page was ready) and returns the listener that keeps it drawn. */
export function displayPaper(session: PaperSession, { scene, creasePattern, status }: PaperDisplay): PaperSessionListener {
  const showModel = (model: ModelBuffers) => {
    scene.setModel(model);
    creasePattern.setModel(model);
  };
  if (session.model) showModel(session.model);
  status.show(session.model, session.status);
  return {
    onModel: showModel,
    onPositions: (pose) => {
      scene.setPositions(pose);
      creasePattern.setPositions(pose);
    },
    onStatus: () => status.show(session.model, session.status),
  };
}
