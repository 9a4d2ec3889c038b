// Records the benchmark session (scenario.mjs) on the real wasm build as an input log
// (docs/replay.md): `node scripts/bench/record_session.mjs <scene-name> <seconds> <out.json>`.
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { scenePath } from '../scene_path.mjs';
import { routeGoal, VIEW_HALF_HEIGHT, VIEW_HALF_WIDTH } from './scenario.mjs';

const root = fileURLToPath(new URL('../../', import.meta.url));
const [sceneName, secondsText, out] = process.argv.slice(2);
const { default: createPhagoCore } = await import(`${root}web/src/core/generated/phago_core.js`);
const m = await createPhagoCore({ wasmBinary: readFileSync(`${root}web/src/core/generated/phago_core.wasm`) });
const text = readFileSync(scenePath(sceneName), 'utf8');
const n = m.lengthBytesUTF8(text), p = m._malloc(n + 1);
m.stringToUTF8(text, p, n + 1);
const world = m._phago_world_create(p, n, 1);
m._free(p);
const entries = [];
const f = Math.fround;
for (;;) {
  const b = m._phago_world_state(world) >>> 2, u = m.HEAPU32, h = m.HEAPF32;
  const step = u[b + 4], time = h[b + 5];
  if (time >= Number(secondsText)) {
    m._phago_world_step(world, 0); // ends as replays end: the hash without the last call's events
    const hash = m.HEAPU32[(m._phago_world_state(world) >>> 2) + 51];
    writeFileSync(out, JSON.stringify({ format: 'phago-input-log', version: 1, scene: sceneName, seed: 1, entries, final: { step, hash } }));
    break;
  }
  const [gx, gy] = routeGoal(h[b + 10], h[b + 11], h[b + 12], h[b + 13], time).map(f);
  const amoebas = b + 16 + 4, rec = b + u[amoebas] + u[amoebas + 2] * (u[b + 7] | 0);
  const vx = f(h[rec + 5]), vy = f(h[rec + 6]);
  m._phago_world_set_input(world, gx, gy, 1);
  m._phago_world_set_view(world, vx, vy, VIEW_HALF_WIDTH, VIEW_HALF_HEIGHT);
  entries.push(['i', step, gx, gy, 1], ['v', step, vx, vy, VIEW_HALF_WIDTH, VIEW_HALF_HEIGHT]);
  m._phago_world_step(world, 1);
}
