// Same seed, same world, whatever the frame rate: every call the page makes to the core (input,
// view rectangle, quality; the input log records each with its step, docs/replay.md) is a
// function of the input and the step number, so a load at 10 fps, which runs about five steps a
// frame, makes the same calls at the same steps as a load at the display's rate, and passes
// through the same states.
import { expect, test, type Browser } from '@playwright/test';

type Entry = [string, number, ...unknown[]];
interface Run {
  entries: Entry[];
  finalStep: number;
  /** State hash by step, as seen once per animation frame. */
  hashes: Record<number, string>;
}

const URL_ = '/?mode=simulation&scene=demo&seed=4242&quality=high';
const STEPS = 180;

/** Loads the page on Playwright's fake clock (requestAnimationFrame every 16 ms of page time,
 * whatever the machine's speed), passing on only every (60 / fps)-th frame when `fps` is set,
 * runs it to STEPS steps, and returns its input log and the hashes it showed. */
async function run(browser: Browser, fps: number | null): Promise<Run> {
  const context = await browser.newContext();
  const page = await context.newPage();
  await page.clock.install();
  await page.addInitScript(
    (every) => {
      const raf = window.requestAnimationFrame.bind(window);
      const w = window as unknown as { __hashes: Record<number, string> };
      w.__hashes = {};
      const record = () => {
        const s = window.phago?.snapshot?.();
        if (s?.hash && !(s.frame in w.__hashes)) w.__hashes[s.frame] = s.hash;
        raf(record);
      };
      raf(record);
      if (every > 1) {
        // Only every `every`-th animation frame reaches the page: the frame loop sees a slow machine.
        window.requestAnimationFrame = (cb) => {
          let n = 0;
          const wait = (t: number) => (++n < every ? raf(wait) : cb(t));
          return raf(wait);
        };
      }
    },
    fps ? Math.round(60 / fps) : 1,
  );
  await page.goto(URL_);
  const deadline = Date.now() + 120_000;
  for (;;) {
    await page.clock.runFor(250);
    const s = await page.evaluate(() => window.phago?.snapshot?.() ?? null);
    expect(s?.error ?? null).toBeNull();
    if (s && s.frame >= STEPS) break;
    expect(Date.now(), 'steps reached in time').toBeLessThan(deadline);
  }
  const out = await page.evaluate(() => {
    const w = window as unknown as { __hashes: Record<number, string>; phago: { inputLog(): { entries: Entry[]; final: { step: number } } } };
    const log = w.phago.inputLog();
    return { entries: log.entries, finalStep: log.final.step, hashes: w.__hashes };
  });
  await context.close();
  return out;
}

test('the page makes the same core calls at the same steps at 10 fps and at 60 fps', async ({ browser }) => {
  test.setTimeout(200_000);
  const fast = await run(browser, null); // the fake clock's 60 fps
  const slow = await run(browser, 10);
  const steps = (r: Run) =>
    Object.keys(r.hashes)
      .map(Number)
      .sort((a, b) => a - b);
  const perFrame = (r: Run) => {
    const s = steps(r),
      d = s
        .slice(1)
        .map((v, i) => v - s[i]!)
        .sort((a, b) => a - b);
    return d[d.length >> 1] ?? 0;
  };
  // The two loads really grouped steps into frames differently.
  expect(perFrame(slow), 'steps per frame at 10 fps').toBeGreaterThanOrEqual(4);
  expect(perFrame(fast), 'steps per frame at 60 fps').toBe(1);

  const upTo = Math.min(fast.finalStep, slow.finalStep);
  expect(upTo).toBeGreaterThanOrEqual(STEPS);
  const before = (r: Run) => r.entries.filter((e) => e[1] < upTo);
  // The camera follows the player and feeds the core a goal and a view: calls after step 0.
  expect(before(fast).filter((e) => e[1] > 0).length, 'calls after the first step').toBeGreaterThan(10);
  expect(before(slow)).toEqual(before(fast));

  const common = steps(slow).filter((s) => s in fast.hashes);
  expect(common.length, 'steps seen by both loads').toBeGreaterThanOrEqual(10);
  for (const s of common) expect(slow.hashes[s], `state hash at step ${s}`).toBe(fast.hashes[s]);
});
