// Golden hashes (tests/golden/*.json, scripts/golden.mjs): each fixed scene, seed and input log
// reaches the literal state hash of its file on the wasm build in Node, at every checkpoint on
// the way. A deliberate physics change regenerates them with `node scripts/golden.mjs`.
import { expect, it } from 'vitest';
// @ts-expect-error: a plain ES module script without type declarations
import { mismatch, readGolden } from '../../../scripts/golden.mjs';
// @ts-expect-error: a plain ES module script without type declarations
import { replay } from '../../../scripts/replay.mjs';

type Golden = { name: string; log: { final: { step: number; hash: number }; checkpoints: [number, number][] } };
const golden: Golden[] = readGolden();

it('there is a golden log for every quality level', () => {
  const levels = [...new Set(golden.map((g) => g.name.split('-')[0]))].sort();
  expect(levels).toEqual(['high', 'low', 'medium', 'ultra']);
});

for (const { name, log } of golden) {
  it(`the wasm build in Node reaches the golden hash of ${name}`, async () => {
    const got = await replay(
      log,
      log.checkpoints.map(([step]) => step),
    );
    expect(mismatch(name, log, got, 'wasm in Node')).toBeNull();
  }, 120_000);
}
