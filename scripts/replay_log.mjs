// Replays a phago-input-log (docs/replay.md) on a loaded core module. Plain JavaScript with no
// Node or browser API, so Node (scripts/replay.mjs, vitest), Chromium and Firefox
// (tests/golden/replay.html) run the very same loop on the same wasm bytes.
//
// `m` is the Emscripten module, `sceneText` the scene's JSON text. `checkpoints` lists steps at
// which to take the state hash on the way (each after a step(0), as at the end), so a mismatch
// can be narrowed to the first checkpoint that differs.
import { checked, withString as withText } from './core_calls.mjs';
import { AmoebaWord, HeaderWord, recordWord, Section } from './state_layout.mjs';

/** The player's centroid from the state buffer whose header starts at word `b`. */
export function playerCentroid(m, b) {
  const rec = recordWord(m.HEAPU32, b, Section.Amoebas, Math.max(0, m.HEAPU32[b + HeaderWord.playerIndex] | 0));
  return { x: m.HEAPF32[rec + AmoebaWord.centroidX], y: m.HEAPF32[rec + AmoebaWord.centroidY] };
}

/** How many numbers each kind of entry carries after its step (docs/replay.md). */
const ENTRY_NUMBERS = { i: 3, v: 4 };

const isU32 = (v) => Number.isInteger(v) && v >= 0 && v <= 0xffffffff;

/** Throws, naming the first fault, unless `log` is a well-formed phago-input-log version 1: a
 * corrupt or hand-edited log would otherwise replay to some other hash, or to none, in silence. */
export function checkLog(log) {
  if (log?.format !== 'phago-input-log' || log.version !== 1) throw new Error('not a phago-input-log version 1');
  if (typeof log.scene !== 'string' || !/^[a-z0-9-]+$/.test(log.scene)) throw new Error(`bad scene name ${JSON.stringify(log.scene)}`);
  if (!isU32(log.seed)) throw new Error(`log.seed must be an integer from 0 to 4294967295, not ${JSON.stringify(log.seed)}`);
  if (!Number.isInteger(log.final?.step) || log.final.step < 0) throw new Error('log.final.step must be a step count');
  if (log.final.hash !== undefined && !isU32(log.final.hash))
    throw new Error(`log.final.hash must be a 32-bit unsigned integer, not ${JSON.stringify(log.final.hash)}`);
  if (!Array.isArray(log.entries)) throw new Error('log.entries must be a list of [kind, step, ...arguments]');
  let last = 0;
  log.entries.forEach((e, n) => {
    const at = `log.entries[${n}]`;
    if (!Array.isArray(e) || !['i', 'v', 'q'].includes(e[0])) throw new Error(`${at}: unknown entry ${JSON.stringify(e)}`);
    if (!Number.isInteger(e[1]) || e[1] < last || e[1] > log.final.step)
      throw new Error(`${at}: step ${JSON.stringify(e[1])} must be a whole step from ${last} (the entry before) to ${log.final.step} (log.final.step)`);
    last = e[1];
    const want = ENTRY_NUMBERS[e[0]];
    if (want === undefined) {
      if (e.length !== 3 || typeof e[2] !== 'object' || e[2] === null || Array.isArray(e[2]))
        throw new Error(`${at}: a "q" entry carries one quality level object`);
    } else if (e.length !== 2 + want || !e.slice(2).every((v) => typeof v === 'number' && Number.isFinite(v)))
      throw new Error(`${at}: an "${e[0]}" entry carries ${want} finite numbers after its step`);
  });
}

export function replayLog(m, sceneText, log, checkpoints = []) {
  checkLog(log);
  const withString = (text, f) => withText(m, text, f);
  const check = (rc, what) => checked(m, rc, what);
  const world = check(
    withString(sceneText, (p, n) => m._phago_world_create(p, n, log.seed >>> 0)),
    'create',
  );
  const header = () => m._phago_world_state(world) >>> 2;
  // A zero-step call rewrites the state without the last call's events, so how the recorder
  // grouped steps into calls does not show in the hash (the recorder ends the same way).
  const hashNow = (what) => {
    check(m._phago_world_step(world, 0), what);
    return m.HEAPU32[header() + HeaderWord.hash];
  };
  const apply = (e) => {
    if (e[0] === 'i') check(m._phago_world_set_input(world, e[2], e[3], e[4]), `input at step ${e[1]}`);
    else if (e[0] === 'v') check(m._phago_world_set_view(world, e[2], e[3], e[4], e[5]), `view at step ${e[1]}`);
    else if (e[0] === 'q')
      check(
        withString(JSON.stringify(e[2]), (p, n) => m._phago_world_set_quality(world, p, n)),
        `quality at step ${e[1]}`,
      );
    else throw new Error(`unknown entry ${JSON.stringify(e)}`);
  };
  const wanted = new Set(checkpoints);
  const hashes = [];
  try {
    let next = 0;
    const entries = log.entries;
    for (let step = 0; ; step++) {
      while (next < entries.length && entries[next][1] === step) apply(entries[next++]);
      if (step === log.final.step) break;
      if (wanted.has(step)) hashes.push([step, hashNow(`checkpoint ${step}`)]);
      check(m._phago_world_step(world, 1), `step ${step}`);
    }
    const hash = hashNow('final step(0)');
    const b = header(),
      p = playerCentroid(m, b);
    return { step: m.HEAPU32[b + HeaderWord.frame], hash, playerX: p.x, playerY: p.y, checkpoints: hashes };
  } finally {
    m._phago_world_destroy(world);
  }
}
