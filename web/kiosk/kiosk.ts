// Kiosk mode (`?kiosk`): an unattended exhibit. While nobody is there the
// attract loop replays the gallery's models in turn, step by step, with a
// caption for each step and a "touch to fold" invitation. A touch, a click
// or a key starts a visitor session on a fresh sheet (or on the model shown,
// to fold along), with six big commands, each on one key. After the idle
// timeout a countdown ("still folding?") and then back to the attract loop:
// the visitor's fold is saved apart (visitor-folds.ts) and leaves the screen.
//
// It drives the app through the AppHandle the app gives it (app-handle.ts):
// Sequences for the gallery and share links, the player for the steps; it
// recovers by itself, back into the attract loop, from a crash of the solver
// worker (PaperSession respawns it) and from a lost WebGL context.

import './kiosk.css';
import { captionsOf, operationsOf, type GallerySequence } from '../sequence/gallery';
import { localStorageStore } from '../sequence/autosave';
import type { AppHandle } from './app-handle';
import { browserClock, IdleTimer, type Clock } from './idle-timer';
import type { TsuruKioskApi } from './kiosk-api';
import { KioskView, type KioskPhase } from './kiosk-view';
import { lockDown, type LockdownHandle } from './lockdown';
import { commandForKey, keyName, parseKioskOptions, type KioskCommand, type KioskOptions, type ParsedOptions } from './options';
import { chooseLanguage, galleryText, kioskStrings, type Language } from './strings';
import { VisitorFolds } from './visitor-folds';
import { keepScreenAwake, type WakeLockHandle } from './wake-lock';

export const kioskTiming = {
  /** The pause after each step of the attract loop, to read its caption (ms). */
  stepPauseMs: 1600,
  /** How long the finished model stays on screen before the next one (ms). */
  holdMs: 5000,
  /** After an error in the attract loop, the wait before it tries again (ms). */
  retryMs: 3000,
  /** A lost WebGL context not given back within this time: the page reloads (ms). */
  contextRestoreMs: 10_000,
  /** A visitor's fold is saved this long after the last activity (ms). */
  saveDebounceMs: 1000,
} as const;

interface Shown {
  name: string;
  title: string;
  captions: string[];
}

const sleep = (clock: Clock, ms: number, signal: AbortSignal) =>
  new Promise<void>((resolve) => {
    if (signal.aborted) return resolve();
    const handle = clock.setTimeout(() => {
      signal.removeEventListener('abort', stop);
      resolve();
    }, ms);
    const stop = () => {
      clock.clearTimeout(handle);
      resolve();
    };
    signal.addEventListener('abort', stop, { once: true });
  });

export class KioskController {
  private phase: KioskPhase = 'starting';
  private readonly language: Language;
  private readonly view: KioskView;
  private readonly idle: IdleTimer;
  private readonly folds: VisitorFolds;
  private lockdown: LockdownHandle | null = null;
  private wakeLock: WakeLockHandle | null = null;
  /** Aborts the attract loop, or the demo of a model a visitor asked for. */
  private playing: AbortController | null = null;
  private playingDone: Promise<void> = Promise.resolve();
  private shown: Shown | null = null;
  private modelIndex = 0;
  private modelsShown = 0;
  private visitorSessions = 0;
  private visitor: { id: string; startedAt: number } | null = null;
  private saveTimer: number | null = null;
  private contextTimer: number | null = null;
  /** Transitions run one after another. */
  private transition: Promise<unknown> = Promise.resolve();
  private readonly removers: (() => void)[] = [];

  constructor(
    private readonly app: AppHandle,
    private readonly options: KioskOptions,
    private readonly win: Window = window,
    private readonly clock: Clock = browserClock,
  ) {
    this.language = chooseLanguage(options.language, win.navigator.languages ?? [win.navigator.language]);
    const strings = kioskStrings[this.language];
    this.view = new KioskView(strings, options.keys, {
      onStart: (along) => this.startVisitor(along),
      onCommand: (command) => this.command(command),
      onStillHere: () => this.idle.activity(),
      onCloseQr: () => this.view.hideQr(),
    });
    this.idle = new IdleTimer(
      { idleMs: options.idleSeconds * 1000, countdownMs: options.countdownSeconds * 1000 },
      clock,
      {
        onCountdown: (seconds) => {
          if (this.phase === 'visitor') {
            this.view.hideQr();
            this.setPhase('countdown');
          }
          this.view.showCountdown(seconds, this.app.session.operations.length > 0 ? this.shareLink() : null);
        },
        onResume: () => this.setPhase('visitor'),
        onExpired: () => this.endVisitor(),
      },
    );
    this.folds = new VisitorFolds(localStorageStore(win.localStorage, 'tsuru:kiosk:'));
  }

  start(): void {
    const doc = this.win.document;
    doc.documentElement.dataset['kiosk'] = 'on';
    doc.documentElement.lang = this.language;
    doc.body.append(this.view.root);
    this.lockdown = lockDown(this.win);
    this.wakeLock = keepScreenAwake({ navigator: this.win.navigator as never, document: doc });

    this.listen(this.win, 'keydown', (event) => this.onKey(event as KeyboardEvent));
    this.listen(this.win, 'pointerdown', (event) => this.onPointerDown(event as PointerEvent));
    for (const type of ['pointermove', 'wheel', 'pointerup']) this.listen(this.win, type, () => this.onActivity());
    this.listen(this.win, 'pagehide', () => this.saveVisitorFold());
    this.listen(this.app.canvas, 'webglcontextlost', () => this.onContextLost());
    this.listen(this.app.canvas, 'webglcontextrestored', () => this.onContextRestored());
    this.app.on('tool', () => this.view.showTool(this.app.activeTool()));
    this.app.on('crash', () => this.recover());
    this.view.showTool(this.app.activeTool());
    this.enterAttract();
  }

  readonly api: TsuruKioskApi = {
    state: () => {
      const shown = this.shown;
      const step = this.app.player.position;
      return {
        phase: this.phase,
        language: this.language,
        model: shown?.name ?? null,
        step,
        steps: this.app.player.length,
        caption: shown && step > 0 ? (shown.captions[step - 1] ?? null) : null,
        countdown: this.idle.secondsLeft,
        tool: this.app.activeTool(),
        qrShown: this.view.qrShown,
        modelsShown: this.modelsShown,
        visitorSessions: this.visitorSessions,
        wakeLock: this.wakeLock?.held ?? false,
      };
    },
    options: () => structuredClone(this.options),
    blocked: () => ({ ...(this.lockdown?.blocked ?? {}) }),
    qrText: () => this.view.root.querySelector<SVGSVGElement>('.kiosk-qr:not([hidden]) svg, .kiosk-countdown:not([hidden]) svg')?.dataset['text'] ?? null,
    visitorFolds: () => this.folds.list(),
  };

  private listen(target: EventTarget, type: string, listener: (event: Event) => void): void {
    target.addEventListener(type, listener, { capture: true });
    this.removers.push(() => target.removeEventListener(type, listener, { capture: true }));
  }

  private setPhase(phase: KioskPhase): void {
    this.phase = phase;
    this.view.showPhase(phase);
  }

  /** One transition at a time; a failure is logged and the exhibit carries on. */
  private queue(run: () => Promise<void>): Promise<void> {
    const next = this.transition.catch(() => {}).then(run);
    this.transition = next.catch((error: unknown) => console.warn('kiosk:', error));
    return next;
  }

  // ------------------------------------------------------------ the attract loop

  private enterAttract(): void {
    void this.queue(async () => {
      this.idle.stop();
      this.view.hideQr();
      await this.stopPlaying();
      this.visitor = null;
      this.setPhase('attract');
      this.play((signal) => this.attractLoop(signal));
    });
  }

  /** Starts a cancellable play-through (the attract loop, or a model a visitor asked for). */
  private play(run: (signal: AbortSignal) => Promise<void>): void {
    const controller = new AbortController();
    this.playing = controller;
    this.playingDone = run(controller.signal).catch((error: unknown) => console.warn('kiosk: play-through stopped', error));
  }

  /** Stops the play-through and waits for it to end. */
  private async stopPlaying(): Promise<void> {
    const controller = this.playing;
    this.playing = null;
    // The step being animated ends (under a second); the pauses between steps end at once.
    controller?.abort();
    await this.playingDone;
    await this.app.settle();
  }

  private async attractLoop(signal: AbortSignal): Promise<void> {
    while (!signal.aborted) {
      const name = this.options.models[this.modelIndex % this.options.models.length]!;
      this.modelIndex = (this.modelIndex + 1) % this.options.models.length;
      try {
        const sequence = await this.app.sequences.galleryModel(name);
        if (signal.aborted) return;
        this.modelsShown++;
        await this.playModel(sequence, signal);
        await sleep(this.clock, kioskTiming.holdMs, signal);
      } catch (error) {
        console.warn(`kiosk: the model "${name}" could not be shown`, error);
        await sleep(this.clock, kioskTiming.retryMs, signal);
      }
    }
  }

  /** Loads a model at its first step and plays it through, one animated step after another, each with its caption. */
  private async playModel(sequence: GallerySequence, signal: AbortSignal): Promise<void> {
    const { sequences, player } = this.app;
    await sequences.present(operationsOf(sequence), 0);
    this.shown = {
      name: sequence.name,
      title: galleryText(sequence.title, this.language),
      captions: captionsOf(sequence).map((caption) => galleryText(caption, this.language)),
    };
    this.showStep();
    for (let n = 1; n <= sequence.steps.length && !signal.aborted; n++) {
      this.showStep(n);
      await player.next();
      if (signal.aborted) return;
      await sleep(this.clock, kioskTiming.stepPauseMs, signal);
    }
    this.showStep();
  }

  private showStep(step = this.app.player.position): void {
    const shown = this.shown;
    this.view.showStep(
      shown ? { title: shown.title, step, steps: this.app.player.length, caption: shown.captions[step - 1] ?? null } : null,
    );
  }

  // ------------------------------------------------------------ visitors

  private startVisitor(along: boolean): void {
    if (this.phase !== 'attract') return;
    // Until the visitor's sheet is loaded: no more starts, no presses.
    this.setPhase('starting');
    void this.queue(async () => {
      await this.stopPlaying();
      const { session, player, sequences } = this.app;
      if (along && this.shown && player.position > 0) {
        // From the step shown; the steps after it are not part of the visitor's fold.
        await sequences.present(session.operations.slice(0, player.position));
      } else {
        await sequences.present([]);
        this.shown = null;
      }
      this.showStep();
      this.beginVisitor();
    });
  }

  private beginVisitor(): void {
    this.visitor = { id: `${this.clock.now().toString(36)}-${Math.random().toString(36).slice(2, 8)}`, startedAt: this.clock.now() };
    this.visitorSessions++;
    this.app.setTool('crease');
    this.idle.start();
    this.setPhase('visitor');
  }

  private endVisitor(): void {
    this.saveVisitorFold();
    this.enterAttract();
  }

  private saveVisitorFold(): void {
    if (this.saveTimer !== null) this.clock.clearTimeout(this.saveTimer);
    this.saveTimer = null;
    if (this.visitor) this.folds.save(this.visitor.id, this.visitor.startedAt, this.app.session.operations);
  }

  private onActivity(): void {
    this.idle.activity();
    if (this.visitor && this.saveTimer === null) {
      this.saveTimer = this.clock.setTimeout(() => {
        this.saveTimer = null;
        this.saveVisitorFold();
      }, kioskTiming.saveDebounceMs);
    }
  }

  private onPointerDown(event: PointerEvent): void {
    if (this.phase === 'recovering' || this.phase === 'starting') {
      event.preventDefault();
      event.stopPropagation();
      return;
    }
    if (this.phase === 'visitor' && this.playing && event.target === this.app.canvas) {
      // A touch on the paper while a model is being shown stops the showing; the next touch folds.
      event.preventDefault();
      event.stopPropagation();
      void this.queue(() => this.stopPlaying());
    }
    this.onActivity();
  }

  private onKey(event: KeyboardEvent): void {
    // The app's own shortcuts (C, F, S, L, ?, Ctrl+Z, Home…) are not the exhibit's: none reaches it.
    event.stopPropagation();
    if (event.key === 'Tab' || event.key === 'Escape' || event.key === 'F11') event.preventDefault();
    if (event.repeat || event.ctrlKey || event.metaKey || event.altKey) return;
    this.onActivity();
    const command = commandForKey(this.options.keys, keyName(event));
    if (this.phase === 'attract') {
      event.preventDefault();
      this.startVisitor(false);
      return;
    }
    if (this.phase !== 'visitor' || command === null) return;
    event.preventDefault();
    if (this.view.qrShown && command !== 'qr') this.view.hideQr();
    this.command(command);
  }

  command(command: KioskCommand): void {
    if (this.phase !== 'visitor') return;
    this.idle.activity();
    switch (command) {
      case 'undo':
      case 'squash':
        void this.queue(async () => {
          await this.stopPlaying();
          await this.app.command(command);
          this.showStep();
        });
        return;
      case 'tool':
        this.app.setTool(this.app.activeTool() === 'crease' ? 'fold' : 'crease');
        return;
      case 'qr':
        if (this.view.qrShown) this.view.hideQr();
        else this.view.showQr(this.app.session.operations.length > 0 ? this.shareLink() : null);
        return;
      case 'restart':
        this.saveVisitorFold();
        void this.queue(async () => {
          await this.stopPlaying();
          await this.app.sequences.present([]);
          this.shown = null;
          this.showStep();
          this.beginVisitor();
        });
        return;
      case 'next':
        void this.queue(async () => {
          await this.stopPlaying();
          const name = this.nextModelName();
          const sequence = await this.app.sequences.galleryModel(name);
          this.play(async (signal) => {
            await this.playModel(sequence, signal);
            if (this.playing?.signal === signal) this.playing = null;
          });
        });
        return;
    }
  }

  /** The model after the one shown, among the kiosk's models (the first one after a visitor's own sheet). */
  private nextModelName(): string {
    const models: readonly string[] = this.options.models;
    const current = this.shown ? models.indexOf(this.shown.name) : -1;
    return models[(current + 1) % models.length]!;
  }

  /** The visitor's fold as a link: the public address of Tsuru (`share=`) or this page without its kiosk options. */
  private shareLink(): string {
    return this.app.sequences.shareLink(this.options.shareBase ?? `${this.win.location.origin}${this.win.location.pathname}`);
  }

  // ------------------------------------------------------------ recovery

  /** The solver crashed (PaperSession has respawned it, or given up): back to the attract loop, or reload. */
  private recover(): void {
    if (this.app.session.failure) {
      this.setPhase('recovering');
      this.clock.setTimeout(() => this.win.location.reload(), kioskTiming.retryMs);
      return;
    }
    if (this.visitor) this.saveVisitorFold();
    this.enterAttract();
  }

  private onContextLost(): void {
    // three.js prevents the default, so the browser may give the context back.
    this.saveVisitorFold();
    this.idle.stop();
    this.setPhase('recovering');
    if (this.contextTimer !== null) this.clock.clearTimeout(this.contextTimer);
    this.contextTimer = this.clock.setTimeout(() => this.win.location.reload(), kioskTiming.contextRestoreMs);
  }

  private onContextRestored(): void {
    if (this.contextTimer !== null) this.clock.clearTimeout(this.contextTimer);
    this.contextTimer = null;
    this.app.requestRender();
    this.enterAttract();
  }
}

/** Starts kiosk mode on the app; the options' warnings go to the console. */
export function startKiosk(app: AppHandle, search: string): KioskController {
  const parsed: ParsedOptions = parseKioskOptions(search);
  for (const warning of parsed.warnings) console.warn(`kiosk option ${warning}`);
  const controller = new KioskController(app, parsed.options);
  controller.start();
  return controller;
}

/**
 * The service worker (dist/sw.js, made by the build) that keeps every asset
 * for offline use. Only in a production build: the dev server's modules are
 * not a fixed list.
 */
export function registerOfflineCache(): void {
  if (!import.meta.env.PROD || !('serviceWorker' in navigator)) return;
  navigator.serviceWorker.register('./sw.js').catch((error: unknown) => console.warn('kiosk: no offline cache', error));
}
