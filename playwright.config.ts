import { defineConfig } from '@playwright/test';
// Debian's Chromium (Playwright's own builds cannot be downloaded here), with the flags the scripts use too.
import { chromiumArgs, chromiumPath } from './scripts/lib/browser.mjs';

/** TSURU_PREVIEW_PORT lets two checkouts on one machine test side by side. */
const previewPort = Number(process.env['TSURU_PREVIEW_PORT'] ?? 4173);

export default defineConfig({
  testDir: 'tests/e2e',
  // One browser at a time: WebGL renders in software (SwiftShader) on 2 cores.
  workers: 1,
  fullyParallel: false,
  retries: 0,
  timeout: 60_000,
  expect: { timeout: 20_000 },
  forbidOnly: Boolean(process.env['CI']),
  reporter: [['list'], ['json', { outputFile: 'test-results/e2e-results.json' }]],
  outputDir: 'test-results/e2e',
  use: {
    baseURL: `http://127.0.0.1:${previewPort}/`,
    viewport: { width: 1000, height: 700 },
    trace: 'retain-on-failure',
    launchOptions: {
      executablePath: chromiumPath,
      args: chromiumArgs,
    },
  },
  // The production build, served as a static host would, with the CSP header.
  // `npm test` builds dist/ first; `npm run test:e2e` builds it too.
  webServer: {
    command: `node node_modules/vite/bin/vite.js preview --port ${previewPort} --strictPort`,
    url: `http://127.0.0.1:${previewPort}/`,
    reuseExistingServer: !process.env['CI'],
    timeout: 60_000,
  },
});
