// Records the benchmark session (scenario.mjs) on the real wasm build as an input log
// (docs/replay.md): `node scripts/bench/record_session.mjs <scene-name> <seconds> <out.json>`.
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { scenePath } from '../scene_path.mjs';
import { routeGoal, VIEW_HALF_HEIGHT, VIEW_HALF_WIDTH } from './scenario.mjs';
import { AmoebaWord, HeaderWord, recordWord, Section } from '../state_layout.mjs';

const root = fileURLToPath(new URL('../../', import.meta.url));
const [sceneName, secondsText, out] = process.argv.slice(2);
const { default: createPhagoCore } = await import(`${root}web/src/core/generated/phago_core.js`);
const m = await createPhagoCore({ wasmBinary: readFileSync(`${root}web/src/core/generated/phago_core.wasm`) });
const text = readFileSync(scenePath(sceneName), 'utf8');
const n = m.lengthBytesUTF8(text),
  p = m._malloc(n + 1);
m.stringToUTF8(text, p, n + 1);
const world = m._phago_world_create(p, n, 1);
m._free(p);
const entries = [];
const f = Math.fround;
for (;;) {
  const b = m._phago_world_state(world) >>> 2,
    u = m.HEAPU32,
    h = m.HEAPF32;
  const step = u[b + HeaderWord.frame],
    time = h[b + HeaderWord.time];
  if (time >= Number(secondsText)) {
    m._phago_world_step(world, 0); // ends as replays end: the hash without the last call's events
    const hash = m.HEAPU32[(m._phago_world_state(world) >>> 2) + HeaderWord.hash];
    writeFileSync(out, JSON.stringify({ format: 'phago-input-log', version: 1, scene: sceneName, seed: 1, entries, final: { step, hash } }));
    break;
  }
  const [gx, gy] = routeGoal(h[b + HeaderWord.boundsMinX], h[b + HeaderWord.boundsMinY], h[b + HeaderWord.boundsMaxX], h[b + HeaderWord.boundsMaxY], time).map(
    f,
  );
  const rec = recordWord(u, b, Section.Amoebas, u[b + HeaderWord.playerIndex] | 0);
  const vx = f(h[rec + AmoebaWord.centroidX]),
    vy = f(h[rec + AmoebaWord.centroidY]);
  m._phago_world_set_input(world, gx, gy, 1);
  m._phago_world_set_view(world, vx, vy, VIEW_HALF_WIDTH, VIEW_HALF_HEIGHT);
  entries.push(['i', step, gx, gy, 1], ['v', step, vx, vy, VIEW_HALF_WIDTH, VIEW_HALF_HEIGHT]);
  m._phago_world_step(world, 1);
}
