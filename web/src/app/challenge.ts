// The scenes of the start screen's progression (docs/game.md "Scenes and progression"): what each
// round is for, how it ends, the record kept per scene, and which scenes are open. Pure but for the
// key-value store (localStorage on the page); tested in challenge.test.ts.
import type { KeyValueStore } from './settings';

/** score: the 90 s round, most points; clear: catch every prey, fastest time; survive: last as long as you can. */
export type Goal = 'score' | 'clear' | 'survive';

export interface Challenge {
  scene: string;
  title: string;
  goal: Goal;
  /** One line for the start screen. */
  text: string;
  /** The scene whose first success opens this one (null: always open). */
  after: string | null;
  /** Simulated seconds before a clear or survive round stops anyway. */
  cap: number;
}

export const CHALLENGES: readonly Challenge[] = [
  { scene: 'game', title: 'Game', goal: 'score', after: null, cap: 0, text: '' },
  {
    scene: 'chase',
    title: 'Chase',
    goal: 'clear',
    after: 'game',
    cap: 600,
    text: "David Rogers' film: you are the neutrophil. Catch every bacterium among the red cells, as fast as you can.",
  },
  {
    scene: 'survival',
    title: 'Survival',
    goal: 'survive',
    after: 'chase',
    cap: 3600,
    text: 'Rivals hunt and grow as you do. Eat the small ones, flee the red-marked ones, last as long as you can.',
  },
];

/** The challenge a scene is played as: its own entry, or a score round for any other scene. */
export function challengeFor(scene: string): Challenge {
  return CHALLENGES.find((c) => c.scene === scene) ?? { scene, title: scene, goal: 'score', after: null, cap: 0, text: '' };
}

/** How a round ended. */
export type Outcome = 'time' | 'engulfed' | 'cleared';

/** A round is a success (it opens the next scene) when it was not engulfed and reached its goal:
 * points in a score round, every prey caught in a clear round, a minute in a survive round. */
export function isSuccess(goal: Goal, outcome: Outcome, score: number, seconds: number): boolean {
  if (outcome === 'engulfed') return goal === 'survive' && seconds >= SURVIVE_SUCCESS;
  if (goal === 'clear') return outcome === 'cleared';
  if (goal === 'survive') return seconds >= SURVIVE_SUCCESS;
  return score > 0;
}
export const SURVIVE_SUCCESS = 60;

const doneKey = (scene: string) => `phago.done.${scene}`;
const recordKey = (scene: string) => `phago.record.${scene}`;

function read(store: KeyValueStore | null, key: string): string | null {
  try {
    return store?.getItem(key) ?? null;
  } catch {
    return null;
  }
}

function write(store: KeyValueStore | null, key: string, value: string): void {
  try {
    store?.setItem(key, value);
  } catch {
    /* not remembered */
  }
}

export function markSuccess(store: KeyValueStore | null, scene: string): void {
  write(store, doneKey(scene), '1');
}

export function isUnlocked(store: KeyValueStore | null, c: Challenge): boolean {
  return c.after === null || read(store, doneKey(c.after)) === '1';
}

/** What the start screen shows of one scene of the progression. */
export interface SceneProgress {
  scene: string;
  unlocked: boolean;
  /** Best time, seconds, or null. */
  record: number | null;
}

/** Every scene of the progression: open or not, and its best time. */
export function sceneProgress(store: KeyValueStore | null): SceneProgress[] {
  return CHALLENGES.map((c) => ({ scene: c.scene, unlocked: isUnlocked(store, c), record: loadRecord(store, c.scene) }));
}

/** The best time of a clear (lowest) or survive (longest) scene, seconds, or null. A stored time
 * no round of the scene can reach (past its cap: a hand-edited or foreign value) is no record. */
export function loadRecord(store: KeyValueStore | null, scene: string): number | null {
  const v = Number(read(store, recordKey(scene)));
  const cap = challengeFor(scene).cap;
  return Number.isFinite(v) && v > 0 && (cap <= 0 || v <= cap) ? v : null;
}

/** Keeps `seconds` if it beats the record of `goal`; returns whether it did. */
export function recordTime(store: KeyValueStore | null, scene: string, goal: Goal, seconds: number): boolean {
  const best = loadRecord(store, scene);
  const better = best === null || (goal === 'clear' ? seconds < best : seconds > best);
  if (better) write(store, recordKey(scene), seconds.toFixed(1));
  return better;
}

/** Seconds as the results and the start screen write them: "42.3 s", "2:05.0". */
export function formatSeconds(seconds: number): string {
  // Rounded to tenths first, so 119.97 s reads "2:00.0", not "1:60.0".
  const s = Math.round(Math.max(0, Number.isFinite(seconds) ? seconds : 0) * 10) / 10;
  if (s < 60) return `${s.toFixed(1)} s`;
  const m = Math.floor(s / 60);
  return `${m}:${(s - 60 * m).toFixed(1).padStart(4, '0')}`;
}
