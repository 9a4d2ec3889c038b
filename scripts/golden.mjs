// Golden input logs (tests/golden/*.json, docs/replay.md): for fixed scenes, seeds and inputs, the
// state hash after N steps, which the wasm build must reach in Node, Chromium, Firefox and the
// native build (wasm/tests/js/golden.test.ts, tests/e2e/golden.spec.ts,
// wasm/tests/js/golden_firefox.test.ts, wasm/tests/golden_test.cpp).
//
//   node scripts/golden.mjs          regenerate every golden file (after a deliberate physics change)
//   node scripts/golden.mjs --check  replay every golden file and report any mismatch (exit 1)
//
// The inputs are drawn from a seeded generator while the world runs (goals around the player,
// crawling and consuming, a view rectangle following the player as the page's camera does), so
// the logs are the same on every machine; only their hashes depend on the physics.
import { readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { loadCore, replay } from './replay.mjs';
import { checked, withString as withText } from './core_calls.mjs';
import { playerCentroid } from './replay_log.mjs';
import { HeaderWord } from './state_layout.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
export const GOLDEN_DIR = `${root}tests/golden/`;
export const REGENERATE = 'node scripts/golden.mjs';
/** Steps between the hashes kept on the way, to narrow down where a mismatch starts. */
export const CHECKPOINT_EVERY = 60;

/** One golden case per quality level (public/quality.json), on scenes of different make-up, and
 * one of the bacteria scene. */
export const CASES = [
  { name: 'low-demo', scene: 'demo', seed: 11, level: 'low', steps: 420 },
  { name: 'medium-zoo', scene: 'zoo', seed: 5, level: 'medium', steps: 420 },
  { name: 'high-demo', scene: 'demo', seed: 4242, level: 'high', steps: 420 },
  { name: 'ultra-game', scene: 'game', seed: 3, level: 'ultra', steps: 360 },
  // Bacteria, chemotaxis and the chemical field (issue 17) must be as deterministic everywhere.
  { name: 'high-bacteria', scene: 'bacteria', seed: 7, level: 'high', steps: 360 },
];

/** The view's half extents (an 800 x 500 page at the start zoom) and the grid the page snaps to. */
const VIEW_HALF = [42.5, 26.5],
  VIEW_GRID = 16;

function record(m, c) {
  const quality = JSON.parse(readFileSync(`${root}public/quality.json`, 'utf8'));
  const level = quality.levels.find((l) => l.name === c.level);
  if (!level) throw new Error(`no quality level ${c.level}`);
  const scene = readFileSync(`${root}public/scenes/${c.scene}.json`, 'utf8');
  const withString = (text, f) => withText(m, text, f);
  const ok = (rc, what) => checked(m, rc, `${c.name}: ${what}`);
  const w = withString(scene, (p, n) => m._phago_world_create(p, n, c.seed));
  ok(w, 'create');
  const entries = [];
  ok(
    withString(JSON.stringify(level), (p, n) => m._phago_world_set_quality(w, p, n)),
    'quality',
  );
  entries.push(['q', 0, level]);
  const f = Math.fround;
  let s = c.seed >>> 0;
  const rand = () => (s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32;
  const last = {};
  const call = (kind, step, args, fn) => {
    const key = args.join(',');
    if (last[kind] === key) return;
    last[kind] = key;
    ok(fn(...args), `${kind} at step ${step}`);
    entries.push([kind, step, ...args]);
  };
  for (let step = 0; step < c.steps; step++) {
    const b = m._phago_world_state(w) >>> 2;
    const p = playerCentroid(m, b);
    if (step % 30 === 0) {
      const angle = rand() * 2 * Math.PI,
        reach = 6 + rand() * 14,
        buttons = rand() < 0.75 ? 1 : 3;
      call('i', step, [f(p.x + reach * Math.cos(angle)), f(p.y + reach * Math.sin(angle)), buttons], (x, y, bt) => m._phago_world_set_input(w, x, y, bt));
    }
    const g = VIEW_GRID;
    call('v', step, [f(Math.round(p.x / g) * g), f(Math.round(p.y / g) * g), VIEW_HALF[0], VIEW_HALF[1]], (x, y, hw, hh) =>
      m._phago_world_set_view(w, x, y, hw, hh),
    );
    ok(m._phago_world_step(w, 1), `step ${step}`);
  }
  ok(m._phago_world_step(w, 0), 'final step(0)');
  const b = m._phago_world_state(w) >>> 2;
  const final = { step: m.HEAPU32[b + HeaderWord.frame], hash: m.HEAPU32[b + HeaderWord.hash] };
  m._phago_world_destroy(w);
  return { format: 'phago-input-log', version: 1, scene: c.scene, seed: c.seed, entries, final };
}

export function checkpointSteps(finalStep) {
  const out = [];
  for (let s = CHECKPOINT_EVERY; s < finalStep; s += CHECKPOINT_EVERY) out.push(s);
  return out;
}

/** Every golden file, parsed, with its name. */
export function readGolden() {
  return readdirSync(GOLDEN_DIR)
    .filter((n) => n.endsWith('.json'))
    .sort()
    .map((n) => ({ name: n.replace(/\.json$/, ''), log: JSON.parse(readFileSync(`${GOLDEN_DIR}${n}`, 'utf8')) }));
}

/** A replay's result against its golden file: null when it matches, else a message saying where
 * it first parts and how to regenerate after a deliberate physics change. */
export function mismatch(name, log, got, engine) {
  const firstBad = log.checkpoints.find(([, hash], i) => got.checkpoints[i]?.[1] !== hash);
  if (got.hash === log.final.hash && got.step === log.final.step && !firstBad) return null;
  const hex = (h) => (h >>> 0).toString(16).padStart(8, '0');
  const where = firstBad ? `first at checkpoint step ${firstBad[0]}` : `only at the final step ${log.final.step}`;
  return (
    `golden ${name} (${engine}): hash after ${log.final.step} steps is ${hex(got.hash)} at step ${got.step}, ` +
    `expected ${hex(log.final.hash)}; differs ${where}. If the physics changed on purpose, regenerate the golden ` +
    `hashes with \`${REGENERATE}\` and commit tests/golden/; otherwise this build is not deterministic.`
  );
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const checkOnly = process.argv.includes('--check');
  let bad = 0;
  if (checkOnly) {
    for (const { name, log } of readGolden()) {
      const got = await replay(
        log,
        log.checkpoints.map(([step]) => step),
      );
      const msg = mismatch(name, log, got, 'Node');
      console.log(msg ?? `golden ${name}: ok (${log.final.hash.toString(16).padStart(8, '0')} after ${log.final.step} steps)`);
      if (msg) bad++;
    }
    process.exit(bad ? 1 : 0);
  }
  for (const c of CASES) {
    const log = record(await loadCore(), c);
    // Replayed from the log alone, one step per call, it must end on the recorded hash.
    const got = await replay(log, checkpointSteps(log.final.step));
    if (got.hash !== log.final.hash) throw new Error(`${c.name}: the replay ends on ${got.hash}, the recording on ${log.final.hash}`);
    const doc = {
      about: `Golden input log (docs/replay.md): ${c.level} quality, scene ${c.scene}, seed ${c.seed}. Regenerate with \`${REGENERATE}\`.`,
      ...log,
      checkpoints: got.checkpoints,
    };
    writeFileSync(`${GOLDEN_DIR}${c.name}.json`, `${JSON.stringify(doc)}\n`);
    console.log(`golden ${c.name}: ${log.final.hash.toString(16).padStart(8, '0')} after ${log.final.step} steps (${log.entries.length} entries)`);
  }
}
