// A question before something replaces the person's work: a modal <dialog>
// with two buttons. Escape, or the cancel button, answers no.

import type { Question } from '../sequence/sequences-view';

export type { Question };

export class ConfirmDialog {
  private readonly heading = document.createElement('h2');
  private readonly text = document.createElement('p');
  private readonly confirmButton = document.createElement('button');
  private readonly cancelButton = document.createElement('button');

  constructor(private readonly dialog: HTMLDialogElement) {
    const form = document.createElement('form');
    form.method = 'dialog';
    this.confirmButton.value = 'confirm';
    this.cancelButton.value = 'cancel';
    for (const button of [this.cancelButton, this.confirmButton]) button.type = 'submit';
    const buttons = document.createElement('div');
    buttons.className = 'dialog-buttons';
    buttons.append(this.cancelButton, this.confirmButton);
    form.append(this.heading, this.text, buttons);
    dialog.replaceChildren(form);
    this.heading.id = `${dialog.id}-title`;
    dialog.setAttribute('aria-labelledby', this.heading.id);
  }

  /** Resolves true when the person confirms. */
  ask(question: Question): Promise<boolean> {
    this.heading.textContent = question.title;
    this.text.textContent = question.message;
    this.confirmButton.textContent = question.confirm;
    this.cancelButton.textContent = question.cancel;
    this.dialog.returnValue = '';
    return new Promise((resolve) => {
      this.dialog.addEventListener('close', () => resolve(this.dialog.returnValue === 'confirm'), { once: true });
      this.dialog.showModal();
      // The safe answer has the focus: Enter keeps the work.
      this.cancelButton.focus();
    });
  }
}
