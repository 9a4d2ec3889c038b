// The swallow cue and the membrane ripple (issue 15, docs/game.md "Juice") in the real build: the
// player's cell swallows pellets in the lab (test-feed dish), the slide is paused on the first
// swallow and single-stepped. In each imaging mode the same paused world with and without the cue
// (reduced motion switches it off) differs round the swallow and nowhere else; the next cues spread
// and end in 0.8 s, after which nothing of them is drawn; with reduced motion or the effects setting
// off from the start no cue is drawn at all.
import { expect, test, type Page } from '@playwright/test';
import type { Snapshot } from '../../web/src/app/snapshot';
import { openAt, snap, until } from './game_helpers';
import { changedPixels } from './png';

test.use({ viewport: { width: 640, height: 400 } });

/** Opens the lab on the test dish and crawls right into the pellets until `ready(snapshot)`
 * holds, pausing in that very frame: the pause menu (Esc) is open and the lab's Step button
 * still steps; every panel is hidden from the screenshots. */
async function crawlAndPause(page: Page, url: string, ready: string): Promise<Snapshot> {
  await openAt(page, url);
  await page.keyboard.down('ArrowRight');
  await page.waitForFunction(
    (src) => {
      const s = window.phago!.snapshot();
      if (!(0, eval)(`(${src})`)(s)) return false;
      window.dispatchEvent(new KeyboardEvent('keydown', { code: 'Escape' }));
      return true;
    },
    ready,
    { polling: 'raf', timeout: 60_000 },
  );
  await page.keyboard.up('ArrowRight');
  const s = await until(page, (x) => x.state === 'paused', null, 20_000, 'lab paused');
  // The slide only: the lab's toolbar and panels lie over the view at this size.
  await page.addStyleTag({ content: 'body * { visibility: hidden !important } canvas { visibility: visible !important }' });
  return s;
}

async function step(page: Page, n: number): Promise<Snapshot> {
  const f = (await snap(page)).frame;
  await page.evaluate((k) => {
    for (let i = 0; i < k; i++) document.getElementById('lab-step')!.click();
  }, n);
  const s = await until(page, (x, want) => x.frame >= want, f + n, 20_000, `${n} steps`);
  await page.waitForTimeout(250); // the frame that draws it
  return s;
}

/** Turns reduced motion on or off in the settings (which switches the juice off or on), opened
 * from the pause menu and closed back to it, the world still paused; then waits for a frame that
 * shows it. */
async function setReducedMotion(page: Page, on: boolean): Promise<void> {
  await page.evaluate(() => document.getElementById('pause-settings')!.click());
  // The settings panel is loaded when first opened (web/src/ui/lazy_panel.ts).
  await page.waitForSelector('#setting-reduced-motion', { state: 'attached' });
  await page.evaluate((want) => {
    const box = document.getElementById('setting-reduced-motion') as HTMLInputElement;
    if (box.checked !== want) box.click();
    document.getElementById('settings-close')!.click();
  }, on);
  await page.waitForTimeout(400);
}

for (const optics of ['brightfield', 'phase', 'darkfield', 'dic'] as const) {
  test(`a swallow shows a spreading ring round the swallow point in ${optics}, only while it runs`, async ({ page }, testInfo) => {
    test.setTimeout(120_000);
    const s0 = await crawlAndPause(page, `/?mode=lab&scene=test-feed&seed=3&optics=${optics}`, '(s) => s.swallowCues.length > 0');
    expect(s0.absorbed.agar, 'the cue marks a pellet swallowed').toBeGreaterThanOrEqual(1);
    // Let the ring grow to full strength (it peaks after 0.064 s), then compare the same paused
    // world with the cue and without it (reduced motion switches it off).
    let s1 = s0;
    for (let k = 0; k < 8 && !(s1.swallowCues[0]!.alpha > 0.5); k++) s1 = await step(page, 1);
    const cue = s1.swallowCues[0]!;
    expect(cue.alpha).toBeGreaterThan(0.5);
    // The cue's reach on screen (the canvas fills the page): its largest ring, that of a pellet
    // 0.75 units across at most, is 1.8 × 0.75 + 2.4 = 3.75 units; the other pellets swallowed
    // with it lie within 2 units.
    const zoom = s1.camera.zoom,
      half = Math.ceil(6 * zoom);
    const cx = 320 + (cue.x - s1.camera.x) * zoom,
      cy = 200 - (cue.y - s1.camera.y) * zoom;
    const region = { x: Math.round(cx - half), y: Math.round(cy - half), w: 2 * half, h: 2 * half };
    const area = region.w * region.h,
      rest = 640 * 400 - area;
    expect(region.x > 0 && region.y > 0 && region.x + region.w < 640 && region.y + region.h < 400, 'the swallow in view').toBe(true);
    const withCue = await page.screenshot({ path: testInfo.outputPath(`${optics}-during.png`) });
    await setReducedMotion(page, true);
    expect((await snap(page)).swallowCues, 'reduced motion: no cue').toEqual([]);
    const without = await page.screenshot({ path: testInfo.outputPath(`${optics}-during-without.png`) });
    const cueOnly = changedPixels(withCue, without, region); // the paused view holds still, grain included
    await setReducedMotion(page, false);
    let s = await snap(page);
    expect(s.state).toBe('paused');

    // The next pellets' cues run their whole course, growing; then nothing is left of them.
    for (let k = 0; k < 8 && s.swallowCues.length === 0; k++) s = await step(page, 4);
    expect(s.swallowCues.length, 'another pellet swallowed, another cue').toBeGreaterThan(0);
    const r0 = s.swallowCues.at(-1)!.radius;
    s = await step(page, 12);
    expect(s.swallowCues.at(-1)!.radius, 'the ring spreads').toBeGreaterThan(r0);
    s = await step(page, 60);
    expect(s.swallowCues, 'over after 0.8 s of the slide').toEqual([]);
    const after = await page.screenshot({ path: testInfo.outputPath(`${optics}-after.png`) });
    await setReducedMotion(page, true);
    const afterOff = changedPixels(after, await page.screenshot(), region);
    console.log(
      `${optics}: pixels the cue changes round the swallow ${cueOnly.inside} of ${area}, elsewhere ${cueOnly.outside}; after it ${afterOff.inside}, ${afterOff.outside}`,
    );
    // Reduced motion also stills the nucleus's writhing and the cilia (their poses at a frozen
    // time differ), so away from the swallow the two switches change the same pixels; the cue's
    // own pixels are the ones round the swallow that change only while it runs.
    expect(cueOnly.inside, 'the ring shows round the swallow').toBeGreaterThan(0.015 * area);
    expect(afterOff.inside, 'nothing is left of it once it is over').toBeLessThan(0.001 * area);
    expect(cueOnly.outside, 'and it changes nothing elsewhere').toBeLessThan(afterOff.outside * 1.2 + 0.0005 * rest);
  });
}

for (const [what, settings] of [
  ['reduced motion', { reducedMotion: true }],
  ['the effects setting off', { effects: false }],
] as const) {
  test(`no swallow cue with ${what}`, async ({ page }) => {
    test.setTimeout(120_000);
    await page.addInitScript((s) => localStorage.setItem('phago.settings.v1', JSON.stringify(s)), settings);
    await crawlAndPause(page, '/?mode=lab&scene=test-feed&seed=3', '(s) => s.absorbed.agar >= 1');
    for (let k = 0; k < 6; k++) expect((await step(page, 8)).swallowCues).toEqual([]);
    expect((await snap(page)).absorbed.agar).toBeGreaterThanOrEqual(1);
  });
}
