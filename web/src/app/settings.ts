// Player settings and best scores, remembered in localStorage. Every read is validated (a
// hand-edited or older value falls back field by field) and every access survives a storage that
// throws (private windows, disabled cookies).
import { DEFAULT_OPTICS, isOptics, type Optics } from '../render/optics';

export interface Settings {
  /** A quality level name, "auto", or null for quality.json's default. */
  quality: string | null;
  /** Blur, the out-of-focus background layer and film grain (the costliest parts of the picture),
   * and the game's feedback effects (ui/juice.ts). */
  effects: boolean;
  /** Less motion: no film-grain flicker, no drifting background, no animated UI. */
  reducedMotion: boolean;
  /** The FPS / physics-time overlay (also toggled with F). */
  showFps: boolean;
  /** Master volume of the sound, 0 … 1. */
  volume: number;
  /** Sound effects (swallowing, digesting, score, the clock, UI clicks). */
  sounds: boolean;
  /** The quiet ambient bed (water, the lamp's hum); off by default. */
  ambience: boolean;
  /** All sound off (also toggled with M and the HUD's speaker button). */
  muted: boolean;
  /** The microscope's imaging mode (also cycled with O). */
  optics: Optics;
  /** The chemistry overlay: a faint colour map of the chemical field, in scenes that have one (also C). */
  chemistry: boolean;
  /** A short vibration when the cell swallows something (touch devices); off by default. */
  vibrate: boolean;
}

export const SETTINGS_KEY = 'phago.settings.v1';

export type KeyValueStore = Pick<Storage, 'getItem' | 'setItem'>;

export function defaultSettings(prefersReducedMotion = false): Settings {
  return {
    quality: null,
    effects: true,
    reducedMotion: prefersReducedMotion,
    showFps: false,
    volume: 0.8,
    sounds: true,
    ambience: false,
    muted: false,
    optics: DEFAULT_OPTICS,
    chemistry: false,
    vibrate: false,
  };
}

/** The page's localStorage, or null when it is unavailable. */
export function browserStore(): KeyValueStore | null {
  try {
    const s = window.localStorage;
    return s ?? null;
  } catch {
    return null;
  }
}

export function loadSettings(store: KeyValueStore | null, defaults: Settings): Settings {
  const out = { ...defaults };
  let raw: string | null;
  try {
    raw = store?.getItem(SETTINGS_KEY) ?? null;
  } catch {
    return out;
  }
  if (!raw) return out;
  let j: Record<string, unknown>;
  try {
    j = JSON.parse(raw) as Record<string, unknown>;
  } catch {
    return out;
  }
  if (!j || typeof j !== 'object') return out;
  if (j.quality === null || (typeof j.quality === 'string' && /^[a-z0-9-]{1,32}$/.test(j.quality))) out.quality = j.quality;
  for (const k of ['effects', 'reducedMotion', 'showFps', 'sounds', 'ambience', 'muted', 'chemistry', 'vibrate'] as const)
    if (typeof j[k] === 'boolean') out[k] = j[k];
  if (typeof j.volume === 'number' && j.volume >= 0 && j.volume <= 1) out.volume = j.volume;
  if (isOptics(j.optics)) out.optics = j.optics;
  return out;
}

export function saveSettings(store: KeyValueStore | null, settings: Settings): void {
  try {
    store?.setItem(SETTINGS_KEY, JSON.stringify(settings));
  } catch {
    /* storage full or refused: the setting lasts for this page only */
  }
}

/** Best scores are kept per scene and round length: a 30-second round is not a 90-second one. */
export function bestKey(scene: string, timeLimit: number): string {
  return `phago.best.v1:${scene}:${timeLimit}`;
}

export function loadBest(store: KeyValueStore | null, scene: string, timeLimit: number): number {
  try {
    const v = Number(store?.getItem(bestKey(scene, timeLimit)) ?? 0);
    return Number.isFinite(v) && v > 0 ? Math.floor(v) : 0;
  } catch {
    return 0;
  }
}

/** Stores `score` if it beats the best; returns the best after the round. */
export function recordBest(store: KeyValueStore | null, scene: string, timeLimit: number, score: number): number {
  const best = loadBest(store, scene, timeLimit);
  if (score <= best) return best;
  try {
    store?.setItem(bestKey(scene, timeLimit), String(Math.floor(score)));
  } catch {
    /* not remembered */
  }
  return score;
}
