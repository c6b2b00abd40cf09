// The SequencesView of the page, made of its widgets: the step list shows
// replay progress and captions, the notice the messages, the question
// dialog asks.

import type { SequencesView } from '../sequence/sequences-view';
import type { ConfirmDialog } from './confirm-dialog';
import type { Notice } from './notice';
import type { StepList } from './step-list';

export function sequencesViewOf(steps: StepList, notice: Notice, confirm: ConfirmDialog): SequencesView {
  return {
    showReplayProgress: (done, total) => steps.showReplayProgress(done, total),
    setCaptions: (captions) => steps.setCaptions(captions),
    notify: (message, options) => notice.show(message, options),
    ask: (question) => confirm.ask(question),
  };
}
