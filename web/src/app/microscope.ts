// What a scene's slide shows, for people (docs/lab.md): micrometres per world unit, the time-lapse
// factor and a display name per entry of the scene's lists. Read from the scene text the page
// already fetched, once per scene: it is static data the core checks (scene.cpp rejects a bad
// block before any world exists) but never simulates, so it is not in the per-frame state buffer,
// whose bytes (and so every existing scene's state hash) stay as they were.

/** The kinds of objects a scene lists, in the order the core gives out their ids. */
export type ObjectKind = 'amoeba' | 'rigidCell' | 'platelet' | 'agar';

export interface Microscope {
  micrometresPerUnit: number;
  /** Seconds of the organisms' life one simulated second shows: "×30" is a 30-fold time-lapse. */
  timeFactor: number;
  /** Display name and object count of every entry of the scene's lists, per kind, in list order. */
  groups: Record<ObjectKind, { name: string; objects: number }[]>;
}

/** What a kind is called when its scene names nothing: what it looks like, not the thesis's term
 * (the thesis's "platelets" are drawn as red blood cells). */
export const KIND_NAMES: Readonly<Record<ObjectKind, string>> = {
  amoeba: 'amoeboid cell',
  rigidCell: 'paramecium',
  platelet: 'red blood cell',
  agar: 'agar pellet',
};

interface SceneEntry {
  count?: unknown;
  at?: unknown;
}

interface SceneDoc {
  amoebas?: unknown;
  platelets?: unknown;
  agar?: unknown;
  rigidCells?: unknown;
  microscope?: { micrometresPerUnit?: unknown; timeFactor?: unknown; names?: Record<string, unknown> };
}

const LISTS: readonly [ObjectKind, 'amoebas' | 'rigidCells' | 'platelets' | 'agar'][] = [
  ['amoeba', 'amoebas'],
  ['rigidCell', 'rigidCells'],
  ['platelet', 'platelets'],
  ['agar', 'agar'],
];

/** The microscope block of a scene the core has accepted (its defaults where a field is left out:
 * 1 µm per unit, ×1, the kinds' own names). */
export function readMicroscope(sceneText: string): Microscope {
  const doc = JSON.parse(sceneText) as SceneDoc;
  const m = doc.microscope ?? {};
  const groups = { amoeba: [], rigidCell: [], platelet: [], agar: [] } as Microscope['groups'];
  for (const [kind, key] of LISTS) {
    const list = Array.isArray(doc[key]) ? (doc[key] as SceneEntry[]) : [];
    const names = m.names?.[key];
    list.forEach((e, i) => {
      const name = Array.isArray(names) && typeof names[i] === 'string' ? names[i] : KIND_NAMES[kind];
      // An amoeba entry is one cell; a group has `count` placed objects or one per `at` point.
      const objects = kind === 'amoeba' ? 1 : (typeof e.count === 'number' ? e.count : 0) + (Array.isArray(e.at) ? e.at.length : 0);
      groups[kind].push({ name, objects });
    });
  }
  return {
    micrometresPerUnit: typeof m.micrometresPerUnit === 'number' ? m.micrometresPerUnit : 1,
    timeFactor: typeof m.timeFactor === 'number' ? m.timeFactor : 1,
    groups,
  };
}

/** The display name of object `id` of `kind`. The core numbers objects from 1 as it builds them:
 * amoebas, then rigid cells, platelets and agar, each list's entries in order (world.cpp
 * `populate`), so an id says which entry it came from. Objects made later (none yet) get their
 * kind's name. */
export function objectName(m: Microscope, kind: ObjectKind, id: number): string {
  let next = 1;
  for (const [k] of LISTS) {
    for (const g of m.groups[k]) {
      if (k === kind && id >= next && id < next + g.objects) return g.name;
      next += g.objects;
    }
  }
  return KIND_NAMES[kind];
}

/** A length in world units as micrometres. */
export function micrometres(m: Microscope, units: number): number {
  return units * m.micrometresPerUnit;
}

/** The time factor as a time-lapse film shows it: "×30", "×0.5", "×1". */
export function formatTimeFactor(f: number): string {
  return `×${Number(f.toPrecision(3))}`;
}
