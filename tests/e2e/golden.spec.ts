// Golden hashes in Chromium (V8): the golden logs (tests/golden/*.json) replayed on the same wasm
// bytes with the same replay loop as Node and Firefox (tests/golden/replay.html) reach the
// literal hashes of the files. Regenerate after a deliberate physics change: `node scripts/golden.mjs`.
import { expect, test } from '@playwright/test';
// @ts-expect-error: a plain ES module script without type declarations
import { mismatch, readGolden } from '../../scripts/golden.mjs';
// @ts-expect-error: a plain ES module script without type declarations
import { startStaticServer } from '../golden/static_server.mjs';

type Golden = { name: string; log: { final: { step: number; hash: number }; checkpoints: [number, number][] } };

test('Chromium reaches the golden hash of every golden log', async ({ page }) => {
  test.setTimeout(180_000);
  const golden: Golden[] = readGolden();
  const server = await startStaticServer();
  try {
    await page.goto(`${server.url}/tests/golden/replay.html`);
    await expect(page).toHaveTitle('ready');
    const results = (await page.evaluate(
      (names) => (window as unknown as { replayGolden(n: string[]): Promise<unknown> }).replayGolden(names),
      golden.map((g) => g.name),
    )) as { name: string; step: number; hash: number; checkpoints: [number, number][] }[];
    expect(results.map((r) => r.name)).toEqual(golden.map((g) => g.name));
    const failures = golden.map(({ name, log }, i) => mismatch(name, log, results[i], 'Chromium')).filter((m) => m !== null);
    expect(failures).toEqual([]);
  } finally {
    await server.close();
  }
});
