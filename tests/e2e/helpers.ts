// Shared helpers for the end-to-end tests. The page's inspection API is documented in
// docs/snapshot.md: window.phago.snapshot() returns plain JSON describing the current frame.
import { expect, type Page } from '@playwright/test';

export interface Snapshot {
  frame: number;
  time: number;
  mode: string;
  player: { x: number; y: number; area: number; particles: number; links: number } | null;
  counts: { amoebas: number; platelets: number; agar: number; particles: number; bodies: number };
  leaked: number;
  camera: { x: number; y: number; zoom: number };
  error: string | null;
}

declare global {
  interface Window {
    phago?: { snapshot(): Snapshot };
  }
}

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
  await page.waitForFunction(
    ([t0, dt]) => window.phago!.snapshot().time >= t0 + dt,
    [start, seconds] as const,
    { timeout, polling: 100 },
  );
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

export interface PixelStats {
  width: number;
  height: number;
  meanLuma: number;
  stdLuma: number;
  distinctColors: number;
  dominantShare: number;
  /** Of a 4 x 4 grid of tiles, how many have a luminance standard deviation above 3. */
  detailedTiles: number;
}

/** Decodes a PNG screenshot inside the page (no image library needed in Node) and measures how
 * uniform it is: luminance spread, distinct colours (quantised to 5 bits per channel) and the share
 * of the most common colour. */
export async function pixelStats(page: Page, png: Buffer): Promise<PixelStats> {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.naturalWidth;
    c.height = img.naturalHeight;
    const ctx = c.getContext('2d')!;
    ctx.drawImage(img, 0, 0);
    const { data } = ctx.getImageData(0, 0, c.width, c.height);
    const n = c.width * c.height;
    const hist = new Map<number, number>();
    let sum = 0;
    let sum2 = 0;
    for (let i = 0; i < data.length; i += 4) {
      const r = data[i], g = data[i + 1], b = data[i + 2];
      const l = 0.2126 * r + 0.7152 * g + 0.0722 * b;
      sum += l;
      sum2 += l * l;
      const key = ((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3);
      hist.set(key, (hist.get(key) ?? 0) + 1);
    }
    const mean = sum / n;
    let top = 0;
    for (const v of hist.values()) top = Math.max(top, v);
    let detailedTiles = 0;
    for (let ty = 0; ty < 4; ty++) {
      for (let tx = 0; tx < 4; tx++) {
        let ts = 0, ts2 = 0, tn = 0;
        for (let y = Math.floor((ty * c.height) / 4); y < Math.floor(((ty + 1) * c.height) / 4); y++) {
          for (let x = Math.floor((tx * c.width) / 4); x < Math.floor(((tx + 1) * c.width) / 4); x++) {
            const i = (y * c.width + x) * 4;
            const l = 0.2126 * data[i] + 0.7152 * data[i + 1] + 0.0722 * data[i + 2];
            ts += l;
            ts2 += l * l;
            tn++;
          }
        }
        const tm = ts / Math.max(1, tn);
        if (Math.sqrt(Math.max(0, ts2 / Math.max(1, tn) - tm * tm)) > 3) detailedTiles++;
      }
    }
    return {
      detailedTiles,
      width: c.width,
      height: c.height,
      meanLuma: mean,
      stdLuma: Math.sqrt(Math.max(0, sum2 / n - mean * mean)),
      distinctColors: hist.size,
      dominantShare: top / n,
    };
  }, png.toString('base64'));
}

/** Fraction of pixels whose colour differs noticeably between two same-sized PNG screenshots. */
export async function pixelDifference(page: Page, a: Buffer, b: Buffer, threshold = 24): Promise<number> {
  return page.evaluate(
    async ([a64, b64, thr]) => {
      const load = async (s: string) => {
        const img = new Image();
        img.src = `data:image/png;base64,${s}`;
        await img.decode();
        const c = document.createElement('canvas');
        c.width = img.naturalWidth;
        c.height = img.naturalHeight;
        const ctx = c.getContext('2d')!;
        ctx.drawImage(img, 0, 0);
        return ctx.getImageData(0, 0, c.width, c.height);
      };
      const [x, y] = await Promise.all([load(a64), load(b64)]);
      if (x.width !== y.width || x.height !== y.height) return 1;
      let diff = 0;
      for (let i = 0; i < x.data.length; i += 4) {
        const d = Math.abs(x.data[i] - y.data[i]) + Math.abs(x.data[i + 1] - y.data[i + 1]) + Math.abs(x.data[i + 2] - y.data[i + 2]);
        if (d > thr) diff++;
      }
      return diff / (x.width * x.height);
    },
    [a.toString('base64'), b.toString('base64'), threshold] as const,
  );
}

/** Visible text of the page, for error messages. */
export async function visibleText(page: Page): Promise<string> {
  return page.locator('body').innerText();
}
