// Launch parameters from the URL. Every value is validated here; a bad one throws a ParamError
// whose message names the parameter and the value, and the page shows it. `?quality=` is the one
// exception: its names come from public/quality.json, so it is checked later (quality.ts) and a bad
// value falls back with a visible notice instead of stopping the page.
//
//   ?mode=simulation|game|lab   skip the start screen
//   ?scene=<name>           scenes/<name>.json, from public/scenes (default: demo for simulation, game for game,
//                           blood-film or the experiment's for the lab)
//   ?experiment=<id>        a guided experiment of the lab (experiments.ts); implies ?mode=lab
//   ?seed=<n>               0 … 2³²−1, the seed of all randomness (default 1)
//   ?timeLimit=<seconds>    length of a game round, 1 … 3600 (default 90)
//   ?quality=<level>|auto   a level of public/quality.json, or auto
//   ?optics=brightfield|phase|darkfield|dic   the imaging mode (default: the remembered setting)
//   ?muted=1|0              start muted or not, over the saved setting (the page only)
//   ?embed=1&allow=<origins>  the iframe protocol (embed/iframe_protocol.ts)
// A name the page does not know (a misspelling: ?timelimit=30) is ignored with a notice naming it
// and the known ones (unknownParamsNotice), as an unknown ?quality= level is: the page starts with
// the rest. A known name given twice or with a bad value is an error instead: what was meant is
// known, and starting otherwise would drop it.

import { isOptics, opticsChoices, type Optics } from '../render/optics';

import { EXPERIMENT_SCENES, isExperimentId } from './experiment_scenes';

export type Mode = 'simulation' | 'game' | 'lab';

export interface LaunchParams {
  /** The scene named by ?scene=, or null to use the mode's own scene (sceneFor). */
  scene: string | null;
  seed: number;
  /** The mode named by ?mode=, or null to show the start screen. */
  mode: Mode | null;
  /** Seconds of simulated time in a game round. */
  timeLimit: number;
  /** ?quality= as given (not yet checked against quality.json), or null. */
  quality: string | null;
  /** The imaging mode named by ?optics=, or null for the remembered setting. */
  optics: Optics | null;
  /** The lab's guided experiment (?experiment=), or null. */
  experiment: string | null;
}

const DEFAULT_SCENE = 'demo';
/** The scene a game round is played in when ?scene= is not given. */
const GAME_SCENE = 'game';
/** The lab's slide when neither ?scene= nor an experiment names one. */
const LAB_SCENE = 'blood-film';
export const DEFAULT_SEED = 1;
/** Thesis 3.3.2: "The user plays as an amoeboid cell that has 90 seconds to increase its score." */
const DEFAULT_TIME_LIMIT = 90;
const MIN_TIME_LIMIT = 1;
const MAX_TIME_LIMIT = 3600;

export class ParamError extends Error {
  override name = 'ParamError';
}

export function sceneFor(params: Pick<LaunchParams, 'scene'> & Partial<Pick<LaunchParams, 'experiment'>>, mode: Mode): string {
  if (params.scene) return params.scene;
  if (mode === 'lab') return (params.experiment && isExperimentId(params.experiment) && EXPERIMENT_SCENES[params.experiment]) || LAB_SCENE;
  return mode === 'game' ? GAME_SCENE : DEFAULT_SCENE;
}

/** The parameters parseLaunchParams reads. */
const NAMES = ['scene', 'seed', 'mode', 'experiment', 'timeLimit', 'quality', 'optics'] as const;
/** The page's own parameters besides those (main.ts, embed/iframe_protocol.ts). */
const PAGE_NAMES = ['muted', 'embed', 'allow'] as const;
/** Longer names are refused before they are fetched or echoed in full in the error card. */
const MAX_SCENE_NAME = 64;

/** ?timeLimit=, seconds (the default when absent). */
export function parseTimeLimit(limitText: string | null): number {
  if (limitText === null) return DEFAULT_TIME_LIMIT;
  const v = Number(limitText);
  if (!/^\d+(\.\d+)?$/.test(limitText) || !(v >= MIN_TIME_LIMIT && v <= MAX_TIME_LIMIT)) {
    throw new ParamError(
      `invalid ?timeLimit=${JSON.stringify(limitText)}: the round length is a number of seconds from ${MIN_TIME_LIMIT} to ${MAX_TIME_LIMIT}, e.g. ?timeLimit=30`,
    );
  }
  return v;
}

/** Whether the page opens on the start screen: no mode named (?experiment= names the lab). Whether
 * the parameters are valid is parseLaunchParams's to say. */
export function startsOnMenu(search: string): boolean {
  const q = new URLSearchParams(search);
  return q.get('mode') === null && q.get('experiment') === null;
}

export function parseLaunchParams(search: string): LaunchParams {
  const q = new URLSearchParams(search);
  // One value each: "?mode=game&mode=lab" would otherwise play the first and drop the second unsaid.
  for (const name of NAMES) {
    const all = q.getAll(name);
    if (all.length > 1) throw new ParamError(`?${name}= is given ${all.length} times (${all.map((v) => JSON.stringify(v)).join(', ')}): give it once`);
  }
  const scene = q.get('scene');
  // A plain name only: it becomes part of a URL path, so no dots, slashes or escapes.
  if (scene !== null && scene.length > MAX_SCENE_NAME) {
    throw new ParamError(`invalid ?scene= (${scene.length} characters): a scene name is at most ${MAX_SCENE_NAME} characters of a-z, 0-9 and "-"`);
  }
  if (scene !== null && !/^[a-z0-9-]+$/.test(scene)) {
    throw new ParamError(`invalid ?scene=${JSON.stringify(scene)}: a scene name uses only a-z, 0-9 and "-"`);
  }
  const seedText = q.get('seed');
  let seed = DEFAULT_SEED;
  if (seedText !== null) {
    if (!/^\d+$/.test(seedText) || Number(seedText) > 0xffffffff) {
      throw new ParamError(`invalid ?seed=${JSON.stringify(seedText)}: the seed is an integer from 0 to 4294967295`);
    }
    seed = Number(seedText);
  }
  const modeText = q.get('mode');
  let mode: Mode | null = null;
  if (modeText !== null) {
    if (modeText !== 'simulation' && modeText !== 'game' && modeText !== 'lab') {
      throw new ParamError(`invalid ?mode=${JSON.stringify(modeText)}: the mode is "simulation", "game" or "lab"`);
    }
    mode = modeText;
  }
  const experiment = q.get('experiment');
  if (experiment !== null) {
    if (!isExperimentId(experiment)) {
      throw new ParamError(
        `invalid ?experiment=${JSON.stringify(experiment)}: the experiments are ${Object.keys(EXPERIMENT_SCENES)
          .map((id) => `"${id}"`)
          .join(', ')}`,
      );
    }
    if (mode !== null && mode !== 'lab') throw new ParamError(`?experiment= belongs to the lab: use ?mode=lab or leave ?mode= out`);
    mode = 'lab';
  }
  const timeLimit = parseTimeLimit(q.get('timeLimit'));
  const quality = q.get('quality');
  const opticsText = q.get('optics');
  if (opticsText !== null && !isOptics(opticsText)) {
    throw new ParamError(`invalid ?optics=${JSON.stringify(opticsText)}: the imaging mode is one of ${opticsChoices()}`);
  }
  return { scene, seed, mode, timeLimit, quality, optics: opticsText, experiment };
}

/** ?muted=1 / ?muted=0: start muted or not, over the saved setting; null when absent. */
export function parseMuted(search: string): boolean | null {
  const v = new URLSearchParams(search).get('muted');
  if (v === null) return null;
  if (v !== '0' && v !== '1') throw new ParamError(`invalid ?muted=${JSON.stringify(v)}: expected 1 or 0`);
  return v === '1';
}

/** The error the page would stop on for `search` (parseLaunchParams, parseMuted), or null. */
export function launchError(search: string): unknown {
  try {
    parseLaunchParams(search);
    parseMuted(search);
    return null;
  } catch (e) {
    return e;
  }
}

/** A notice naming the parameters of `search` the page does not read, with the known ones (and
 * the one meant, for a near miss), or null when every name is known. */
export function unknownParamsNotice(search: string): string | null {
  const known: readonly string[] = [...NAMES, ...PAGE_NAMES];
  const unknown = [...new Set(new URLSearchParams(search).keys())].filter((k) => !known.includes(k));
  if (unknown.length === 0) return null;
  const named = unknown.slice(0, 3).map((k) => {
    const short = k.length > 24 ? `${k.slice(0, 24)}…` : k;
    const meant = known.find((n) => editDistance(n.toLowerCase(), k.toLowerCase()) <= 2);
    return `?${short}=${meant ? ` (did you mean ?${meant}=?)` : ''}`;
  });
  const more = unknown.length > 3 ? ` and ${unknown.length - 3} more` : '';
  return `Unknown parameter${unknown.length > 1 ? 's' : ''} ${named.join(', ')}${more} ignored. The parameters are ${known.join(', ')}.`;
}

/** Levenshtein distance: the fewest one-letter insertions, deletions or changes from a to b. */
function editDistance(a: string, b: string): number {
  let row = Array.from({ length: b.length + 1 }, (_, j) => j);
  for (let i = 1; i <= a.length; i++) {
    const next = [i];
    for (let j = 1; j <= b.length; j++) next[j] = Math.min(row[j]! + 1, next[j - 1]! + 1, row[j - 1]! + (a[i - 1] === b[j - 1] ? 0 : 1));
    row = next;
  }
  return row[b.length]!;
}
