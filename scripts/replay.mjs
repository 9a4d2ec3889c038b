// Replays a recorded input log (docs/replay.md) headless on the real wasm build and prints the
// final state hash: `node scripts/replay.mjs <log.json>`. Exits 1 if the log names a final hash
// and this run ends on another.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { scenePath } from './scene_path.mjs';
import { checkLog, replayLog } from './replay_log.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const generated = `${root}web/src/core/generated/`;

/** The real wasm build, loaded from web/src/core/generated/ (a fresh module per call). */
export async function loadCore() {
  const { default: createPhagoCore } = await import(`${generated}phago_core.js`);
  return createPhagoCore({ wasmBinary: readFileSync(`${generated}phago_core.wasm`) });
}

export async function replay(log, checkpoints = []) {
  checkLog(log);
  const scene = readFileSync(scenePath(log.scene), 'utf8');
  return replayLog(await loadCore(), scene, log, checkpoints);
}

if (import.meta.url === `file://${process.argv[1]}`) {
  // A file that cannot be read, is not JSON or is not a valid log exits 2 with one line saying
  // why; 1 is kept for a valid log that replays to another hash.
  let log, result;
  try {
    log = JSON.parse(readFileSync(process.argv[2] ?? '', 'utf8'));
    result = await replay(log);
  } catch (e) {
    console.error(`replay: ${process.argv[2] ?? '(no log file given)'}: ${e instanceof Error ? e.message : String(e)}`);
    process.exit(2);
  }
  const { step, hash, playerX, playerY } = result;
  const match = log.final.hash === undefined || log.final.hash === hash;
  console.log(JSON.stringify({ step, hash, playerX, playerY, expected: log.final.hash ?? null, match }));
  process.exit(match ? 0 : 1);
}
