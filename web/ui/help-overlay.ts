// The `?` overlay: the gestures and the keys, in a modal <dialog> (Escape and
// the Close button shut it; focus returns where it was).

import { shortcutHelp } from '../tools/shortcuts';

const gestures: { input: string; action: string }[] = [
  { input: 'Crease tool: drag', action: 'Draw a fold line; it creases every layer under it. Ends snap to corners, to halves, quarters and thirds of edges, and to angle bisectors.' },
  { input: 'Fold tool: drag the paper to where it must go', action: 'It folds towards you about the line the drag goes across, and snaps flat near where it lands. Shift: fold behind. Ctrl at the press: every layer.' },
  { input: 'Fold tool, the menu beside it', action: 'Inside or outside reverse fold of a point; petal fold or open sink (drag the face across one of its creases: it turns over flat, the paper round it following as little as it must; a sink turns it inside out between the layers; a petal fold of a flap with no creases of its own, as the front of a preliminary base, makes its kite lines and top line first); squash fold (drag the top layer of a flap of two layers across its hinge: it opens flat, its spine on the hinge, creasing its squash lines first if it has none); rabbit-ear fold (drag a side of a triangle towards the side it folds onto: both sides beside the ear fold down, the ear laid flat, its lines creased first if it has none); or collapse the precreases (a preliminary base from the diagonals and midlines).' },
  { input: 'Right-drag, or left-drag off the paper (Fold tool)', action: 'Orbit the view' },
  { input: 'Middle-drag, or Shift + right-drag', action: 'Pan' },
  { input: 'Wheel', action: 'Zoom' },
  { input: 'Touch: one finger', action: 'Crease or fold, as with the mouse' },
  { input: 'Touch: two fingers', action: 'Orbit and pinch-zoom the view' },
];

export class HelpOverlay {
  constructor(private readonly dialog: HTMLDialogElement, isMac: boolean) {
    const table = (rows: { left: string; right: string }[], caption: string): HTMLTableElement => {
      const element = document.createElement('table');
      const head = element.createCaption();
      head.textContent = caption;
      for (const row of rows) {
        const tr = element.insertRow();
        const th = document.createElement('th');
        th.scope = 'row';
        th.textContent = row.left;
        const td = document.createElement('td');
        td.textContent = row.right;
        tr.append(th, td);
      }
      return element;
    };
    const title = document.createElement('h2');
    title.textContent = 'How to fold';
    const close = document.createElement('button');
    close.type = 'button';
    close.textContent = 'Close';
    close.addEventListener('click', () => this.hide());
    dialog.replaceChildren(
      title,
      table(gestures.map((g) => ({ left: g.input, right: g.action })), 'Gestures'),
      table(shortcutHelp(isMac).map((k) => ({ left: k.keys, right: k.action })), 'Keys'),
      close,
    );
    // A click on the backdrop (outside the dialog's box) closes it too.
    dialog.addEventListener('click', (event) => {
      if (event.target === dialog) this.hide();
    });
  }

  get open(): boolean {
    return this.dialog.open;
  }

  toggle(): void {
    if (this.dialog.open) this.hide();
    else this.dialog.showModal();
  }

  hide(): void {
    if (this.dialog.open) this.dialog.close();
  }
}
