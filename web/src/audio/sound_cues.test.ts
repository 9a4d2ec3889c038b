// The mapping from the state buffer's events and the round's clock to sounds.
import { describe, expect, it } from 'vitest';
import { AmoebaFlag, EventType, ObjectKind } from '../core/state_layout';
import { SoundCues, type CueFrame } from './sound_cues';

const PLAYER = 7;

function frame(patch: Partial<CueFrame> = {}): CueFrame {
  return { player: PLAYER, events: [], flags: 0, inside: 0, areaConsumed: 0, startArea: 100, scored: true, timeLeft: 60, ...patch };
}

describe('sound cues', () => {
  it('plays contact, and a different swallow for agar and for a paramecium, for the player only', () => {
    const c = new SoundCues();
    expect(c.frame(frame({ events: [{ type: EventType.AbsorptionStarted, kind: ObjectKind.Agar, cell: PLAYER }] })).play).toEqual(['contact']);
    expect(c.frame(frame({ events: [{ type: EventType.Absorbed, kind: ObjectKind.Agar, cell: PLAYER }] })).play).toEqual(['swallowAgar']);
    expect(c.frame(frame({ events: [{ type: EventType.Absorbed, kind: ObjectKind.RigidCell, cell: PLAYER }] })).play).toEqual(['swallowCell']);
    // Another cell's events, leaks and failures are silent.
    expect(
      c.frame(
        frame({
          events: [
            { type: EventType.Absorbed, kind: ObjectKind.RigidCell, cell: PLAYER + 1 },
            { type: EventType.ParticleLeaked, kind: ObjectKind.Particle, cell: PLAYER },
            { type: EventType.AbsorptionFailed, kind: ObjectKind.Agar, cell: PLAYER },
          ],
        }),
      ).play,
    ).toEqual([]);
  });

  it('plays each cue once a frame however many events there are', () => {
    const c = new SoundCues();
    const agar = { type: EventType.Absorbed, kind: ObjectKind.Agar, cell: PLAYER };
    expect(c.frame(frame({ events: [agar, agar, agar] })).play).toEqual(['swallowAgar']);
  });

  it('scores a consumption in a round only, and sounds growth at each tenth of the start area', () => {
    const consumed = { type: EventType.Consumed, kind: ObjectKind.Agar, cell: PLAYER };
    const c = new SoundCues();
    expect(c.frame(frame({ events: [consumed], areaConsumed: 4 })).play).toEqual(['score']);
    expect(c.frame(frame({ events: [consumed], areaConsumed: 10 })).play).toEqual(['score', 'grow']);
    expect(c.frame(frame({ events: [consumed], areaConsumed: 15 })).play).toEqual(['score']);
    expect(c.frame(frame({ events: [consumed], areaConsumed: 31 })).play).toEqual(['score', 'grow']);
    const sandbox = new SoundCues();
    expect(sandbox.frame(frame({ scored: false, events: [consumed], areaConsumed: 12 })).play).toEqual(['grow']);
  });

  it('holds the digest tone while consuming with something inside, and stops it otherwise', () => {
    const c = new SoundCues();
    expect(c.frame(frame({ flags: AmoebaFlag.Consuming, inside: 1 })).digest).toBe(true);
    expect(c.frame(frame({ flags: AmoebaFlag.Consuming | AmoebaFlag.Moving, inside: 2 })).digest).toBe(true);
    expect(c.frame(frame({ flags: AmoebaFlag.Consuming, inside: 0 })).digest).toBe(false);
    expect(c.frame(frame({ flags: 0, inside: 1 })).digest).toBe(false);
    expect(c.frame(frame({ player: null, flags: AmoebaFlag.Consuming, inside: 1 })).digest).toBe(false);
  });

  it('ticks once per whole second in the last ten seconds, then plays the end once', () => {
    const c = new SoundCues();
    const ticks: number[] = [];
    let ends = 0;
    // 60 frames a second from 12 s left to past the end.
    for (let t = 12; t > -0.5; t -= 1 / 60) {
      const out = c.frame(frame({ timeLeft: Math.max(0, t) }));
      if (out.play.includes('tick')) ticks.push(Math.ceil(t));
      if (out.play.includes('end')) ends++;
    }
    expect(ticks).toEqual([10, 9, 8, 7, 6, 5, 4, 3, 2, 1]);
    expect(ends).toBe(1);
  });

  it('plays no clock outside a round, and starts over after reset', () => {
    const c = new SoundCues();
    expect(c.frame(frame({ scored: false, timeLeft: 0 })).play).toEqual([]);
    expect(c.frame(frame({ timeLeft: 0 })).play).toEqual(['end']);
    expect(c.frame(frame({ timeLeft: 0 })).play).toEqual([]);
    c.reset();
    expect(c.frame(frame({ timeLeft: 5 })).play).toEqual(['tick']);
    expect(c.frame(frame({ timeLeft: 4.99 })).play).toEqual([]);
    expect(c.frame(frame({ timeLeft: 0 })).play).toEqual(['end']);
  });
});
