// Start-up (issue 4): a loading indicator with progress, and a clear message instead of a blank
// page when the browser lacks WebAssembly or WebGL.
import { expect, test } from '@playwright/test';
import { snap } from './game_helpers';

test.use({ viewport: { width: 480, height: 300 } });

test('a loading indicator shows progress while the core loads, then goes away', async ({ page }) => {
  // Hold the wasm back until the indicator has been seen (the page preloads it from its head, so
  // a fixed delay can be over before the page's script shows anything).
  let release: () => void = () => {};
  const held = new Promise<void>((r) => (release = r));
  await page.route('**/*.wasm', async (route) => {
    await held;
    await route.continue();
  });
  await page.goto('/?mode=simulation&scene=test-feed');
  const loading = page.locator('#loading');
  await expect(loading).toBeVisible();
  await expect(loading).toContainText(/Loading/);
  await expect(loading).toContainText(/%/);
  release();
  await expect(loading).toBeHidden({ timeout: 45_000 });
  expect((await snap(page)).error).toBeNull();
});

test('without WebAssembly the page says so instead of staying blank', async ({ page }) => {
  await page.addInitScript(() => {
    // @ts-expect-error: removing the global on purpose
    delete window.WebAssembly;
  });
  await page.goto('/?mode=game');
  await expect(page.getByText(/cannot run WebAssembly/)).toBeVisible();
  await expect(page.getByText(/Phago cannot start/)).toBeVisible();
  expect((await snap(page)).error).toMatch(/WebAssembly/);
});

test('without WebGL the page says so instead of staying blank', async ({ page }) => {
  await page.addInitScript(() => {
    // eslint-disable-next-line @typescript-eslint/unbound-method -- called below with .call(this)
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      if (/webgl/i.test(type)) return null;
      return (original as (...a: unknown[]) => unknown).call(this, type, ...rest);
    } as typeof original;
  });
  await page.goto('/?mode=game');
  await expect(page.getByText(/WebGL/).first()).toBeVisible({ timeout: 30_000 });
  await expect(page.getByText(/Phago cannot start/)).toBeVisible();
  expect((await snap(page)).error).toMatch(/WebGL/);
});

test('the start screen shows before the physics core has arrived, and a mode chosen then starts once it has', async ({ page }) => {
  // Hold the wasm back until the choice is made: the start screen must not wait for it.
  let release: () => void = () => {};
  const held = new Promise<void>((r) => (release = r));
  let wasmServed = false;
  await page.route('**/*.wasm', async (route) => {
    await held;
    wasmServed = true;
    await route.continue();
  });
  await page.goto('/?seed=1&scene=test-feed');
  await expect(page.locator('#start-game')).toBeVisible();
  await expect(page.locator('#loading')).toBeHidden();
  expect(wasmServed).toBe(false);
  await page.locator('#start-game').click();
  release();
  await expect.poll(async () => (await snap(page)).state, { timeout: 45_000 }).toBe('playing');
  const s = await snap(page);
  expect(s.mode).toBe('game');
  expect(s.error).toBeNull();
  // The renderer's images were drawn off the main thread.
  const scripts = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name));
  expect(scripts.some((n) => /texture_worker-[^/]*\.js$/.test(n))).toBe(true);
});
