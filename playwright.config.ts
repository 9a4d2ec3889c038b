// End-to-end tests in Debian's Chromium (/usr/bin/chromium) against the built site (dist/).
// Playwright owns the `vite preview` server; nothing here downloads a browser.
// WebGL runs on SwiftShader (software), so timeouts allow for a slow 2-core machine.
import { defineConfig } from '@playwright/test';

const port = Number(process.env.PHAGO_E2E_PORT || 4173);
const baseURL = `http://127.0.0.1:${port}`;

export default defineConfig({
  testDir: 'tests/e2e',
  outputDir: 'test-results',
  fullyParallel: false,
  workers: 1,
  retries: 0,
  forbidOnly: true,
  timeout: 90_000,
  expect: { timeout: 20_000 },
  reporter: [['list']],
  use: {
    baseURL,
    browserName: 'chromium',
    headless: true,
    // Small enough that SwiftShader (software WebGL) keeps a few frames a second on 2 cores.
    viewport: { width: 800, height: 500 },
    screenshot: 'only-on-failure',
    trace: 'off',
    video: 'off',
    actionTimeout: 15_000,
    navigationTimeout: 45_000,
    launchOptions: {
      executablePath: '/usr/bin/chromium',
      args: ['--disable-gpu', '--enable-unsafe-swiftshader'],
    },
  },
  webServer: {
    command: `node node_modules/vite/bin/vite.js preview --host 127.0.0.1 --port ${port} --strictPort --bypass-lock`,
    url: `${baseURL}/`,
    // The preview server also serves the test fixtures of tests/scenes/ as /scenes/<name>.json.
    env: { PHAGO_TEST_SCENES: '1' },
    reuseExistingServer: false,
    timeout: 60_000,
    stdout: 'ignore',
    stderr: 'pipe',
  },
});
