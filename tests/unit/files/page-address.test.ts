// The page's address is read once: the fragment is cleared as it is taken,
// so that a reload does not open the link again; a pasted link opens.

import { describe, expect, it } from 'vitest';
import { followPastedLinks, pageAddress } from '../../../web/files/page-address';

function fakeWindow(href: string) {
  const url = new URL(href);
  const listeners = new Map<string, () => void>();
  const win = {
    location: {
      get href() {
        return url.href;
      },
      get hash() {
        return url.hash;
      },
      get search() {
        return url.search;
      },
    },
    history: {
      state: null,
      replaceState: (_state: unknown, _title: string, next: string) => {
        url.href = next;
      },
    },
    addEventListener: (type: string, listener: () => void) => void listeners.set(type, listener),
  };
  const navigate = (fragment: string) => {
    url.hash = fragment;
    listeners.get('hashchange')?.();
  };
  return { win: win as unknown as Window, url, navigate };
}

describe('the page address', () => {
  it('takes the fragment once and clears it; ?model= stays', () => {
    const { win, url } = fakeWindow('https://tsuru.example/?model=cup#v1.abc');
    const address = pageAddress(win);
    expect(address.take()).toEqual({ fragment: '#v1.abc', model: 'cup' });
    expect(url.href).toBe('https://tsuru.example/?model=cup');
    expect(address.take()).toEqual({ fragment: null, model: 'cup' });
  });

  it('opens a link pasted into the address bar, asking first, and clears it', () => {
    const { win, url, navigate } = fakeWindow('https://tsuru.example/');
    const opened: [string, boolean | undefined][] = [];
    followPastedLinks(win, pageAddress(win), { openLink: async (link, options) => (opened.push([link, options?.ask]), true) });
    navigate('#v1.xyz');
    expect(opened).toEqual([['#v1.xyz', true]]);
    expect(url.href).toBe('https://tsuru.example/');
    navigate('');
    expect(opened).toHaveLength(1);
  });
});
