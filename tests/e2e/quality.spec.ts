// Quality levels in the page (issue 5): ?quality= applies a level of public/quality.json through
// the core's set_quality, a bad one shows a message and falls back, auto picks a level, the
// settings panel changes it at run time and remembers it, and stats() has the frame timings the
// bench reads.
import { expect, test } from '@playwright/test';
import { openAt, simSeconds, stats, until } from './game_helpers';

test.use({ viewport: { width: 480, height: 300 } });

test('?quality=low and ?quality=ultra apply their levels (ultra: two substeps, half the time step)', async ({ page, request }) => {
  const doc = await (await request.get('/quality.json')).json();
  const ultra = doc.levels.find((l: { name: string }) => l.name === 'ultra');

  let s = await openAt(page, '/?mode=simulation&scene=test-feed&quality=low');
  expect(s.quality).toBe('low');
  expect(s.qualityAuto).toBe(false);
  expect(s.substeps).toBe(1);
  const lowStep = s.timeStep;
  await simSeconds(page, 0.5);
  const st = (await stats(page))!;
  expect(st.quality).toBe('low');
  expect(st.stepMsPerStep).toBeGreaterThan(0);
  expect(st.firstFrameMs).toBeGreaterThan(0);

  s = await openAt(page, '/?mode=simulation&scene=test-feed&quality=ultra');
  expect(s.quality).toBe('ultra');
  expect(s.substeps).toBe(ultra.substeps);
  expect(s.timeStep).toBeCloseTo(lowStep / ultra.substeps, 6);
  // The per-frame cap is in simulated seconds: twice the steps per frame at half the step.
  const a = await simSeconds(page, 0.5);
  expect(a.leaked).toBe(0);
  expect((await stats(page))!.stepsPerFrame).toBeGreaterThan(1);
});

test('an unknown ?quality= shows a visible message and falls back to the default', async ({ page }) => {
  const s = await openAt(page, '/?mode=simulation&scene=test-feed&quality=extreme');
  await expect(page.locator('#notice')).toBeVisible();
  await expect(page.locator('#notice')).toContainText(/extreme/);
  await expect(page.locator('#notice')).toContainText(/low, medium, high, ultra, auto/);
  expect(s.notice).toMatch(/extreme/);
  expect(s.error).toBeNull();
  expect(s.quality).toBe('high');
  await simSeconds(page, 0.2); // and the page runs on
});

test('?quality=auto picks a level and reports it', async ({ page }) => {
  await openAt(page, '/?mode=simulation&scene=test-feed&quality=auto');
  const s = await simSeconds(page, 0.5);
  expect(s.qualityAuto).toBe(true);
  expect(['low', 'medium', 'high', 'ultra']).toContain(s.quality);
  expect((await stats(page))!.qualityAuto).toBe(true);
});

test('the settings panel changes the level at run time, keeps every object, and is remembered', async ({ page }) => {
  await openAt(page, '/?mode=simulation&scene=test-feed');
  const before = await simSeconds(page, 0.3);
  await page.keyboard.press('Escape');
  await page.getByRole('button', { name: 'Settings' }).click();
  const select = page.locator('#setting-quality');
  await expect(select).toBeVisible();
  await select.selectOption('medium');
  await page.locator('#setting-fps').check();
  await page.getByRole('button', { name: 'Done' }).click();
  await page.getByRole('button', { name: 'Resume' }).click();
  const after = await until(page, (s) => s.quality === 'medium' && s.state === 'playing', null, 10_000, 'medium applied');
  expect(after.counts.agar).toBe(before.counts.agar);
  expect(after.counts.rigidCells).toBe(before.counts.rigidCells);
  expect(after.counts.platelets).toBe(before.counts.platelets);
  await expect(page.locator('#fps')).toBeVisible();
  await expect(page.locator('#fps')).toContainText(/ms\/step/);

  await page.reload();
  const again = await openAt(page, '/?mode=simulation&scene=test-feed');
  expect(again.quality, 'remembered in localStorage').toBe('medium');
  await expect(page.locator('#fps')).toBeVisible();
  // F toggles the overlay.
  await page.keyboard.press('f');
  await expect(page.locator('#fps')).toBeHidden();
});

test('the view rectangle reaches the core: at medium only platelets near the view are full rings, at low none', async ({ page }) => {
  await openAt(page, '/?mode=simulation&scene=game&quality=medium');
  const s = await simSeconds(page, 0.2);
  expect(s.detail.fullPlatelets, 'platelets near the view in full detail').toBeGreaterThan(0);
  expect(s.detail.fullPlatelets, 'far platelets simplified').toBeLessThan(s.counts.platelets);
  await openAt(page, '/?mode=simulation&scene=game&quality=low');
  const low = await simSeconds(page, 0.2);
  expect(low.counts.platelets).toBe(s.counts.platelets);
  expect(low.detail.fullPlatelets, 'low quality: every platelet a disc').toBe(0);
  expect(low.error).toBeNull();
});
