// The player's pace on the real wasm build (docs/game.md, "Pace"): in the game dish emptied of
// everything but the player, how fast the cell crawls (body lengths per second, a body length
// being the diameter of a circle of its area) and how long it takes to turn around (from the goal
// flipping behind it to crawling back at 90 % of that speed, over a 0.25 s window).
//
//   node scripts/bench/pace.mjs [--speed S] [--level L]
// (defaults: the scene's own player speed; the world's default quality level, or one of
// public/quality.json's levels by name)
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { checked, withString } from '../core_calls.mjs';
import { AmoebaWord, HeaderWord, recordWord, Section } from '../state_layout.mjs';

const root = fileURLToPath(new URL('../..', import.meta.url));
const gen = `${root}web/src/core/generated/`;
const { default: create } = await import(`${gen}phago_core.js`);
const m = await create({ wasmBinary: readFileSync(`${gen}phago_core.wasm`) });
const scene = JSON.parse(readFileSync(`${root}public/scenes/game.json`, 'utf8'));
const i = process.argv.indexOf('--speed');
const player = scene.amoebas.find((a) => a.player);
if (i > 0) player.speed = Number(process.argv[i + 1]);
scene.platelets = [];
scene.agar = [];
scene.rigidCells = [];
// The display names are per entry of the lists just emptied (the microscope block, docs/lab.md).
if (scene.microscope) delete scene.microscope.names;
const w = checked(
  m,
  withString(m, JSON.stringify(scene), (p, n) => m._phago_world_create(p, n, 1)),
  'create',
);
const li = process.argv.indexOf('--level');
const levelName = li > 0 ? process.argv[li + 1] : null;
if (levelName) {
  const level = JSON.parse(readFileSync(`${root}public/quality.json`, 'utf8')).levels.find((l) => l.name === levelName);
  if (!level) throw new Error(`no quality level ${JSON.stringify(levelName)} in public/quality.json`);
  checked(
    m,
    withString(m, JSON.stringify(level), (p, n) => m._phago_world_set_quality(w, p, n)),
    'set quality',
  );
}
const read = () => {
  const b = m._phago_world_state(w) >>> 2;
  const r = recordWord(m.HEAPU32, b, Section.Amoebas, m.HEAPU32[b + HeaderWord.playerIndex]);
  return { x: m.HEAPF32[r + AmoebaWord.centroidX], area: m.HEAPF32[r + AmoebaWord.area], leaked: m.HEAPU32[b + HeaderWord.leaked] };
};
checked(m, m._phago_world_step(w, 0), 'step');
// The world's own step: the scene's divided by the level's substeps (state header), so every level
// is timed in simulated seconds.
const dt = m.HEAPF32[(m._phago_world_state(w) >>> 2) + HeaderWord.timeStep];
const bodyLength = 2 * Math.sqrt(read().area / Math.PI);
// Crawl right for 6 s; the speed is taken between 2 and 5 s, once the crawl is steady.
checked(m, m._phago_world_set_input(w, 1e3, 0, 1), 'input');
const xs = [];
for (let k = 0; k < 6 / dt; k++) {
  checked(m, m._phago_world_step(w, 1), 'step');
  xs.push(read().x);
}
const speed = (xs[Math.round(5 / dt)] - xs[Math.round(2 / dt)]) / 3;
// Then the goal flips behind the cell.
checked(m, m._phago_world_set_input(w, -1e3, 0, 1), 'input');
const win = Math.round(0.25 / dt),
  back = [read().x];
let turn = NaN;
for (let k = 1; k < 4 / dt && Number.isNaN(turn); k++) {
  checked(m, m._phago_world_step(w, 1), 'step');
  back.push(read().x);
  if (k >= win && (back[k] - back[k - win]) / (win * dt) < -0.9 * speed) turn = k * dt;
}
const round = (x) => Math.round(x * 1000) / 1000;
console.log(
  JSON.stringify({
    sceneSpeed: player.speed,
    level: levelName ?? 'default',
    bodyLength: round(bodyLength),
    unitsPerSecond: round(speed),
    bodyLengthsPerSecond: round(speed / bodyLength),
    turnAroundSeconds: round(turn),
    leaked: read().leaked,
  }),
);
m._phago_world_destroy(w);
