// Where a scene named in a log or on a command line lives: the playable scenes ship in
// public/scenes/, the test and benchmark fixtures stay in tests/scenes/ (never shipped).
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const SCENE_DIRS = [join(root, 'public/scenes'), join(root, 'tests/scenes')];

/** The file of scene `name` (a-z 0-9 -); throws naming both folders if neither holds it. */
export function scenePath(name) {
  if (!/^[a-z0-9-]+$/.test(name)) throw new Error(`bad scene name ${JSON.stringify(name)}`);
  for (const dir of SCENE_DIRS) {
    const path = join(dir, `${name}.json`);
    if (existsSync(path)) return path;
  }
  throw new Error(`scene "${name}" is in neither ${SCENE_DIRS.join(' nor ')}`);
}
