import { describe, expect, it } from 'vitest';
import { historyCommandFor, isMacPlatform, shortcutFor } from '../../../web/tools/shortcuts';

describe('history keys', () => {
  it('maps Ctrl+Z, Ctrl+Shift+Z and Ctrl+Y elsewhere, and Cmd on macOS', () => {
    expect(historyCommandFor({ key: 'z', ctrlKey: true }, false)).toBe('undo');
    expect(historyCommandFor({ key: 'Z', ctrlKey: true, shiftKey: true }, false)).toBe('redo');
    expect(historyCommandFor({ key: 'y', ctrlKey: true }, false)).toBe('redo');
    expect(historyCommandFor({ key: 'z', metaKey: true }, true)).toBe('undo');
    expect(historyCommandFor({ key: 'z', metaKey: true, shiftKey: true }, true)).toBe('redo');
  });

  it('ignores the wrong modifier for the platform, plain letters and Alt chords', () => {
    expect(historyCommandFor({ key: 'z', metaKey: true }, false)).toBeNull();
    expect(historyCommandFor({ key: 'z', ctrlKey: true }, true)).toBeNull();
    expect(historyCommandFor({ key: 'y', metaKey: true }, true)).toBeNull();
    expect(historyCommandFor({ key: 'z' }, false)).toBeNull();
    expect(historyCommandFor({ key: 'z', ctrlKey: true, altKey: true }, false)).toBeNull();
    expect(historyCommandFor({ key: 'x', ctrlKey: true }, false)).toBeNull();
  });

  it('recognises the Z key by its code on layouts where it types another letter', () => {
    expect(historyCommandFor({ key: 'я', code: 'KeyZ', ctrlKey: true }, false)).toBe('undo');
    // A Latin layout with Y and Z swapped (German): the key's letter wins.
    expect(historyCommandFor({ key: 'z', code: 'KeyY', ctrlKey: true }, false)).toBe('undo');
  });

  it('knows macOS from navigator', () => {
    expect(isMacPlatform({ platform: 'MacIntel' })).toBe(true);
    expect(isMacPlatform({ platform: 'Linux x86_64' })).toBe(false);
    expect(isMacPlatform({ userAgent: 'Mozilla/5.0 (iPad; CPU OS 17_0 like Mac OS X)' })).toBe(true);
  });
});

describe('shortcuts', () => {
  it('maps the tool keys, squash and help, and passes history chords through', () => {
    expect(shortcutFor({ key: 'c' }, false)).toBe('tool.crease');
    expect(shortcutFor({ key: 'F', shiftKey: true }, false)).toBe('tool.fold');
    expect(shortcutFor({ key: 's' }, false)).toBe('squash');
    expect(shortcutFor({ key: '?', shiftKey: true }, false)).toBe('help');
    expect(shortcutFor({ key: 'z', ctrlKey: true }, false)).toBe('undo');
    expect(shortcutFor({ key: 'c', ctrlKey: true }, false)).toBeNull(); // copy, not the crease tool
    expect(shortcutFor({ key: 'Escape' }, false)).toBeNull();
  });

  it('maps Home, alone, to the view from above', () => {
    expect(shortcutFor({ key: 'Home' }, false)).toBe('reset-view');
    expect(shortcutFor({ key: 'Home', shiftKey: true }, true)).toBe('reset-view');
    expect(shortcutFor({ key: 'Home', ctrlKey: true }, false)).toBeNull();
    expect(shortcutFor({ key: 'Home', altKey: true }, false)).toBeNull();
  });
});
