// Helpers for the game, absorption, touch and quality specs: the full snapshot (docs/snapshot.md),
// waiting on snapshot conditions instead of sleeping, and steering the player by holding the
// mouse (or a finger) at a world point that follows the camera.
import { expect, type Page } from '@playwright/test';
import type { SessionStats } from '../../web/src/app/session';
import type { Snapshot } from '../../web/src/app/snapshot';

export async function snap(page: Page): Promise<Snapshot> {
  return page.evaluate(() => window.phago!.snapshot());
}

export async function stats(page: Page): Promise<SessionStats | null> {
  return page.evaluate(() => window.phago!.stats());
}

/** Waits until `test(snapshot, arg)` holds; the function runs in the page, so it must be
 * self-contained. Fails early when the page reports an error. */
export async function until<A>(
  page: Page,
  test: (s: Snapshot, arg: A) => boolean,
  arg: A,
  timeout = 45_000,
  message = 'snapshot condition',
): Promise<Snapshot> {
  const source = test.toString();
  try {
    await page.waitForFunction(
      ([src, a]) => {
        const s = window.phago?.snapshot?.();
        if (!s) return false;
        if (s.error) throw new Error(`page reports an error: ${s.error}`);
        return (0, eval)(`(${src})`)(s, a) as boolean;
      },
      [source, arg] as const,
      { timeout, polling: 100 },
    );
  } catch (e) {
    const s = await snap(page).catch(() => null);
    throw new Error(`${message}: ${(e as Error).message}\nlast snapshot: ${JSON.stringify(s && { ...s, hash: undefined })}`, { cause: e });
  }
  return snap(page);
}

/** Waits until the world has run `seconds` more simulated seconds. */
export async function simSeconds(page: Page, seconds: number, timeout = 60_000): Promise<Snapshot> {
  const t0 = (await snap(page)).time;
  return until(page, (s, t) => s.time >= t, t0 + seconds, timeout, `${seconds} simulated seconds`);
}

export async function canvasBox(page: Page) {
  const canvas = page.locator('#view canvas');
  await expect(canvas).toBeVisible();
  return (await canvas.boundingBox())!;
}

/** Where a world point appears in the page (CSS px), clamped into the canvas. */
export async function screenPoint(page: Page, s: Snapshot, wx: number, wy: number, inset = 12) {
  const box = await canvasBox(page);
  const x = box.x + box.width / 2 + (wx - s.camera.x) * s.camera.zoom;
  const y = box.y + box.height / 2 - (wy - s.camera.y) * s.camera.zoom;
  return {
    x: Math.min(box.x + box.width - inset, Math.max(box.x + inset, x)),
    y: Math.min(box.y + box.height - inset, Math.max(box.y + inset, y)),
  };
}

/** A point `beyond` world units past the target on the line from the player through it, so the
 * cell's front keeps pushing into the target rather than stopping on it. */
export function pastTarget(s: Snapshot, tx: number, ty: number, beyond = 4): { x: number; y: number } {
  const p = s.player!;
  const dx = tx - p.x,
    dy = ty - p.y,
    d = Math.hypot(dx, dy) || 1;
  return { x: tx + (dx / d) * beyond, y: ty + (dy / d) * beyond };
}

/** steer's target into the nearest agar pellet, while there is one. */
export const pastNearestAgar = (s: Snapshot) => (s.nearestAgar ? pastTarget(s, s.nearestAgar.x, s.nearestAgar.y) : null);

/** steer's target 3 units past the nearest paramecium's centre (the player stays put without one). */
export const pastNearestParamecium = (s: Snapshot) => (s.nearestRigidCell ? pastTarget(s, s.nearestRigidCell.x, s.nearestRigidCell.y, 3) : s.player);

/** Holds the left mouse button and keeps moving the cursor to `target(snapshot)` (world units)
 * until `done(snapshot)` holds; releases the button at the end. */
export async function steer(
  page: Page,
  target: (s: Snapshot) => { x: number; y: number } | null,
  done: (s: Snapshot) => boolean,
  timeout = 60_000,
  message = 'steering',
): Promise<Snapshot> {
  const t0 = Date.now();
  let s = await snap(page);
  let held = false;
  try {
    while (!done(s)) {
      if (s.error) throw new Error(`page reports an error: ${s.error}`);
      if (Date.now() - t0 > timeout) throw new Error(`${message}: not done after ${timeout} ms; last snapshot ${JSON.stringify({ ...s, hash: undefined })}`);
      const t = target(s);
      if (t) {
        const at = await screenPoint(page, s, t.x, t.y);
        await page.mouse.move(at.x, at.y);
        if (!held) {
          await page.mouse.down();
          held = true;
        }
      }
      await page.waitForTimeout(150);
      s = await snap(page);
    }
  } finally {
    if (held) await page.mouse.up();
  }
  return s;
}

/** Holds Q until `done(snapshot)` holds. */
export async function holdKey(page: Page, key: string, done: (s: Snapshot) => boolean, timeout = 45_000, message = `holding ${key}`) {
  await page.keyboard.down(key);
  try {
    const t0 = Date.now();
    let s = await snap(page);
    while (!done(s)) {
      if (s.error) throw new Error(`page reports an error: ${s.error}`);
      if (Date.now() - t0 > timeout) throw new Error(`${message}: not done after ${timeout} ms; last snapshot ${JSON.stringify({ ...s, hash: undefined })}`);
      await page.waitForTimeout(150);
      s = await snap(page);
    }
    return s;
  } finally {
    await page.keyboard.up(key);
  }
}

/** Opens `url` and waits until the page is in `state` with a world and a running frame loop. */
export async function openAt(page: Page, url: string, state: Snapshot['state'] = 'playing'): Promise<Snapshot> {
  await page.goto(url);
  await page.waitForFunction(() => window.phago?.stats?.() != null || !!window.phago?.snapshot().error, null, { timeout: 45_000, polling: 100 });
  return until(page, (s, st) => s.state === st && s.hashAtStart !== null, state, 45_000, `page in state ${state}`);
}
