// The page's address as a way in: at start a share link in the fragment
// (`#v1.…`) or `?model=NAME` opens (after the autosaved fold is back, asking
// before it replaces it), and later a link pasted into the address bar of the
// open page (a same-document navigation) opens too. The fragment is read once
// and cleared, so that a reload shows the autosaved state, not the link again.

import type { Sequences, StartAddress } from '../sequence/sequences';

export interface PageAddress {
  /** The page's address now (location.href). */
  href(): string;
  /** Reads what the address asks for, and clears its fragment. */
  take(): StartAddress;
}

export function pageAddress(win: Window): PageAddress {
  const clearFragment = () => win.history.replaceState(win.history.state, '', win.location.href.replace(/#.*$/, ''));
  return {
    href: () => win.location.href,
    take: () => {
      const { hash, search } = win.location;
      const model = new URLSearchParams(search).get('model');
      if (hash.length <= 1) return { fragment: null, model };
      clearFragment();
      return { fragment: hash, model };
    },
  };
}

/** Opens links pasted into the address bar while the page is open. */
export function followPastedLinks(win: Window, address: PageAddress, sequences: Pick<Sequences, 'openLink'>): void {
  win.addEventListener('hashchange', () => {
    const { fragment } = address.take();
    if (fragment !== null) void sequences.openLink(fragment, { ask: true });
  });
}
