// `npm run gallery`: folds the gallery's models in the page, by mouse, and
// writes public/gallery/NAME.json (scripts/gallery/make.spec.ts). The same
// Chromium, viewport and production build as the end-to-end tests
// (../../playwright.config.ts), on a port of its own so that it can run
// beside them.

import { defineConfig } from '@playwright/test';
import { chromiumArgs, chromiumPath } from '../lib/browser.mjs';

const previewPort = Number(process.env['TSURU_PREVIEW_PORT'] ?? 4302);

export default defineConfig({
  testDir: '.',
  testMatch: 'make.spec.ts',
  workers: 1,
  fullyParallel: false,
  retries: 0,
  timeout: 300_000,
  expect: { timeout: 20_000 },
  reporter: [['list']],
  outputDir: '../../test-results/gallery',
  use: {
    baseURL: `http://127.0.0.1:${previewPort}/`,
    viewport: { width: 1000, height: 700 },
    trace: 'retain-on-failure',
    launchOptions: {
      executablePath: chromiumPath,
      args: chromiumArgs,
    },
  },
  webServer: {
    command: `node node_modules/vite/bin/vite.js preview --port ${previewPort} --strictPort`,
    cwd: '../..',
    url: `http://127.0.0.1:${previewPort}/`,
    reuseExistingServer: !process.env['CI'],
    timeout: 60_000,
  },
});
