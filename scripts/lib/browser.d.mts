// Types of browser.mjs, for the Playwright configs (TypeScript) that share its flags.
import type { Browser } from '@playwright/test';

export const chromiumPath: string;
export const chromiumArgs: string[];
export function startPreview(): Promise<{ url: string; close: () => Promise<void> }>;
export function launchChromium(): Promise<Browser>;
