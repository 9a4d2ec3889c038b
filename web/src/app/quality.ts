// Quality levels (public/quality.json, issue 5): the document, the choice between ?quality=, the
// remembered setting and the document's default, and the `auto` controller.
//
// `auto` rule (AutoQuality): physics must fit its frame budget, i.e. the CPU time spent in the
// core's step calls may use at most `budget` (half) of the real time it simulates, the same as
// 8.3 ms of physics in a 16.7 ms frame at 60 Hz. The load is measured over windows of at least
// 2 s and 10 stepped frames, after a warm-up of a few frames following every change.
//   - Down: a window over budget steps one level down at once, and the level left is banned for
//     the rest of the session.
//   - Up: only to a level never left by stepping down, and only when the load is so low that a
//     level `upFactor` (3) times as costly would still fit; during the first 8 s one such window
//     suffices (the initial probe), afterwards the load must stay that low for 20 s in a row.
// Because a level, once left downward, is never entered again, the controller cannot oscillate:
// it makes at most 2 × (levels − 1) changes in a session.

export const AUTO = 'auto';

export interface QualityLevel {
  name: string;
  label: string;
  description: string;
  substeps: number;
  /** The other fields go to the core unchanged (phago_world_set_quality validates them). */
  [field: string]: unknown;
}

export interface QualityDoc {
  default: string;
  /** From the cheapest to the most accurate. */
  levels: QualityLevel[];
}

export function parseQualityDoc(text: string): QualityDoc {
  let j: unknown;
  try {
    j = JSON.parse(text);
  } catch (e) {
    throw new Error(`quality.json is not valid JSON: ${(e as Error).message}`, { cause: e });
  }
  const doc = j as { format?: unknown; default?: unknown; levels?: unknown };
  if (!doc || doc.format !== 'phago-quality' || !Array.isArray(doc.levels) || doc.levels.length === 0) {
    throw new Error('quality.json: expected {"format": "phago-quality", "levels": [...]}');
  }
  const levels = doc.levels.map((l: unknown, i: number) => {
    const level = l as QualityLevel;
    if (!level || typeof level.name !== 'string' || !/^[a-z0-9-]+$/.test(level.name) || level.name === AUTO) {
      throw new Error(`quality.json: levels[${i}].name must be a plain name other than "auto"`);
    }
    return {
      ...level,
      label: typeof level.label === 'string' ? level.label : level.name,
      description: typeof level.description === 'string' ? level.description : '',
      substeps: typeof level.substeps === 'number' ? level.substeps : 1,
    };
  });
  const names = levels.map((l) => l.name);
  const def = typeof doc.default === 'string' && names.includes(doc.default) ? doc.default : names[names.length - 1]!;
  return { default: def, levels };
}

export function levelNames(doc: QualityDoc): string[] {
  return doc.levels.map((l) => l.name);
}

export function findLevel(doc: QualityDoc, name: string): QualityLevel | undefined {
  return doc.levels.find((l) => l.name === name);
}

/** The level object as the core takes it (phago_world_set_quality). */
export function levelJson(level: QualityLevel): string {
  return JSON.stringify(level);
}

export interface QualityChoice {
  /** A level name or "auto". */
  choice: string;
  /** A visible message when ?quality= named no level (the choice then falls back). */
  notice: string | null;
}

/** ?quality= wins over the remembered setting, which wins over the document's default. An
 * unknown ?quality= falls back to the setting (or the default) with a notice naming the value. */
export function resolveQualityChoice(fromUrl: string | null, stored: string | null, doc: QualityDoc): QualityChoice {
  const valid = (v: string | null): v is string => v !== null && (v === AUTO || levelNames(doc).includes(v));
  const fallback = valid(stored) ? stored : doc.default;
  if (fromUrl === null) return { choice: fallback, notice: null };
  if (valid(fromUrl)) return { choice: fromUrl, notice: null };
  return {
    choice: fallback,
    notice: `Unknown ?quality=${JSON.stringify(fromUrl)}: use one of ${[...levelNames(doc), AUTO].join(', ')}. Using "${fallback}" instead.`,
  };
}

export interface AutoQualityOptions {
  /** Largest share of real time the physics may use. */
  budget: number;
  /** A window lasts at least this long (wall-clock ms) … */
  windowMs: number;
  /** … and holds at least this many stepped frames. */
  minFrames: number;
  /** Stepped frames ignored after every change (the core re-parameterises, caches refill). */
  warmupFrames: number;
  /** The next level up is assumed to cost this many times the current one. */
  upFactor: number;
  /** How long the load must stay low before stepping up, after the probe. */
  stableMs: number;
  /** During this long after the start, one low window is enough to step up. */
  probeMs: number;
}

const AUTO_DEFAULTS: AutoQualityOptions = {
  budget: 0.5,
  windowMs: 2000,
  minFrames: 10,
  warmupFrames: 6,
  upFactor: 3,
  stableMs: 20000,
  probeMs: 8000,
};

export class AutoQuality {
  /** Index of the active level (0 = cheapest). */
  index: number;
  /** The load of the last complete window (physics ms per simulated ms), or null. */
  lastLoad: number | null = null;
  /** Levels left by stepping down; never entered again. */
  readonly banned = new Set<number>();
  /** Every change, for tests and diagnostics. */
  readonly changes: { from: number; to: number; load: number; atMs: number }[] = [];
  private readonly o: AutoQualityOptions;
  private physicsMs = 0;
  private simMs = 0;
  private wallMs = 0;
  private frames = 0;
  private warmup: number;
  private lowMs = 0;
  private elapsedMs = 0;

  constructor(
    readonly levelCount: number,
    start: number,
    options: Partial<AutoQualityOptions> = {},
  ) {
    this.o = { ...AUTO_DEFAULTS, ...options };
    this.index = Math.max(0, Math.min(levelCount - 1, start));
    this.warmup = this.o.warmupFrames;
  }

  /** Feeds one frame: CPU ms spent stepping, simulated ms stepped, wall-clock ms since the last
   * frame. Returns the new level index when the level should change, else null. */
  sample(physicsMs: number, simulatedMs: number, wallMs: number): number | null {
    if (!(simulatedMs > 0) || !(physicsMs >= 0)) return null; // paused or menu: nothing to learn
    const wall = Number.isFinite(wallMs) && wallMs > 0 ? Math.min(wallMs, 1000) : 0;
    this.elapsedMs += wall;
    if (this.warmup > 0) {
      this.warmup--;
      return null;
    }
    this.physicsMs += physicsMs;
    this.simMs += simulatedMs;
    this.wallMs += wall;
    this.frames++;
    if (this.wallMs < this.o.windowMs || this.frames < this.o.minFrames) return null;
    const load = this.physicsMs / this.simMs;
    const windowMs = this.wallMs;
    this.physicsMs = this.simMs = this.wallMs = this.frames = 0;
    this.lastLoad = load;

    if (load > this.o.budget) {
      this.lowMs = 0;
      if (this.index === 0) return null;
      this.banned.add(this.index);
      return this.change(this.index - 1, load);
    }
    const up = this.index + 1;
    if (up < this.levelCount && !this.banned.has(up) && load * this.o.upFactor <= this.o.budget) {
      this.lowMs += windowMs;
      const need = this.elapsedMs <= this.o.probeMs ? 0 : this.o.stableMs;
      if (this.lowMs >= need) return this.change(up, load);
    } else {
      this.lowMs = 0;
    }
    return null;
  }

  private change(to: number, load: number): number {
    this.changes.push({ from: this.index, to, load, atMs: this.elapsedMs });
    this.index = to;
    this.warmup = this.o.warmupFrames;
    this.lowMs = 0;
    return to;
  }
}
