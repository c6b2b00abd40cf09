// The step list and the replay controls: every step of the sequence named and
// drawn small (the crease on the sheet, or the fold's arrow), previous / play
// / pause / next, speed, a scrubber, and "Skip to end" while a replay plays.

import type { RecordedOperation } from '../sequence/recorded-operation';
import { playerDef, type SequencePlayer } from '../sequence/player';
import { stepDetail, stepName } from '../sequence/step-names';

const svgNs = 'http://www.w3.org/2000/svg';

export interface StepListElements {
  root: HTMLElement;
  list: HTMLOListElement;
  previous: HTMLButtonElement;
  play: HTMLButtonElement;
  next: HTMLButtonElement;
  skip: HTMLButtonElement;
  speed: HTMLSelectElement;
  scrubber: HTMLInputElement;
  position: HTMLOutputElement;
  progress: HTMLProgressElement;
  /** Shown with the progress: stops the open (the caller listens to it). */
  cancelReplay: HTMLButtonElement;
}

function svg<K extends keyof SVGElementTagNameMap>(tag: K, attributes: Record<string, string | number>): SVGElementTagNameMap[K] {
  const element = document.createElementNS(svgNs, tag);
  for (const [k, value] of Object.entries(attributes)) element.setAttribute(k, String(value));
  return element;
}

/** A 32×32 drawing of one step on the unfolded sheet (y up, as the crease pattern). */
export function stepThumbnail(op: RecordedOperation): SVGSVGElement {
  const size = 32;
  const pad = 3;
  const s = size - 2 * pad;
  const X = (x: number) => pad + x * s;
  const Y = (y: number) => pad + (1 - y) * s;
  const root = svg('svg', { viewBox: `0 0 ${size} ${size}`, width: size, height: size, 'aria-hidden': 'true', class: 'step-thumb' });
  root.append(svg('rect', { x: pad, y: pad, width: s, height: s, class: 'thumb-sheet' }));
  if (op.kind === 'crease' || op.kind === 'creasePattern' || op.kind === 'collapse') {
    for (let i = 0; i + 3 < op.segments.length; i += 4) {
      const [x0, y0, x1, y1] = op.segments.slice(i, i + 4) as [number, number, number, number];
      root.append(svg('line', { x1: X(x0), y1: Y(y0), x2: X(x1), y2: Y(y1), class: 'thumb-crease' }));
    }
  } else if (op.kind === 'fold') {
    // From the pressed face across the crease: where the face goes.
    const [fx, fy] = op.face;
    const [ax, ay] = op.axis;
    const [tx, ty] = [2 * ax - fx, 2 * ay - fy];
    const bend = 0.25;
    const [mx, my] = [ax - (ty - fy) * bend, ay + (tx - fx) * bend];
    root.append(
      svg('path', {
        d: `M ${X(fx)} ${Y(fy)} Q ${X(mx)} ${Y(my)} ${X(tx)} ${Y(ty)}`,
        class: op.angle >= 0 ? 'thumb-arrow valley' : 'thumb-arrow mountain',
      }),
      svg('circle', { cx: X(tx), cy: Y(ty), r: 2, class: 'thumb-arrow-head' }),
    );
  } else {
    root.append(svg('path', { d: `M ${X(0.2)} ${Y(0.8)} L ${X(0.5)} ${Y(0.55)} L ${X(0.8)} ${Y(0.8)} M ${X(0.2)} ${Y(0.2)} L ${X(0.5)} ${Y(0.45)} L ${X(0.8)} ${Y(0.2)}`, class: 'thumb-arrow' }));
  }
  return root;
}

export class StepList {
  /** Captions of the sequence loaded (a gallery model's), by step; null where a step has none. */
  private captions: (string | null)[] = [];
  private shown = '';
  /** The item last scrolled into view: scrolling lays out the whole list (2,000 items at a link's cap), so only when it changes. */
  private scrolledTo: Element | null = null;

  constructor(
    private readonly el: StepListElements,
    private readonly player: SequencePlayer,
    private readonly operations: () => readonly RecordedOperation[],
  ) {
    for (const speed of playerDef.speeds) {
      const option = document.createElement('option');
      option.value = String(speed);
      option.textContent = `${speed}×`;
      option.selected = speed === 1;
      el.speed.append(option);
    }
    el.previous.addEventListener('click', () => void player.previous());
    el.next.addEventListener('click', () => void player.next());
    el.play.addEventListener('click', () => (player.playing ? player.pause() : void player.play()));
    el.skip.addEventListener('click', () => void player.skipToEnd());
    el.speed.addEventListener('change', () => (player.speed = Number(el.speed.value)));
    el.scrubber.addEventListener('input', () => void player.goto(Number(el.scrubber.value)));
    el.list.addEventListener('click', (event) => {
      const button = (event.target as Element).closest<HTMLButtonElement>('button[data-step]');
      if (button) void player.goto(Number(button.dataset['step']), { animate: true });
    });
  }

  /** Captions for the steps of a loaded sequence (null: name steps by their kind). */
  setCaptions(captions: (string | null)[]): void {
    if (JSON.stringify(captions) === JSON.stringify(this.captions)) return; // the list as it is (a rebuild of 2,000 items is not free)
    this.captions = [...captions];
    this.shown = '';
    this.update();
  }

  /** A replay is being computed: `done` of `total` steps (null: finished). */
  showReplayProgress(done: number | null, total = 0): void {
    const p = this.el.progress;
    p.hidden = done === null;
    this.el.cancelReplay.hidden = done === null;
    if (done !== null) {
      p.max = Math.max(1, total);
      p.value = done;
      p.textContent = `${done} / ${total}`;
    }
  }

  /** Redraws the list and the controls from the player's position. */
  update(): void {
    const ops = this.operations();
    const { position, length, playing } = this.player;
    // Captions hold only while the steps are the ones they were written for.
    const key = JSON.stringify(ops);
    if (key !== this.shown) {
      this.shown = key;
      this.el.list.replaceChildren(this.item(0, 'Square sheet', null), ...ops.map((op, k) => this.item(k + 1, this.captions[k] ?? null, op)));
    }
    for (const button of this.el.list.querySelectorAll<HTMLButtonElement>('button[data-step]')) {
      const current = Number(button.dataset['step']) === position;
      if (current) button.setAttribute('aria-current', 'step');
      else button.removeAttribute('aria-current');
      button.classList.toggle('later', Number(button.dataset['step']) > position);
    }
    const current = this.el.list.querySelector('[aria-current]');
    if (current !== this.scrolledTo) {
      current?.scrollIntoView?.({ block: 'nearest', inline: 'nearest' });
      this.scrolledTo = current;
    }
    this.el.root.dataset['steps'] = String(length);
    this.el.scrubber.max = String(length);
    this.el.scrubber.value = String(position);
    this.el.position.textContent = `${position} / ${length}`;
    this.el.previous.disabled = position === 0;
    this.el.next.disabled = position >= length;
    this.el.play.disabled = length === 0;
    this.el.play.textContent = playing ? 'Pause' : 'Play';
    this.el.play.setAttribute('aria-pressed', String(playing));
    this.el.skip.hidden = !playing;
  }

  private item(step: number, caption: string | null, op: RecordedOperation | null): HTMLLIElement {
    const li = document.createElement('li');
    const button = document.createElement('button');
    button.type = 'button';
    button.dataset['step'] = String(step);
    const name = op ? stepName(op) : 'Start';
    button.dataset['kind'] = name;
    const label = document.createElement('span');
    label.className = 'step-label';
    label.textContent = op ? `${step}. ${caption ?? name}` : (caption ?? name);
    const detail = document.createElement('span');
    detail.className = 'step-detail';
    detail.textContent = op ? (caption ? `${name} · ${stepDetail(op)}` : stepDetail(op)) : '';
    if (op) button.append(stepThumbnail(op));
    button.append(label, detail);
    button.title = detail.textContent ? `${label.textContent} (${detail.textContent})` : label.textContent;
    li.append(button);
    return li;
  }
}
