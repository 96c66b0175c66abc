import { defineConfig, devices } from '@playwright/test';
import { CHROMIUM, CHROMIUM_ARGS } from './tests/chromium';
import { BUILD_URL, DEV_PORT, DEV_URL, PREVIEW_BASE, PREVIEW_PORT } from './tests/e2e/servers';

// End-to-end tests in headless Chromium (Debian's package: Playwright's own browser download
// does not work here). Every spec runs against the production build served from a sub-path (the
// way a course page hosts it, and where wasm-in-worker failures show); the dev server that
// `npm start` runs gets the specs that open the app, draw it, switch modes and fetch the site's
// files (DEV_SPECS). Running every spec twice doubled the suite's time for little: a page opens
// in 6-8 s in software rendering on two cores (about 1.5 s of it waiting on shader links). For
// the same reason the checks of a spec that need the same page are the steps of one test on one
// page (helpers.ts: step, undoAll; the list reporter prints each step with its time); a check
// that needs a page of its own (a URL of its own, another viewport or device) is a test of its
// own: 29 tests in all, 27 of them on the build.
// The tests' own production build, apart from the user's dist/ (and ignored by git).
const E2E_DIST = '../node_modules/.cache/glide-e2e/dist';
/** The specs that also run against the dev server. */
const DEV_SPECS = /\/(modes|site)\.spec\.ts$/;

export default defineConfig({
  testDir: 'tests/e2e',
  // Software rendering shares two cores with the worker and the servers.
  workers: process.env.CI ? 1 : 2,
  fullyParallel: true,
  timeout: 60_000,
  expect: { timeout: 20_000 },
  retries: 0,
  forbidOnly: !!process.env.CI,
  // Each step of a test that checks several things on one page is listed with its time.
  reporter: [['list', { printSteps: true }]],
  outputDir: 'test-results',
  use: {
    ...devices['Desktop Chrome'],
    viewport: { width: 960, height: 600 },
    deviceScaleFactor: 1,
    // The gliding copy stays still unless a test plays it (stable pixels, less CPU).
    reducedMotion: 'reduce',
    launchOptions: { executablePath: CHROMIUM, args: CHROMIUM_ARGS },
    trace: 'retain-on-failure',
    screenshot: 'only-on-failure',
  },
  projects: [
    { name: 'dev', use: { baseURL: DEV_URL }, testMatch: DEV_SPECS },
    { name: 'build', use: { baseURL: BUILD_URL } },
  ],
  webServer: [
    {
      // --bypass-lock: Vite refuses a second dev server for the project otherwise (say, while
      // `npm start` runs).
      command: `npx vite --port ${DEV_PORT} --strictPort --bypass-lock`,
      url: DEV_URL,
      reuseExistingServer: false,
      timeout: 120_000,
      stdout: 'ignore',
      stderr: 'pipe',
    },
    {
      // The built site uses relative URLs (base './'); preview mounts it under a sub-path.
      command:
        `npx vite build --bypass-lock --logLevel warn --outDir ${E2E_DIST} && ` +
        `npx vite preview --bypass-lock --outDir ${E2E_DIST} --port ${PREVIEW_PORT} --strictPort --base ${PREVIEW_BASE}`,
      url: BUILD_URL,
      reuseExistingServer: false,
      timeout: 180_000,
      stdout: 'ignore',
      stderr: 'pipe',
    },
  ],
});
