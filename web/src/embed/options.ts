// Embed options: what mount(), <phago-game> attributes and the hosted page's URL accept. Every value
// is checked here (through the same rules as the page's URL, app/url_params.ts); a bad one throws an
// EmbedOptionError naming the option and the value.
import { ParamError, parseLaunchParams, type LaunchParams } from '../app/url_params';
import { isOptics, opticsChoices, type Optics } from '../render/optics';

export interface PhagoOptions {
  /** 'game' (a timed round, scored), 'simulation' (the sandbox) or 'lab' (docs/lab.md); omitted: the start screen. */
  mode?: 'game' | 'simulation' | 'lab' | null;
  /** A scene of scenes/<name>.json; default "game" for the game, "demo" for the simulation. */
  scene?: string | null;
  /** A level of quality.json ("low", "medium", "high", …) or "auto"; default: quality.json's. */
  quality?: string | null;
  /** 0 … 4294967295, the seed of all randomness; same seed, same world. Default 1. */
  seed?: number | string | null;
  /** Seconds of simulated time in a game round, 1 … 3600. Default 90. */
  timeLimit?: number | string | null;
  /** Where scenes/ and quality.json are fetched from (default: next to the module, or the
   * site's base on the hosted page). */
  assetsUrl?: string | null;
  /** Start with the sound muted (true, or "true"/"" as an attribute; "false" unmutes). Default: the
   * player's saved setting (unmuted). */
  muted?: boolean | string | null;
  /** The imaging mode: "brightfield", "phase", "darkfield" or "dic". Default: the player's saved
   * setting (bright field). */
  optics?: string | null;
  /** A guided experiment of the lab (docs/lab.md), e.g. "division"; implies mode "lab". Default: none. */
  experiment?: string | null;
}

export const OPTION_NAMES = ['mode', 'scene', 'quality', 'seed', 'timeLimit', 'assetsUrl', 'muted', 'optics', 'experiment'] as const;

export class EmbedOptionError extends Error {
  override name = 'EmbedOptionError';
}

/** The `muted` option: true / false, or null when not given; throws EmbedOptionError. */
export function mutedOption(options: { muted?: unknown } | null | undefined): boolean | null {
  const v = options?.muted;
  if (v === undefined || v === null) return null;
  if (v === true || v === 'true' || v === '') return true;
  if (v === false || v === 'false') return false;
  throw new EmbedOptionError(`invalid Phago option muted=${JSON.stringify(v)}: expected true or false`);
}

/** An imaging mode given to setOptics() or the iframe's `optics` command; throws EmbedOptionError. */
export function opticsOption(v: unknown): Optics {
  if (isOptics(v)) return v;
  throw new EmbedOptionError(`invalid Phago optics ${JSON.stringify(v)}: the imaging mode is one of ${opticsChoices()}`);
}

/** The options of restart(next): `next` over the current ones. Naming another mode than the lab's
 * leaves the lab's experiment behind (it would otherwise refuse the mode); everything else is kept. */
export function mergeOptions(current: PhagoOptions, next: PhagoOptions): PhagoOptions {
  const merged = { ...current, ...next };
  if ('mode' in next && next.mode !== 'lab' && !('experiment' in next)) merged.experiment = null;
  return merged;
}

/** Checked launch parameters from options; throws EmbedOptionError. */
export function validateOptions(options: unknown): LaunchParams {
  if (options === undefined || options === null) options = {};
  if (typeof options !== 'object' || Array.isArray(options)) throw new EmbedOptionError('Phago options must be an object, e.g. { mode: "game" }');
  const o = options as Record<string, unknown>;
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(o)) {
    if (!(OPTION_NAMES as readonly string[]).includes(k)) {
      throw new EmbedOptionError(`unknown Phago option "${k}": the options are ${OPTION_NAMES.join(', ')}`);
    }
    if (v === undefined || v === null || k === 'assetsUrl' || k === 'muted') continue;
    if (typeof v !== 'string' && typeof v !== 'number')
      throw new EmbedOptionError(`invalid Phago option ${k}=${JSON.stringify(v)}: expected a string or a number`);
    q.set(k, String(v));
  }
  mutedOption(o);
  if (o.assetsUrl !== undefined && o.assetsUrl !== null && typeof o.assetsUrl !== 'string')
    throw new EmbedOptionError('invalid Phago option assetsUrl: expected a URL string');
  if (q.get('quality') !== null && !/^[a-z0-9-]+$/.test(q.get('quality')!)) {
    throw new EmbedOptionError(`invalid Phago option quality=${JSON.stringify(q.get('quality'))}: a quality level name or "auto"`);
  }
  try {
    return parseLaunchParams(q.toString());
  } catch (e) {
    if (e instanceof ParamError) throw new EmbedOptionError(e.message.replace(/^invalid \?(\w+)=/, 'invalid Phago option $1='));
    throw e;
  }
}
