// The two tools behind one set of event handlers: routes pointer and key
// events to the active tool, switches tools (cancelling a gesture in
// progress), and acts on the tools' suggestions ("after a crease, Fold is the
// likely next step") when auto-switching is on.

import { CreaseTool } from './crease-tool';
import { FoldTool } from './fold-tool';
import type { Tool, ToolContext, ToolId, ToolKeyEvent, ToolOptions, ToolPointerInput } from './tool';

/** Why the tool changed: the user chose it, or a tool suggested it. */
export type ToolChangeReason = 'user' | 'suggested';

export interface ToolManagerOptions {
  /** Switch when a tool suggests it (default true). */
  autoSwitch?: boolean;
  initialTool?: ToolId;
  toolOptions?: Partial<ToolOptions>;
  onToolChange?: (tool: ToolId, reason: ToolChangeReason) => void;
}

export class ToolManager {
  readonly crease: CreaseTool;
  readonly fold: FoldTool;
  autoSwitch: boolean;
  private activeId: ToolId;
  private readonly onToolChange: (tool: ToolId, reason: ToolChangeReason) => void;

  /** `ctx.suggestTool` is called too, after the manager has acted on a suggestion. */
  constructor(ctx: ToolContext, options: ToolManagerOptions = {}) {
    this.autoSwitch = options.autoSwitch ?? true;
    this.activeId = options.initialTool ?? 'crease';
    this.onToolChange = options.onToolChange ?? (() => {});
    const toolCtx = withSuggestions(ctx, (tool) => {
      if (this.autoSwitch) this.setTool(tool, 'suggested');
      ctx.suggestTool(tool);
    });
    this.crease = new CreaseTool(toolCtx, options.toolOptions);
    this.fold = new FoldTool(toolCtx, options.toolOptions);
  }

  get activeTool(): ToolId {
    return this.activeId;
  }

  get active(): CreaseTool | FoldTool {
    return this.activeId === 'crease' ? this.crease : this.fold;
  }

  /** The active tool's state: "crease.drawing", "fold.rotating", … */
  get state(): string {
    return this.active.state;
  }

  /** The pointer left the paper's canvas: nothing is under it to show a fold of. */
  pointerLeave(): void {
    this.fold.hover(null);
  }

  /** Changes a setting of both tools (the toolbar's options: precrease sense, layers, folding behind). */
  setOption<K extends keyof ToolOptions>(key: K, value: ToolOptions[K]): void {
    this.crease.options[key] = value;
    this.fold.options[key] = value;
  }

  setTool(tool: ToolId, reason: ToolChangeReason = 'user'): void {
    if (tool === this.activeId) return;
    this.active.deactivate();
    this.activeId = tool;
    this.onToolChange(tool, reason);
  }

  pointerDown(event: ToolPointerInput): boolean {
    return this.active.pointerDown(event);
  }

  pointerMove(event: ToolPointerInput): void {
    this.active.pointerMove(event);
  }

  pointerUp(event: ToolPointerInput): void {
    this.active.pointerUp(event);
  }

  pointerCancel(event: Pick<ToolPointerInput, 'pointerId'> = {}): void {
    this.active.pointerCancel(event);
  }

  keyDown(event: ToolKeyEvent): void {
    this.active.keyDown(event);
  }

  keyUp(event: ToolKeyEvent): void {
    this.active.keyUp(event);
  }

  cancel(): void {
    this.active.cancel();
  }

  /** Resolves once neither tool has a solver call pending. */
  async whenIdle(): Promise<void> {
    const tools: Tool<string>[] = [this.crease, this.fold];
    await Promise.all(tools.map((tool) => tool.whenIdle()));
  }
}

/** The context with `suggestTool` replaced; every other member (getters included) reads through to `ctx`. */
function withSuggestions(ctx: ToolContext, suggestTool: (tool: ToolId) => void): ToolContext {
  return {
    pick: (screen) => ctx.pick(screen),
    ray: (screen) => ctx.ray(screen),
    project: (world) => ctx.project(world),
    visibleGeometry: () => ctx.visibleGeometry(),
    viewDirection: () => ctx.viewDirection(),
    get isPerspective() {
      return ctx.isPerspective;
    },
    edgeEndpoints: (edge) => ctx.edgeEndpoints(edge),
    hinges: (face, world, own) => ctx.hinges(face, world, own),
    beginRotation: (face, edge, layers, upward) => ctx.beginRotation(face, edge, layers, upward),
    planFold: (face, edge, kind) => ctx.planFold(face, edge, kind),
    planCollapses: (face, world) => ctx.planCollapses(face, world),
    previewFold: (operation, t) => ctx.previewFold(operation, t),
    movingFaces: (face, edge, layers, upward) => ctx.movingFaces(face, edge, layers, upward),
    setRotation: (angle) => ctx.setRotation(angle),
    endRotation: () => ctx.endRotation(),
    cancelRotation: () => ctx.cancelRotation(),
    apply: (operation) => ctx.apply(operation),
    commit: (operation, snapshot) => ctx.commit(operation, snapshot),
    showGuides: (guides) => ctx.showGuides(guides),
    showDisc: (disc) => ctx.showDisc(disc),
    showHover: ctx.showHover ? (hover) => ctx.showHover?.(hover) : undefined,
    message: (text) => ctx.message(text),
    suggestTool,
    reportError: ctx.reportError ? (error) => ctx.reportError?.(error) : undefined,
  };
}
