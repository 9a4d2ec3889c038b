// ms per physics step of the real wasm build in Node, on the same session as the native bench.
// Usage: node scripts/bench/wasm_cost.mjs <scene.json> <level.json> <seconds> [--core <dir>]
//   --core: a directory with another build's phago_core.{js,wasm} (e.g. build/wasm-x), to compare builds.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { routeGoal, VIEW_HALF_HEIGHT, VIEW_HALF_WIDTH } from './scenario.mjs';
import { checked, withString as withText } from '../core_calls.mjs';
import { AmoebaWord, HeaderWord, recordWord, Section } from '../state_layout.mjs';

const args = process.argv.slice(2);
const coreAt = args.indexOf('--core');
const generated = coreAt >= 0 ? `${resolve(args.splice(coreAt, 2)[1])}/` : fileURLToPath(new URL('../../web/src/core/generated/', import.meta.url));
const { default: createPhagoCore } = await import(`${generated}phago_core.js`);
const m = await createPhagoCore({ wasmBinary: readFileSync(`${generated}phago_core.wasm`) });
const [scenePath, levelPath, secondsText] = args;

const withString = (text, f) => withText(m, text, f);
const check = (rc, what) => checked(m, rc, what);

const world = check(
  withString(readFileSync(scenePath, 'utf8'), (p, n) => m._phago_world_create(p, n, 1)),
  'create',
);
check(
  withString(readFileSync(levelPath, 'utf8'), (p, n) => m._phago_world_set_quality(world, p, n)),
  'quality',
);

const header = () => {
  const b = m._phago_world_state(world) >>> 2;
  const u = m.HEAPU32,
    f = m.HEAPF32;
  const player = u[b + HeaderWord.playerIndex] | 0; // i32: -1 when the scene has no player
  const rec = recordWord(u, b, Section.Amoebas, Math.max(0, player));
  return {
    time: f[b + HeaderWord.time],
    dt: f[b + HeaderWord.timeStep],
    bodies: u[b + HeaderWord.dynamicBodies],
    bounds: [f[b + HeaderWord.boundsMinX], f[b + HeaderWord.boundsMinY], f[b + HeaderWord.boundsMaxX], f[b + HeaderWord.boundsMaxY]],
    px: f[rec + AmoebaWord.centroidX],
    py: f[rec + AmoebaWord.centroidY],
  };
};
const step = () => {
  const h = header();
  const [gx, gy] = routeGoal(...h.bounds, h.time);
  m._phago_world_set_input(world, gx, gy, 1);
  m._phago_world_set_view(world, h.px, h.py, VIEW_HALF_WIDTH, VIEW_HALF_HEIGHT);
  m._phago_world_step(world, 1);
};
for (let i = 0; i < 600; i++) step(); // warm up: let V8 tier the module up, platelets settle
const steps = Math.max(1, Math.floor(Number(secondsText) / header().dt));
const ms = [];
let bodies = 0;
for (let i = 0; i < steps; i++) {
  const t0 = performance.now();
  step();
  ms.push(performance.now() - t0);
  bodies += header().bodies;
}
ms.sort((a, b) => a - b);
const pick = (p) => ms[Math.min(ms.length - 1, Math.floor(p * ms.length))];
console.log(JSON.stringify({ steps, medianMs: pick(0.5), p95Ms: pick(0.95), dynamicBodies: Math.round(bodies / steps) }));
