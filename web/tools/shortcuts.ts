// The keyboard: which command a key press means. The page listens for keys and
// dispatches the command; the tools get Escape and the modifiers themselves.

export type HistoryCommand = 'undo' | 'redo';

export interface KeyLike {
  key: string;
  code?: string;
  ctrlKey?: boolean;
  metaKey?: boolean;
  shiftKey?: boolean;
  altKey?: boolean;
}

/**
 * The history command of a key press: Ctrl+Z undo, Ctrl+Shift+Z and Ctrl+Y
 * redo; on macOS Cmd instead of Ctrl (and Cmd+Shift+Z only, as Mac apps do).
 * Layouts whose Z key types another letter are recognised by `code`.
 */
export function historyCommandFor(event: KeyLike, isMac: boolean): HistoryCommand | null {
  const command = isMac ? event.metaKey && !event.ctrlKey : event.ctrlKey && !event.metaKey;
  if (!command || event.altKey) return null;
  const letter = latinLetter(event);
  if (letter === 'z') return event.shiftKey ? 'redo' : 'undo';
  if (letter === 'y' && !isMac && !event.shiftKey) return 'redo';
  return null;
}

function latinLetter(event: KeyLike): string | null {
  const key = event.key.toLowerCase();
  if (/^[a-z]$/.test(key)) return key;
  const code = event.code ? /^Key([A-Z])$/.exec(event.code) : null;
  return code ? code[1]!.toLowerCase() : null;
}

/** Whether the platform uses Cmd for shortcuts (pass `navigator`). */
export function isMacPlatform(navigatorLike: { platform?: string; userAgent?: string }): boolean {
  return /Mac|iPhone|iPad|iPod/.test(navigatorLike.platform || navigatorLike.userAgent || '');
}

export type Shortcut = HistoryCommand | 'tool.crease' | 'tool.fold' | 'turn-over' | 'squash' | 'help' | 'share' | 'reset-view';

/** Single keys, without Ctrl/Cmd/Alt (by `key`, lower case). */
const plainKeys: Record<string, Shortcut> = {
  c: 'tool.crease',
  f: 'tool.fold',
  o: 'turn-over',
  s: 'squash',
  l: 'share',
  '?': 'help',
  home: 'reset-view',
};

/** The command of a key press, or null. Escape is not here: it goes to the active tool. */
export function shortcutFor(event: KeyLike, isMac: boolean): Shortcut | null {
  const history = historyCommandFor(event, isMac);
  if (history) return history;
  if (event.ctrlKey || event.metaKey || event.altKey) return null;
  return plainKeys[event.key.toLowerCase()] ?? null;
}

/** The shortcuts as the help overlay lists them. */
export function shortcutHelp(isMac: boolean): { keys: string; action: string }[] {
  const mod = isMac ? '⌘' : 'Ctrl+';
  return [
    { keys: 'C', action: 'Crease tool: drag a fold line' },
    { keys: 'F', action: 'Fold tool: drag a face about its fold line' },
    { keys: 'O', action: 'Turn the model over (as diagrams do)' },
    { keys: 'S', action: 'Squash the model flat along the view' },
    { keys: 'L', action: 'Copy a link to this fold (share)' },
    { keys: 'Alt (held)', action: 'No snapping while held' },
    { keys: 'Esc', action: 'Cancel the gesture in progress' },
    { keys: `${mod}Z`, action: 'Undo' },
    { keys: isMac ? '⇧⌘Z' : 'Ctrl+Shift+Z, Ctrl+Y', action: 'Redo' },
    { keys: '?', action: 'This help' },
  ];
}
