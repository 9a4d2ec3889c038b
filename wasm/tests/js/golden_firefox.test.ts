// Golden hashes in Firefox (SpiderMonkey): Debian's firefox-esr, headless, driven by puppeteer-core
// over WebDriver BiDi, replays every golden log (tests/golden/*.json) on the same wasm bytes with
// the same replay loop as Node (tests/golden/replay.html: no drawing, headless Firefox has no
// WebGL here) and must reach the literal hashes of the files.
import { existsSync } from 'node:fs';
import { launch } from 'puppeteer-core';
import { expect, it } from 'vitest';
// @ts-expect-error: a plain ES module script without type declarations
import { mismatch, readGolden } from '../../../scripts/golden.mjs';
// @ts-expect-error: a plain ES module script without type declarations
import { startStaticServer } from '../../../tests/golden/static_server.mjs';

const FIREFOX = '/usr/bin/firefox-esr';
type Golden = { name: string; log: { final: { step: number; hash: number }; checkpoints: [number, number][] } };

it('Firefox ESR reaches the golden hash of every golden log', async () => {
  expect(existsSync(FIREFOX), `${FIREFOX} missing: run 'bash scripts/setup.sh --test' (apt package firefox-esr)`).toBe(true);
  const golden: Golden[] = readGolden();
  const server = await startStaticServer();
  const browser = await launch({ browser: 'firefox', executablePath: FIREFOX, headless: true, protocol: 'webDriverBiDi' });
  try {
    const page = await browser.newPage();
    await page.goto(`${server.url}/tests/golden/replay.html`);
    await page.waitForFunction(() => document.title === 'ready', { timeout: 30_000 });
    const results = (await page.evaluate(
      (names) => (window as unknown as { replayGolden(n: string[]): Promise<unknown> }).replayGolden(names),
      golden.map((g) => g.name),
    )) as { name: string; step: number; hash: number; checkpoints: [number, number][] }[];
    expect(results.map((r) => r.name)).toEqual(golden.map((g) => g.name));
    const failures = golden.map(({ name, log }, i) => mismatch(name, log, results[i], 'Firefox ESR')).filter((m) => m !== null);
    expect(failures).toEqual([]);
  } finally {
    await browser.close();
    await server.close();
  }
}, 180_000);
