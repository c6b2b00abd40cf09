// The crease-pattern view beside the paper, shown or hidden: side by side on
// a wide screen, hidden at first on a narrow one (it would cover the paper).

/** Below this width the crease pattern starts hidden; the toggle shows it. */
export const sideBySideMinWidth = 760;

export class CreasePatternToggle {
  constructor(
    /** The element whose `data-crease-pattern` the page's CSS lays out by. */
    private readonly stage: HTMLElement,
    private readonly button: { showCreasePattern(shown: boolean): void },
    viewWidth: number,
  ) {
    this.show(viewWidth >= sideBySideMinWidth);
  }

  get shown(): boolean {
    return this.stage.dataset['creasePattern'] !== 'hidden';
  }

  show(shown: boolean): void {
    this.stage.dataset['creasePattern'] = shown ? 'shown' : 'hidden';
    this.button.showCreasePattern(shown);
  }

  toggle(): void {
    this.show(!this.shown);
  }
}
