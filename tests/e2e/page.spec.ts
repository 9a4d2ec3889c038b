// The built page starts, draws a real picture and exposes the documented snapshot API.
import { expect, test } from '@playwright/test';
import { collectErrors, mainCanvas, snapshot, waitForRunning, waitFrames } from './helpers';
import { pixelStats } from './png';

test('the page loads and runs for a second with no console error or failed request', async ({ page }) => {
  const errors = collectErrors(page);
  await page.goto('/?mode=simulation');
  await waitForRunning(page);
  await waitFrames(page, 60);
  expect((await snapshot(page)).error).toBeNull();
  expect(errors).toEqual([]);
});

test('the canvas is not blank: its pixels vary like a microscope picture, not a flat fill', async ({ page }, testInfo) => {
  await page.goto('/?mode=simulation');
  await waitForRunning(page);
  await waitFrames(page, 30);
  const canvas = await mainCanvas(page);
  const box = (await canvas.boundingBox())!;
  expect(box.width).toBeGreaterThan(400);
  expect(box.height).toBeGreaterThan(250);
  const png = await canvas.screenshot({ path: testInfo.outputPath('canvas.png') });
  const stats = pixelStats(png);
  testInfo.annotations.push({ type: 'pixels', description: JSON.stringify(stats) });
  console.log(`canvas pixels: ${JSON.stringify(stats)}`);
  // A blank or cleared canvas has one colour; a debug view is mostly one flat background colour.
  // (The demo picture measures about: 190 colours, luminance deviation 37, top colour 9 %, 16/16 tiles.)
  expect(stats.distinctColors, 'distinct colours (5 bits per channel)').toBeGreaterThan(40);
  expect(stats.stdLuma, 'luminance standard deviation').toBeGreaterThan(8);
  expect(stats.dominantShare, 'share of the most common colour').toBeLessThan(0.5);
  // Detail across the picture, not one object on a flat fill.
  expect(stats.detailedTiles, 'tiles of a 4 x 4 grid with visible detail').toBeGreaterThanOrEqual(8);
  // Bright-field microscope: a light picture overall, neither black nor blown out.
  expect(stats.meanLuma).toBeGreaterThan(60);
  expect(stats.meanLuma).toBeLessThan(250);
});

test('the picture changes over time (the simulation is animated, not a still)', async ({ page }) => {
  await page.goto('/?mode=simulation');
  await waitForRunning(page);
  const canvas = await mainCanvas(page);
  const a = await canvas.screenshot();
  await waitFrames(page, 90);
  const b = await canvas.screenshot();
  expect(a.equals(b)).toBe(false);
});

test('the snapshot has every documented field with the right type', async ({ page }) => {
  await page.goto('/?mode=simulation');
  await waitForRunning(page, 2);
  const s = await snapshot(page);
  const isInt = (v: unknown) => typeof v === 'number' && Number.isInteger(v);
  const isNum = (v: unknown) => typeof v === 'number' && Number.isFinite(v);

  // Plain JSON: survives a round trip unchanged.
  expect(JSON.parse(JSON.stringify(s))).toEqual(s);

  expect(isInt(s.frame) && s.frame >= 2, `frame ${s.frame}`).toBe(true);
  expect(isNum(s.time) && s.time > 0, `time ${s.time}`).toBe(true);
  expect(typeof s.mode).toBe('string');
  expect(s.mode.length).toBeGreaterThan(0);

  expect(s.player).not.toBeNull();
  const p = s.player!;
  for (const k of ['x', 'y', 'area'] as const) expect(isNum(p[k]), `player.${k} = ${p[k]}`).toBe(true);
  expect(p.area).toBeGreaterThan(0);
  for (const k of ['particles', 'links'] as const) expect(isInt(p[k]) && p[k] > 0, `player.${k} = ${p[k]}`).toBe(true);

  for (const k of ['amoebas', 'platelets', 'agar', 'particles', 'bodies'] as const) {
    expect(isInt(s.counts[k]) && s.counts[k] >= 0, `counts.${k} = ${s.counts[k]}`).toBe(true);
  }
  expect(s.counts.amoebas).toBeGreaterThanOrEqual(1);
  expect(s.counts.particles).toBeGreaterThanOrEqual(p.particles);
  expect(s.counts.bodies).toBeGreaterThanOrEqual(p.links);

  expect(isInt(s.leaked) && s.leaked >= 0, `leaked ${s.leaked}`).toBe(true);
  for (const k of ['x', 'y', 'zoom'] as const) expect(isNum(s.camera[k]), `camera.${k} = ${s.camera[k]}`).toBe(true);
  expect(s.camera.zoom).toBeGreaterThan(0);
  expect(s.error).toBeNull();

  // Later snapshots advance.
  const later = await waitFrames(page, 10);
  expect(later.frame).toBeGreaterThan(s.frame);
  expect(later.time).toBeGreaterThan(s.time);
});

test('the demo scene builds what demo.json lists', async ({ page, request }) => {
  const scene = await (await request.get('/scenes/demo.json')).json();
  await page.goto('/?mode=simulation&scene=demo');
  const s = await waitForRunning(page);
  const listed = (key: string) => (scene[key] ?? []).reduce((n: number, g: { count?: number }) => n + (g.count ?? 1), 0);
  expect(s.counts.amoebas).toBe(listed('amoebas'));
  expect(s.counts.platelets).toBe(listed('platelets'));
  expect(s.counts.agar).toBe(listed('agar'));
});

test('a frame timestamp that goes backwards (a clock jump) neither stops the page nor moves the camera off the dish', async ({ page }) => {
  // Once the world has run a few frames, every timestamp is 100 s earlier than the real one.
  await page.addInitScript(() => {
    let shift = 0;
    const raf = window.requestAnimationFrame.bind(window);
    window.requestAnimationFrame = (cb) =>
      raf((t) => {
        if (shift === 0 && (window.phago?.snapshot?.().frame ?? 0) > 5) shift = 100_000;
        cb(t - shift);
      });
  });
  await page.goto('/?mode=simulation');
  await waitForRunning(page);
  await waitFrames(page, 40);
  const s = await snapshot(page);
  expect(s.error).toBeNull();
  expect([s.camera.x, s.camera.y, s.camera.zoom].every(Number.isFinite)).toBe(true);
  expect(s.camera.zoom).toBeGreaterThan(0);
});
