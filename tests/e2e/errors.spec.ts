// Bad URL parameters and invalid scene data give a visible error that names the problem, and
// the page does not crash.
import { expect, test, type Page } from '@playwright/test';
import { visibleText } from './helpers';

async function expectVisibleError(page: Page, pattern: RegExp) {
  await expect(page.getByText(pattern).first()).toBeVisible({ timeout: 30_000 });
  // The snapshot API reports the same problem.
  const error = await page.waitForFunction(() => window.phago?.snapshot?.().error ?? null, null, { timeout: 10_000, polling: 100 });
  expect(String(await error.jsonValue())).toMatch(pattern);
}

test('an unknown ?scene= shows a visible error naming the scene', async ({ page }) => {
  const uncaught: string[] = [];
  page.on('pageerror', (e) => uncaught.push(e.message));
  await page.goto('/?scene=nonexistent');
  await expectVisibleError(page, /nonexistent/);
  expect(await visibleText(page)).toMatch(/scene/i);
  expect(uncaught).toEqual([]);
});

test('a scene with an invalid field shows a visible error naming the field and the reason', async ({ page }) => {
  const uncaught: string[] = [];
  page.on('pageerror', (e) => uncaught.push(e.message));
  await page.goto('/?scene=test-invalid');
  // tests/scenes/test-invalid.json has "count": -5 in platelets[0].
  await expectVisibleError(page, /platelets\[0\]\.count/);
  expect(await visibleText(page)).toMatch(/platelets\[0\]\.count\W+\w+/);
  expect(uncaught).toEqual([]);
});

test('a scene name with path characters is refused with a visible error', async ({ page }) => {
  await page.goto('/?scene=..%2Findex');
  await expectVisibleError(page, /scene/i);
});

test('a non-numeric ?seed= shows a visible error naming the seed', async ({ page }) => {
  const uncaught: string[] = [];
  page.on('pageerror', (e) => uncaught.push(e.message));
  await page.goto('/?seed=abc');
  await expectVisibleError(page, /seed/i);
  expect(await visibleText(page)).toContain('abc');
  expect(uncaught).toEqual([]);
});

test('a misspelt parameter gets a notice naming it and the known ones, and the page starts with the rest', async ({ page }, info) => {
  const uncaught: string[] = [];
  page.on('pageerror', (e) => uncaught.push(e.message));
  await page.goto('/?mode=game&seed=3&qualty=low');
  const notice = page.locator('#notice');
  await expect(notice).toBeVisible({ timeout: 30_000 });
  await expect(notice).toContainText('Unknown parameter ?qualty= (did you mean ?quality=?) ignored.');
  await expect(notice).toContainText('The parameters are scene, seed, mode, experiment, timeLimit, quality');
  await expect.poll(() => page.evaluate(() => window.phago!.snapshot().state), { timeout: 45_000 }).toBe('playing');
  const s = await page.evaluate(() => window.phago!.snapshot());
  expect({ mode: s.mode, seed: s.seed, error: s.error }).toEqual({ mode: 'game', seed: 3, error: null });
  expect(s.notice).toContain('?qualty=');
  await page.screenshot({ path: info.outputPath('unknown-parameter-notice.png') });
  // Over the start screen too (no mode).
  await page.goto('/?timelimit=30');
  await expect(notice).toContainText('?timelimit= (did you mean ?timeLimit=?)', { timeout: 30_000 });
  await expect(page.locator('#start-game')).toBeVisible();
  await page.screenshot({ path: info.outputPath('unknown-parameter-notice-start.png') });
  expect(uncaught).toEqual([]);
});

test('a bad parameter with no mode shows its error first: the start screen index.html holds is not painted before it', async ({ page }) => {
  // The app's entry held back: what shows then is index.html and its first script alone.
  let release: () => void = () => {};
  const held = new Promise<void>((r) => (release = r));
  await page.route(/\/assets\/main-[^/]*\.js$/, async (route) => {
    await held;
    await route.continue();
  });
  // (The first script blocks rendering, so nothing is painted before it has shown or hidden the start screen.)
  const startHidden = () => page.evaluate(() => document.getElementById('start')?.hidden ?? 'not parsed yet');
  await page.goto('/?seed=4', { waitUntil: 'commit' });
  await expect(page.locator('#start-game')).toBeVisible(); // a valid URL: the start screen, at once
  await page.goto('/?seed=abc', { waitUntil: 'commit' });
  await expect.poll(startHidden, { timeout: 20_000 }).toBe(true);
  release();
  await expectVisibleError(page, /seed/i);
  await expect(page.locator('#start')).toBeHidden();
});
