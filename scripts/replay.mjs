// Replays a recorded input log (docs/replay.md) headless on the real wasm build and prints the
// final state hash: `node scripts/replay.mjs <log.json>`. Exits 1 if the log names a final hash
// and this run ends on another.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { scenePath } from './scene_path.mjs';
import { AmoebaWord, HeaderWord, recordWord, Section } from './state_layout.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const generated = `${root}web/src/core/generated/`;

export async function replay(log) {
  if (log?.format !== 'phago-input-log' || log.version !== 1) throw new Error('not a phago-input-log version 1');
  if (!/^[a-z0-9-]+$/.test(log.scene)) throw new Error(`bad scene name ${JSON.stringify(log.scene)}`);
  const { default: createPhagoCore } = await import(`${generated}phago_core.js`);
  const m = await createPhagoCore({ wasmBinary: readFileSync(`${generated}phago_core.wasm`) });
  const withString = (text, f) => {
    const n = m.lengthBytesUTF8(text), p = m._malloc(n + 1);
    m.stringToUTF8(text, p, n + 1);
    try { return f(p, n); } finally { m._free(p); }
  };
  const check = (rc, what) => {
    if (rc < 0) throw new Error(`${what}: ${m.UTF8ToString(m._phago_last_error())}`);
    return rc;
  };
  const scene = readFileSync(scenePath(log.scene), 'utf8');
  const world = check(withString(scene, (p, n) => m._phago_world_create(p, n, log.seed >>> 0)), 'create');
  const apply = (e) => {
    if (e[0] === 'i') check(m._phago_world_set_input(world, e[2], e[3], e[4]), `input at step ${e[1]}`);
    else if (e[0] === 'v') check(m._phago_world_set_view(world, e[2], e[3], e[4], e[5]), `view at step ${e[1]}`);
    else if (e[0] === 'q') check(withString(JSON.stringify(e[2]), (p, n) => m._phago_world_set_quality(world, p, n)), `quality at step ${e[1]}`);
    else throw new Error(`unknown entry ${JSON.stringify(e)}`);
  };
  let next = 0;
  const entries = log.entries;
  for (let step = 0; ; step++) {
    while (next < entries.length && entries[next][1] === step) apply(entries[next++]);
    if (step === log.final.step) break;
    check(m._phago_world_step(world, 1), `step ${step}`);
  }
  // A zero-step call rewrites the state without the last call's events, so how the recorder
  // grouped steps into calls does not show in the hash (the recorder ends the same way).
  check(m._phago_world_step(world, 0), 'final step(0)');
  const b = m._phago_world_state(world) >>> 2;
  const rec = recordWord(m.HEAPU32, b, Section.Amoebas, Math.max(0, m.HEAPU32[b + HeaderWord.playerIndex] | 0));
  const result = {
    step: m.HEAPU32[b + HeaderWord.frame],
    hash: m.HEAPU32[b + HeaderWord.hash],
    playerX: m.HEAPF32[rec + AmoebaWord.centroidX],
    playerY: m.HEAPF32[rec + AmoebaWord.centroidY],
  };
  m._phago_world_destroy(world);
  return result;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const log = JSON.parse(readFileSync(process.argv[2], 'utf8'));
  const got = await replay(log);
  const match = log.final.hash === undefined || log.final.hash === got.hash;
  console.log(JSON.stringify({ ...got, expected: log.final.hash ?? null, match }));
  process.exit(match ? 0 : 1);
}
