// DOM events to the tools: pointer events on the 3D view (in CSS pixels
// relative to the canvas, with pointer capture for the gesture), and keys to
// the shortcuts or to the active tool (Escape, the snapping modifier).
//
// The camera controls listen to the same canvas. A press a tool takes is
// stopped (in the capture phase, on the canvas's container) before it reaches
// them, except for touch: there the controls must see every finger to orbit
// and pinch with two, and they ignore a single finger.
//
// A finger's moves on the canvas are consumed (touchmove's default
// prevented): the paper never scrolls (touch-action: none), but without this
// Chromium still takes a quick swipe's end for a fling, and the next tap
// anywhere on the page, within the second or two that fling would last, only
// stops it: no click, so a toolbar button tapped just after a fold or a
// crease did nothing. The pointer events (the tools, the camera controls)
// come before the touch events and are unaffected.

import { isMacPlatform, shortcutFor, type Shortcut } from '../tools/shortcuts';
import type { ToolPointerInput } from '../tools/tool';
import type { ToolManager } from '../tools/tool-manager';

export interface InputWiringOptions {
  /** The element around the canvas: its capture phase runs before the controls' listeners. */
  container: HTMLElement;
  canvas: HTMLCanvasElement;
  manager: ToolManager;
  onShortcut: (shortcut: Shortcut, event: KeyboardEvent) => void;
  /** Whether keys should go to the page (false while a dialog is open). */
  keysEnabled: () => boolean;
}

export function wireInput({ container, canvas, manager, onShortcut, keysEnabled }: InputWiringOptions): () => void {
  const toTool = (event: PointerEvent): ToolPointerInput => {
    const box = canvas.getBoundingClientRect();
    return {
      x: event.clientX - box.left,
      y: event.clientY - box.top,
      button: event.button,
      pointerId: event.pointerId,
      isPrimary: event.isPrimary,
      pointerType: event.pointerType,
      shiftKey: event.shiftKey,
      altKey: event.altKey,
      ctrlKey: event.ctrlKey,
      metaKey: event.metaKey,
    };
  };

  const showGesture = () => {
    canvas.dataset['tool'] = manager.activeTool;
    canvas.dataset['gesture'] = manager.active.capturedPointer !== null ? 'active' : '';
  };

  const onDown = (event: PointerEvent) => {
    if (event.target !== canvas) return;
    const taken = manager.pointerDown(toTool(event));
    if (taken) {
      canvas.setPointerCapture(event.pointerId);
      if (event.pointerType !== 'touch') event.stopPropagation();
      event.preventDefault();
      canvas.focus({ preventScroll: true });
    }
    showGesture();
  };
  const onMove = (event: PointerEvent) => {
    // Coalesced events would be finer, but the tools only need the latest position per frame.
    manager.pointerMove(toTool(event));
  };
  const onUp = (event: PointerEvent) => {
    manager.pointerUp(toTool(event));
    showGesture();
  };
  const onCancel = (event: PointerEvent) => {
    manager.pointerCancel({ pointerId: event.pointerId });
    showGesture();
  };

  const onTouchMove = (event: TouchEvent) => {
    if (event.cancelable) event.preventDefault();
  };

  const onKeyDown = (event: KeyboardEvent) => {
    if (!keysEnabled()) return;
    const shortcut = shortcutFor(event, isMacPlatform(navigator));
    if (shortcut && !event.repeat) {
      event.preventDefault();
      onShortcut(shortcut, event);
      showGesture();
      return;
    }
    // Alt alone would focus the browser's menu bar on some platforms; here it turns snapping off.
    if (event.key === 'Alt') event.preventDefault();
    manager.keyDown(event);
    showGesture();
  };
  const onKeyUp = (event: KeyboardEvent) => manager.keyUp(event);

  // One signal removes every listener again.
  const wiring = new AbortController();
  const { signal } = wiring;
  container.addEventListener('pointerdown', onDown, { capture: true, signal });
  canvas.addEventListener('pointermove', onMove, { signal });
  canvas.addEventListener('pointerup', onUp, { signal });
  canvas.addEventListener('pointercancel', onCancel, { signal });
  canvas.addEventListener('lostpointercapture', onCancel, { signal });
  canvas.addEventListener('pointerleave', () => manager.pointerLeave(), { signal });
  canvas.addEventListener('touchmove', onTouchMove, { passive: false, signal });
  window.addEventListener('keydown', onKeyDown, { signal });
  window.addEventListener('keyup', onKeyUp, { signal });
  showGesture();

  return () => wiring.abort();
}
