// What a scene's slide shows, for people (docs/lab.md): micrometres per world unit, the time-lapse
// factor and a display name per entry of the scene's lists. Read from the scene text the page
// already fetched, once per scene: it is static data the core checks (scene.cpp rejects a bad
// block before any world exists) but never simulates, so it is not in the per-frame state buffer,
// whose bytes (and so every existing scene's state hash) stay as they were.

/** The kinds of objects a scene lists, in the order the core gives out their ids. */
export type ObjectKind = 'amoeba' | 'rigidCell' | 'platelet' | 'agar' | 'bacterium';

export interface Microscope {
  micrometresPerUnit: number;
  /** Seconds of the organisms' life one simulated second shows: "×30" is a 30-fold time-lapse. */
  timeFactor: number;
  /** Display name and object count of every entry of the scene's lists, per kind, in list order;
   * `swims` is false for a bacteria entry of speed 0 (non-motile, as the blood film's cocci). */
  groups: Record<ObjectKind, { name: string; objects: number; swims: boolean }[]>;
}

/** What a kind is called when its scene names nothing: what it looks like, not the thesis's term
 * (the thesis's "platelets" are drawn as red blood cells). */
export const KIND_NAMES: Readonly<Record<ObjectKind, string>> = {
  amoeba: 'amoeboid cell',
  rigidCell: 'paramecium',
  platelet: 'red blood cell',
  agar: 'agar pellet',
  bacterium: 'bacterium',
};

interface SceneEntry {
  count?: unknown;
  at?: unknown;
  speed?: unknown;
}

interface SceneDoc {
  amoebas?: unknown;
  platelets?: unknown;
  agar?: unknown;
  rigidCells?: unknown;
  bacteria?: unknown;
  microscope?: { micrometresPerUnit?: unknown; timeFactor?: unknown; names?: Record<string, unknown> };
}

const LISTS: readonly [ObjectKind, 'amoebas' | 'rigidCells' | 'platelets' | 'agar' | 'bacteria'][] = [
  ['amoeba', 'amoebas'],
  ['rigidCell', 'rigidCells'],
  ['platelet', 'platelets'],
  ['agar', 'agar'],
  ['bacterium', 'bacteria'],
];

/** The microscope block of a scene the core has accepted (its defaults where a field is left out:
 * 1 µm per unit, ×1, the kinds' own names). */
export function readMicroscope(sceneText: string): Microscope {
  const doc = JSON.parse(sceneText) as SceneDoc;
  const m = doc.microscope ?? {};
  const groups = { amoeba: [], rigidCell: [], platelet: [], agar: [], bacterium: [] } as Microscope['groups'];
  for (const [kind, key] of LISTS) {
    const list = Array.isArray(doc[key]) ? (doc[key] as SceneEntry[]) : [];
    const names = m.names?.[key];
    list.forEach((e, i) => {
      const name = Array.isArray(names) && typeof names[i] === 'string' ? names[i] : KIND_NAMES[kind];
      // An amoeba entry is one cell; a group has `count` placed objects or one per `at` point.
      const objects = kind === 'amoeba' ? 1 : (typeof e.count === 'number' ? e.count : 0) + (Array.isArray(e.at) ? e.at.length : 0);
      groups[kind].push({ name, objects, swims: !(kind === 'bacterium' && e.speed === 0) });
    });
  }
  return {
    micrometresPerUnit: typeof m.micrometresPerUnit === 'number' ? m.micrometresPerUnit : 1,
    timeFactor: typeof m.timeFactor === 'number' ? m.timeFactor : 1,
    groups,
  };
}

/** The entry of the scene's lists object `id` of `kind` came from, or null. The core numbers
 * objects from 1 as it builds them: amoebas, then rigid cells, platelets, agar and bacteria, each
 * list's entries in order (world.cpp `populate`), so an id says which entry it came from. An object
 * made later (a bacterium or a cell born of a division) takes its kind's entry when the kind has
 * only one, since the state buffer does not say which entry its mother came from. */
export function objectGroup(m: Microscope, kind: ObjectKind, id: number): Microscope['groups'][ObjectKind][number] | null {
  let next = 1;
  for (const [k] of LISTS) {
    for (const g of m.groups[k]) {
      if (k === kind && id >= next && id < next + g.objects) return g;
      next += g.objects;
    }
  }
  return id >= next && m.groups[kind].length === 1 ? m.groups[kind][0]! : null;
}

/** The display name of object `id` of `kind` (objectGroup's, else the kind's own). */
export function objectName(m: Microscope, kind: ObjectKind, id: number): string {
  return objectGroup(m, kind, id)?.name ?? KIND_NAMES[kind];
}

/** A length in world units as micrometres. */
export function micrometres(m: Microscope, units: number): number {
  return units * m.micrometresPerUnit;
}

/** The time factor as a time-lapse film shows it: "×30", "×0.5", "×1". */
export function formatTimeFactor(f: number): string {
  return `×${Number(f.toPrecision(3))}`;
}

/** What a scene's time factor is called: "time-lapse" (faster than life) or "slow motion". */
export function timeFactorName(f: number): 'time-lapse' | 'slow motion' {
  return f < 1 ? 'slow motion' : 'time-lapse';
}
