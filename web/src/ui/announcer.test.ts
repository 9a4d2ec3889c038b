import { describe, expect, it } from 'vitest';
import { ANNOUNCE_SECONDS, ScoreAnnouncer } from './announcer';

describe('ScoreAnnouncer', () => {
  it('says nothing for the starting 0 and announces the first change at once', () => {
    const a = new ScoreAnnouncer();
    expect(a.next(0, 0)).toBeNull();
    expect(a.next(5, 1)).toBe('Score 5');
  });

  it('announces at most once every few seconds, then the latest score only', () => {
    const a = new ScoreAnnouncer();
    expect(a.next(5, 10)).toBe('Score 5');
    expect(a.next(10, 10.5)).toBeNull();
    expect(a.next(15, 10 + ANNOUNCE_SECONDS - 0.01)).toBeNull();
    expect(a.next(15, 10 + ANNOUNCE_SECONDS)).toBe('Score 15');
    expect(a.next(15, 100)).toBeNull(); // unchanged: silent
  });

  it('starts over for a new round', () => {
    const a = new ScoreAnnouncer();
    expect(a.next(40, 1)).toBe('Score 40');
    a.reset();
    expect(a.next(0, 1.5)).toBeNull();
    expect(a.next(5, 1.6)).toBe('Score 5');
  });
});
