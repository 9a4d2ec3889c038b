// Shared helpers for the end-to-end tests. The page's inspection API is documented in
// docs/snapshot.md: window.phago.snapshot() returns plain JSON describing the current frame.
import { expect, type Page } from '@playwright/test';
import type { Snapshot } from '../../web/src/app/snapshot';

/** Console errors and uncaught page errors seen since the page was created. */
export function collectErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error') errors.push(`console.error: ${msg.text()}`);
  });
  page.on('pageerror', (err) => errors.push(`uncaught: ${err.message}`));
  page.on('requestfailed', (req) => errors.push(`request failed: ${req.url()} (${req.failure()?.errorText})`));
  page.on('response', (res) => {
    if (res.status() >= 400) errors.push(`HTTP ${res.status()}: ${res.url()}`);
  });
  return errors;
}

export async function snapshot(page: Page): Promise<Snapshot> {
  return page.evaluate(() => window.phago!.snapshot());
}

/** Waits until window.phago exists and the simulation has stepped at least `minFrame` frames. */
export async function waitForRunning(page: Page, minFrame = 1, timeout = 45_000): Promise<Snapshot> {
  await page.waitForFunction(
    (min) => {
      const s = window.phago?.snapshot?.();
      if (s?.error) throw new Error(`page reports an error: ${s.error}`);
      return !!s && s.frame >= min;
    },
    minFrame,
    { timeout, polling: 100 },
  );
  return snapshot(page);
}

/** Waits until the simulation has advanced `frames` more frames than it had now. */
export async function waitFrames(page: Page, frames: number, timeout = 45_000): Promise<Snapshot> {
  const start = (await snapshot(page)).frame;
  return waitForRunning(page, start + frames, timeout);
}

/** Waits until at least `seconds` of simulated time have passed since now. */
export async function waitSimSeconds(page: Page, seconds: number, timeout = 60_000): Promise<Snapshot> {
  const start = (await snapshot(page)).time;
  await page.waitForFunction(([t0, dt]) => window.phago!.snapshot().time >= t0 + dt, [start, seconds] as const, { timeout, polling: 100 });
  return snapshot(page);
}

/** The main (largest visible) canvas of the page. */
export async function mainCanvas(page: Page) {
  const canvas = page.locator('canvas').first();
  await expect(canvas).toBeVisible();
  return canvas;
}

/** Where a world point appears on screen, assuming the camera centres (camera.x, camera.y) in the
 * canvas with `zoom` CSS pixels per world unit and world y up. Only used to place the cursor
 * "to the right of" the cell, so the exact scale does not matter. */
export async function screenOf(page: Page, worldX: number, worldY: number) {
  const box = (await (await mainCanvas(page)).boundingBox())!;
  const s = await snapshot(page);
  return {
    x: box.x + box.width / 2 + (worldX - s.camera.x) * s.camera.zoom,
    y: box.y + box.height / 2 - (worldY - s.camera.y) * s.camera.zoom,
    box,
  };
}

/** Visible text of the page, for error messages. */
export async function visibleText(page: Page): Promise<string> {
  return page.locator('body').innerText();
}
