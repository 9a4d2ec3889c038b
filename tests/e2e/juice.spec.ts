// Game feel (issue 15, docs/game.md "Juice"): the score pulses when points arrive, a vignette
// tightens over the last ten seconds and stays at its tightest when the round ends; with reduced
// motion (or the effects setting off) neither shows. Short rounds on the small test dish
// (tests/scenes/test-feed.json), as in game.spec.ts.
import { expect, test } from '@playwright/test';
import { holdKey, openAt, pastNearestAgar, snap, steer, until } from './game_helpers';
import { edgeAndMiddleLuminance } from './png';

test.use({ viewport: { width: 640, height: 400 } });

test('the score pulses on a gain, the vignette tightens in the last seconds and holds at the end', async ({ page }, testInfo) => {
  await openAt(page, '/?mode=game&scene=test-feed&timeLimit=14&seed=3');
  const vignette = page.locator('#hud-vignette');
  await expect(vignette, 'no vignette while more than ten seconds are left').toBeHidden();
  await steer(page, pastNearestAgar, (s) => s.absorbed.agar >= 1 || s.state === 'over', 60_000, 'absorbing agar');
  await page.screenshot({ path: testInfo.outputPath('swallow-glow.png') });
  await holdKey(page, 'q', (s) => s.score > 0 || s.state === 'over', 45_000, 'consuming agar');
  expect((await snap(page)).score).toBeGreaterThan(0);
  await expect(page.locator('#hud-game .hud-scorebox'), 'the score pulses on a gain').toHaveAttribute('data-pulses', /^[1-9]/);
  await page.screenshot({ path: testInfo.outputPath('score-pulse.png') });

  const late = await until(page, (s) => s.state === 'over' || (s.timeLeft ?? 99) < 4, null, 60_000, 'last seconds');
  if (late.state !== 'over') {
    await expect(vignette).toBeVisible();
    const amount = Number(await vignette.getAttribute('data-amount'));
    expect(amount).toBeGreaterThan(0.2);
    expect(amount).toBeLessThan(1);
    await page.screenshot({ path: testInfo.outputPath('vignette-late.png') });
  }
  await until(page, (s) => s.state === 'over', null, 60_000, 'round over');
  await expect(vignette, 'the end is felt: the vignette at its tightest').toHaveAttribute('data-amount', '1.000');
  await expect(page.locator('#game-over')).toBeVisible();
  await page.screenshot({ path: testInfo.outputPath('vignette-end.png') });
});

// The bot rounds found the old vignette too subtle: it darkened only the corners, and under 0.1 for
// the first four of its ten seconds. Now it darkens the sides from the first second, beats with
// the tick, and leaves the middle of the picture as it was. The player stays still, so the picture
// at 12 s and 2 s before the end differs by the vignette alone.
test('the last ten seconds are felt: the sides darken and beat, the middle stays clear', async ({ page }, testInfo) => {
  await openAt(page, '/?mode=game&scene=test-feed&timeLimit=14&seed=3');
  const vignette = page.locator('#hud-vignette');
  await until(page, (s) => (s.timeLeft ?? 99) <= 12.2, null, 60_000, '12 s left');
  await expect(vignette).toBeHidden();
  const early = await page.screenshot({ path: testInfo.outputPath('t-12.png') });
  await until(page, (s) => (s.timeLeft ?? 99) < 9.5, null, 60_000, 'into the last ten seconds');
  const onset = Number(await vignette.getAttribute('data-amount'));
  expect(onset, 'felt at once, not only in the final seconds').toBeGreaterThanOrEqual(0.3);
  // A beat: the vignette and the clock throb as the clock passes a whole second.
  await page.waitForFunction(() => Number(document.getElementById('hud-vignette')?.dataset.beat) > 0.05, null, {
    timeout: 30_000,
    polling: 'raf',
  });
  await until(page, (s) => (s.timeLeft ?? 99) < 2.2, null, 60_000, '2 s left');
  const late = await page.screenshot({ path: testInfo.outputPath('t-2.png') });
  const before = edgeAndMiddleLuminance(early),
    after = edgeAndMiddleLuminance(late);
  testInfo.annotations.push({ type: 'luminance', description: JSON.stringify({ before, after }) });
  expect(before.edges - after.edges, 'the sides darken markedly').toBeGreaterThan(40);
  expect(Math.abs(before.middle - after.middle), 'the middle of the picture is untouched').toBeLessThan(8);
  await until(page, (s) => s.state === 'over', null, 60_000, 'round over');
  await expect(vignette).toHaveAttribute('data-beat', '0.000');
});

for (const [what, settings] of [
  ['reduced motion', { reducedMotion: true }],
  ['the effects setting off', { effects: false }],
] as const) {
  test(`no pulse and no vignette with ${what}`, async ({ page }) => {
    await page.addInitScript((s) => localStorage.setItem('phago.settings.v1', JSON.stringify(s)), settings);
    await openAt(page, '/?mode=game&scene=test-feed&timeLimit=3&seed=3');
    await until(page, (s) => s.state === 'over', null, 60_000, 'round over');
    await expect(page.locator('#game-over')).toBeVisible();
    await expect(page.locator('#hud-vignette')).toBeHidden();
    await expect(page.locator('#hud-game .hud-scorebox')).not.toHaveAttribute('data-pulses', /.*/);
  });
}
