// Same seed, same world, whatever the frame rate: every call the page makes to the core (input,
// view rectangle, quality; the input log records each with its step, docs/replay.md) is a
// function of the input and the step number, so a load at 10 fps, which runs about five steps a
// frame, makes the same calls at the same steps as a load at the display's rate, and passes
// through the same states. Before the first step the mouse goes down at one screen point and the
// zoom is tapped out once, so both loads get the same input: the cell crawls, the camera follows
// it and eases out, and the goal (the point under the still cursor) and the view rectangle the
// camera feeds the core change with it. (A cell left alone sits still, and so would the camera:
// no calls after step 0 would prove nothing.)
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
 * holds the mouse down right of the cell and zooms out one step before the first step, runs it
 * to STEPS steps, and returns its input log and the hashes it showed. */
async function run(browser: Browser, fps: number | null): Promise<Run> {
  const context = await browser.newContext();
  const page = await context.newPage();
  await page.clock.install();
  // Page time stands still until runFor, so no step runs before the mouse is down.
  await page.clock.pauseAt(Date.now() + 1000);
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
  // A frame's steps follow the page time since the last frame, so the first frame takes none:
  // run single frames until the world is up, then press while it is still at step 0.
  const deadline = Date.now() + 120_000;
  for (;;) {
    const s = await page.evaluate(() => window.phago?.snapshot?.() ?? null);
    expect(s?.error ?? null).toBeNull();
    if (s && s.hashAtStart !== null && s.state === 'playing') break;
    expect(Date.now(), 'world up in time').toBeLessThan(deadline);
    await page.clock.runFor(16);
  }
  const box = (await page.locator('#view canvas').boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.9, box.y + box.height * 0.4);
  await page.mouse.down();
  await page.keyboard.press('Minus');
  expect((await page.evaluate(() => window.phago!.snapshot())).frame, 'pressed before the first step').toBe(0);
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
  // The camera follows the crawling player and feeds the core a goal and a view: calls after step 0.
  expect(before(fast).filter((e) => e[1] > 0).length, 'calls after the first step').toBeGreaterThan(10);
  expect(
    before(fast).some((e) => e[0] === 'v' && e[1] > 0),
    'the view eased out with the camera',
  ).toBe(true);
  expect(before(slow)).toEqual(before(fast));

  const common = steps(slow).filter((s) => s in fast.hashes);
  expect(common.length, 'steps seen by both loads').toBeGreaterThanOrEqual(10);
  for (const s of common) expect(slow.hashes[s], `state hash at step ${s}`).toBe(fast.hashes[s]);
});
