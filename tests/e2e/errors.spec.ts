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
