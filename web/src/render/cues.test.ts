// Absorption cues: which events make them, how they spread and fade, and when they go.
import { describe, expect, it } from 'vitest';
import { cueForEvent, cueShape, CueList, MAX_CUES, PUFF_SECONDS, RIPPLE_SECONDS } from './cue_rules';
import { EventType, ObjectKind } from '../core/state_layout';

describe('cues from events', () => {
  it('make a ripple when absorption starts and a puff when consumption finishes, nothing else', () => {
    expect(cueForEvent(EventType.AbsorptionStarted, ObjectKind.Agar, 1.2, 3, 4, 10)).toMatchObject({
      kind: 'ripple',
      x: 3,
      y: 4,
      start: 10,
      duration: RIPPLE_SECONDS,
    });
    expect(cueForEvent(EventType.Consumed, ObjectKind.RigidCell, 30, 0, 0, 2)).toMatchObject({ kind: 'puff', duration: PUFF_SECONDS });
    for (const t of [EventType.ParticleLeaked, EventType.Absorbed, EventType.ImproperEntry, EventType.AbsorptionFailed])
      expect(cueForEvent(t, ObjectKind.Agar, 1, 0, 0, 0)).toBeNull();
    expect(cueForEvent(EventType.Consumed, ObjectKind.Particle, 1, 0, 0, 0)).toBeNull();
  });

  it('size the cue by the object (full-size area → radius), a rigid cell larger than agar', () => {
    const agar = cueForEvent(EventType.Consumed, ObjectKind.Agar, Math.PI * 0.36, 0, 0, 0)!;
    const rigid = cueForEvent(EventType.Consumed, ObjectKind.RigidCell, Math.PI * 9, 0, 0, 0)!;
    expect(agar.radius).toBeCloseTo(0.6, 6);
    expect(rigid.radius).toBeCloseTo(3, 6);
    // An older core without the size word still gets a sensible cue.
    expect(cueForEvent(EventType.Consumed, ObjectKind.Agar, 0, 0, 0, 0)!.radius).toBeGreaterThan(0);
  });
});

describe('cue shape over its life', () => {
  const ripple = cueForEvent(EventType.AbsorptionStarted, ObjectKind.Agar, 1, 0, 0, 0)!;
  const puff = cueForEvent(EventType.Consumed, ObjectKind.RigidCell, 20, 0, 0, 0)!;

  it('spreads and fades to nothing, staying subtle', () => {
    for (const cue of [ripple, puff]) {
      const a = cueShape(cue, 0.1, false),
        b = cueShape(cue, 0.6, false),
        end = cueShape(cue, 1, false);
      expect(b.radius).toBeGreaterThan(a.radius);
      expect(b.alpha).toBeLessThan(a.alpha);
      expect(end.alpha).toBeCloseTo(0, 9);
      for (let p = 0; p <= 1; p += 0.05) expect(cueShape(cue, p, false).alpha).toBeLessThanOrEqual(0.6);
    }
  });

  it('with reduced motion only fades, at a fixed size', () => {
    expect(cueShape(ripple, 0.1, true).radius).toBeCloseTo(cueShape(ripple, 0.9, true).radius, 9);
    expect(cueShape(puff, 0.9, true).alpha).toBeLessThan(cueShape(puff, 0.2, true).alpha);
  });
});

describe('cue list', () => {
  it('drops cues when their time is up, and all of them when time runs backwards (a new world)', () => {
    const list = new CueList();
    list.add(cueForEvent(EventType.AbsorptionStarted, ObjectKind.Agar, 1, 0, 0, 1)!);
    list.add(cueForEvent(EventType.Consumed, ObjectKind.Agar, 1, 0, 0, 1)!);
    list.prune(1 + RIPPLE_SECONDS * 0.5);
    expect(list.cues).toHaveLength(2);
    list.prune(1 + RIPPLE_SECONDS + 0.01);
    expect(list.cues.map((c) => c.kind)).toEqual(['puff']);
    list.prune(0.2);
    expect(list.cues).toHaveLength(0);
  });

  it('caps how many live at once', () => {
    const list = new CueList();
    for (let i = 0; i < MAX_CUES + 10; i++) list.add(cueForEvent(EventType.Consumed, ObjectKind.Agar, 1, i, 0, 0)!);
    expect(list.cues).toHaveLength(MAX_CUES);
    expect(list.cues[0]!.x).toBe(10); // the oldest went first
  });
});
