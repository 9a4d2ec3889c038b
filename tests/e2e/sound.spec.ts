// Sound in the real browser: no audio context before a user gesture, one running after a click,
// M and the HUD's speaker button mute, reduced motion does not silence it, and a browser without
// Web Audio still plays; a real round schedules the sounds of what happens in it.
import { expect, test, type Page } from '@playwright/test';
import { canvasBox, holdKey, openAt, pastNearestAgar, steer, until } from './game_helpers';
import { collectErrors, mainCanvas, snapshot, waitForRunning, waitSimSeconds } from './helpers';

/** Counts AudioContext constructions on the page (window.__audioContexts). */
async function countContexts(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const Real = window.AudioContext;
    const w = window as unknown as { __audioContexts: number };
    w.__audioContexts = 0;
    window.AudioContext = class extends Real {
      constructor(options?: AudioContextOptions) {
        super(options);
        w.__audioContexts++;
      }
    };
  });
}

const contexts = (page: Page) => page.evaluate(() => (window as unknown as { __audioContexts: number }).__audioContexts);
const audio = (page: Page) => page.evaluate(() => window.phago!.stats()!);

test('no audio context exists before a gesture; a click starts one that runs, even with reduced motion', async ({ page }) => {
  const errors = collectErrors(page);
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await countContexts(page);
  await page.goto('/?mode=game');
  await waitForRunning(page, 30);
  expect(await contexts(page)).toBe(0);
  expect((await audio(page)).audio).toBe('none');
  const canvas = await mainCanvas(page);
  await canvas.click({ position: { x: 40, y: 40 } });
  await expect.poll(async () => (await audio(page)).audio, { timeout: 5000 }).toBe('running');
  await canvas.click({ position: { x: 60, y: 60 } });
  expect(await contexts(page), 'one context per instance').toBe(1);
  expect(errors).toEqual([]);
});

test('M mutes and unmutes, the speaker button shows it and toggles it, and the setting is remembered', async ({ page }) => {
  await page.goto('/?mode=game');
  await waitForRunning(page, 10);
  const button = page.getByRole('button', { name: /mute sound/i });
  await expect(button).toBeVisible();
  await expect(button).toHaveAttribute('aria-pressed', 'false');
  await page.keyboard.press('m');
  expect((await audio(page)).muted).toBe(true);
  await expect(button).toHaveAttribute('aria-pressed', 'true');
  await page.screenshot({ path: 'test-results/sound-muted-hud.png' });
  await page.keyboard.press('m');
  expect((await audio(page)).muted).toBe(false);
  await button.click();
  expect((await audio(page)).muted).toBe(true);
  await expect(button).toHaveAttribute('aria-pressed', 'true');
  // The pointer press on the button was a gesture: the context exists (and stays muted).
  expect((await audio(page)).audio).toBe('running');
  await page.reload();
  await waitForRunning(page, 5);
  expect((await audio(page)).muted, 'mute is remembered like the other settings').toBe(true);
});

test('without Web Audio the page still plays, with no errors', async ({ page }) => {
  const errors = collectErrors(page);
  await page.addInitScript(() => {
    delete (window as unknown as { AudioContext?: unknown }).AudioContext;
    delete (window as unknown as { webkitAudioContext?: unknown }).webkitAudioContext;
  });
  await page.goto('/?mode=game');
  await waitForRunning(page, 10);
  const canvas = await mainCanvas(page);
  const box = (await canvas.boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.8, box.y + box.height / 2);
  await page.mouse.down();
  await page.keyboard.press('m');
  await waitSimSeconds(page, 1.5);
  await page.mouse.up();
  expect((await audio(page)).audio).toBe('unavailable');
  const s = await snapshot(page);
  expect(s.error).toBeNull();
  expect(s.state).toBe('playing');
  expect(errors).toEqual([]);
});

test('a real round sounds: contact and the agar swallow, the digest tone while Q is held, the score, ten last-second ticks, the end', async ({ page }) => {
  test.setTimeout(120_000);
  await page.setViewportSize({ width: 640, height: 400 });
  // 20 s: the ticks of the last 10 s all come after the gesture (before it nothing can sound).
  const s0 = await openAt(page, '/?mode=game&scene=test-feed&timeLimit=20');
  expect(s0.score).toBe(0);
  const box = await canvasBox(page);
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2); // the gesture
  await expect.poll(async () => (await audio(page)).audio, { timeout: 5000 }).toBe('running');
  await steer(page, pastNearestAgar, (s) => s.absorbed.agar >= 1 || s.state === 'over', 60_000, 'absorbing agar');
  await holdKey(page, 'q', (s) => s.consumed.agar >= 1 || s.state === 'over', 45_000, 'consuming agar');
  const over = await until(page, (s) => s.state === 'over', null, 60_000, 'round over');
  expect(over.consumed.agar, 'the round ate agar (else the cues below are not reached)').toBeGreaterThanOrEqual(1);
  const sounds = (await audio(page)).sounds;
  expect(sounds).toMatchObject({ contact: expect.any(Number), swallowAgar: expect.any(Number), digest: expect.any(Number), score: expect.any(Number) });
  expect(sounds.swallowCell ?? 0, 'no paramecium was swallowed').toBe(0);
  expect(sounds.tick).toBe(10);
  expect(sounds.end).toBe(1);
});

test('?muted=1 starts muted over the saved setting; a bad ?muted= is an error naming the value', async ({ page }) => {
  await page.goto('/?mode=simulation&muted=1');
  await waitForRunning(page, 3);
  expect((await audio(page)).muted).toBe(true);
  await page.goto('/?mode=simulation&muted=loud');
  await page.waitForFunction(() => !!window.phago?.snapshot().error, null, { timeout: 30_000 });
  expect((await snapshot(page)).error).toContain('muted="loud"');
  await expect(page.locator('#error')).toContainText('muted');
});
