// Settings and best scores in localStorage, validated on every read.
import { describe, expect, it } from 'vitest';
import { bestKey, defaultSettings, loadBest, loadSettings, recordBest, saveSettings, SETTINGS_KEY, type KeyValueStore } from './settings';
import { fnv1aWords, hashHex } from './state_hash';

function memoryStore(): KeyValueStore & { data: Map<string, string> } {
  const data = new Map<string, string>();
  return { data, getItem: (k) => data.get(k) ?? null, setItem: (k, v) => void data.set(k, v) };
}

describe('settings', () => {
  it('round-trips through the store', () => {
    const store = memoryStore();
    const s = {
      quality: 'low',
      effects: false,
      reducedMotion: true,
      showFps: true,
      volume: 0.35,
      sounds: false,
      ambience: true,
      muted: true,
      optics: 'dic' as const,
      chemistry: true,
      vibrate: true,
    };
    saveSettings(store, s);
    expect(loadSettings(store, defaultSettings())).toEqual(s);
  });

  it('falls back field by field on bad values, and on a store that throws', () => {
    const store = memoryStore();
    store.setItem(SETTINGS_KEY, JSON.stringify({ quality: '../x', effects: 'yes', showFps: true, volume: 7, muted: 'no', optics: 'sepia' }));
    expect(loadSettings(store, defaultSettings(true))).toEqual({ ...defaultSettings(true), showFps: true });
    store.setItem(SETTINGS_KEY, '{not json');
    expect(loadSettings(store, defaultSettings())).toEqual(defaultSettings());
    const broken: KeyValueStore = {
      getItem: () => {
        throw new Error('denied');
      },
      setItem: () => {
        throw new Error('denied');
      },
    };
    expect(loadSettings(broken, defaultSettings())).toEqual(defaultSettings());
    expect(() => saveSettings(broken, defaultSettings())).not.toThrow();
    expect(loadSettings(null, defaultSettings())).toEqual(defaultSettings());
  });

  it('keeps sound quiet-friendly by default: effects on, ambience off, not muted, whatever the motion preference', () => {
    for (const reduced of [false, true]) {
      const d = defaultSettings(reduced);
      expect([d.sounds, d.ambience, d.muted]).toEqual([true, false, false]);
      expect(d.volume).toBeGreaterThan(0);
    }
  });
});

describe('vibration', () => {
  it('is off by default, whatever the motion preference, and remembered when turned on', () => {
    for (const reduced of [false, true]) expect(defaultSettings(reduced).vibrate).toBe(false);
    const store = memoryStore();
    saveSettings(store, { ...defaultSettings(), vibrate: true });
    expect(loadSettings(store, defaultSettings()).vibrate).toBe(true);
  });
});

describe('best scores', () => {
  it('keeps the best per scene and round length', () => {
    const store = memoryStore();
    expect(loadBest(store, 'game', 90)).toBe(0);
    expect(recordBest(store, 'game', 90, 120)).toBe(120);
    expect(recordBest(store, 'game', 90, 80)).toBe(120);
    expect(recordBest(store, 'game', 30, 80)).toBe(80);
    expect(loadBest(store, 'game', 90)).toBe(120);
    expect(store.data.get(bestKey('game', 90))).toBe('120');
    store.setItem(bestKey('demo', 90), 'NaN');
    expect(loadBest(store, 'demo', 90)).toBe(0);
  });
});

describe('state hash (FNV-1a over the words)', () => {
  it('matches the FNV-1a reference values for bytes', () => {
    expect(hashHex(fnv1aWords(new Uint32Array(0)))).toBe('811c9dc5');
    // "abcd" as one little-endian word.
    expect(hashHex(fnv1aWords(new Uint32Array([0x64636261])))).toBe('ce3479bd');
  });

  it('hashes a window of the words and tells neighbours apart', () => {
    const w = new Uint32Array([7, 1, 2, 3, 9]);
    expect(fnv1aWords(w, 1, 3)).toBe(fnv1aWords(new Uint32Array([1, 2, 3])));
    expect(fnv1aWords(new Uint32Array([1, 2]))).not.toBe(fnv1aWords(new Uint32Array([2, 1])));
  });
});
