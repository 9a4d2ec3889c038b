import { describe, expect, it } from 'vitest';
import { CHALLENGES, challengeFor, formatSeconds, isSuccess, isUnlocked, loadRecord, markSuccess, recordTime } from './challenge';

function memoryStore(): { getItem(k: string): string | null; setItem(k: string, v: string): void } {
  const m = new Map<string, string>();
  return { getItem: (k) => m.get(k) ?? null, setItem: (k, v) => void m.set(k, v) };
}

describe('the progression', () => {
  it('opens Game at once, Chase after a first Game success and Survival after a first Chase success', () => {
    const store = memoryStore();
    const open = () => CHALLENGES.filter((c) => isUnlocked(store, c)).map((c) => c.scene);
    expect(open()).toEqual(['game']);
    markSuccess(store, 'game');
    expect(open()).toEqual(['game', 'chase']);
    markSuccess(store, 'chase');
    expect(open()).toEqual(['game', 'chase', 'survival']);
  });

  it('plays an unknown scene as a score round', () => {
    expect(challengeFor('zoo').goal).toBe('score');
    expect(challengeFor('chase').goal).toBe('clear');
    expect(challengeFor('survival').goal).toBe('survive');
  });

  it('counts an engulfed round as no success, except a survival that lasted a minute', () => {
    expect(isSuccess('score', 'engulfed', 40, 30)).toBe(false);
    expect(isSuccess('score', 'time', 40, 90)).toBe(true);
    expect(isSuccess('score', 'time', 0, 90)).toBe(false);
    expect(isSuccess('clear', 'cleared', 0, 50)).toBe(true);
    expect(isSuccess('clear', 'time', 0, 600)).toBe(false);
    expect(isSuccess('survive', 'engulfed', 0, 59)).toBe(false);
    expect(isSuccess('survive', 'engulfed', 0, 61)).toBe(true);
  });
});

describe('records', () => {
  it('keeps the lowest time of a clear scene and the longest of a survive scene', () => {
    const store = memoryStore();
    expect(loadRecord(store, 'chase')).toBeNull();
    expect(recordTime(store, 'chase', 'clear', 50)).toBe(true);
    expect(recordTime(store, 'chase', 'clear', 60)).toBe(false);
    expect(recordTime(store, 'chase', 'clear', 40.04)).toBe(true);
    expect(loadRecord(store, 'chase')).toBe(40);
    expect(recordTime(store, 'survival', 'survive', 50)).toBe(true);
    expect(recordTime(store, 'survival', 'survive', 40)).toBe(false);
    expect(loadRecord(store, 'survival')).toBe(50);
  });

  it('survives a store that throws', () => {
    const broken = {
      getItem: () => {
        throw new Error('denied');
      },
      setItem: () => {
        throw new Error('denied');
      },
    };
    expect(loadRecord(broken, 'chase')).toBeNull();
    expect(recordTime(broken, 'chase', 'clear', 10)).toBe(true);
    expect(isUnlocked(broken, CHALLENGES[1]!)).toBe(false);
  });

  it('writes seconds as "42.3 s" and minutes as "2:05.0"', () => {
    expect(formatSeconds(42.34)).toBe('42.3 s');
    expect(formatSeconds(125)).toBe('2:05.0');
  });

  it('rounds before it splits minutes: 59.97 s is "1:00.0" and 119.97 s "2:00.0", never "1:60.0"', () => {
    expect(formatSeconds(59.97)).toBe('1:00.0');
    expect(formatSeconds(119.97)).toBe('2:00.0');
    expect(formatSeconds(59.94)).toBe('59.9 s');
  });

  it("a stored time past the scene's cap (hand-edited localStorage) is no record", () => {
    const store = memoryStore();
    store.setItem('phago.record.chase', '1e308');
    expect(loadRecord(store, 'chase')).toBeNull();
    store.setItem('phago.record.survival', '3601');
    expect(loadRecord(store, 'survival')).toBeNull();
    store.setItem('phago.record.survival', '3600');
    expect(loadRecord(store, 'survival')).toBe(3600);
  });
});
