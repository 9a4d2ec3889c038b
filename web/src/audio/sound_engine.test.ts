// The audio graph on a recording fake of the AudioContext API: what is built, what each cue
// schedules, and that nothing sounds before a gesture, while muted or after close.
import { describe, expect, it } from 'vitest';
import { CUE_VOICES, DIGEST_TONE, SoundEngine, type SoundLevels } from './sound_engine';
import type { CueName } from './sound_cues';

class FakeParam {
  value = 0;
  readonly calls: string[] = [];
  setValueAtTime(v: number) {
    this.calls.push('set');
    this.value = v;
    return this;
  }
  linearRampToValueAtTime(v: number) {
    this.calls.push('linear');
    this.value = v;
    return this;
  }
  exponentialRampToValueAtTime(v: number) {
    this.calls.push('exp');
    this.value = v;
    return this;
  }
  setTargetAtTime(v: number) {
    this.calls.push('target');
    this.value = v;
    return this;
  }
  cancelScheduledValues() {
    return this;
  }
}

class FakeNode {
  readonly out: FakeNode[] = [];
  started = 0;
  stopped = 0;
  type = '';
  loop = false;
  buffer: unknown = null;
  readonly gain = new FakeParam();
  readonly frequency = new FakeParam();
  readonly Q = new FakeParam();
  readonly playbackRate = new FakeParam();
  constructor(
    readonly kind: string,
    private readonly ctx: FakeContext,
  ) {
    ctx.nodes.push(this);
  }
  connect(n: FakeNode) {
    this.out.push(n);
    return n;
  }
  start() {
    this.started++;
    this.ctx.starts.push(this);
  }
  stop() {
    this.stopped++;
  }
  /** Whether a path leads from this node to the destination. */
  reaches(target: FakeNode): boolean {
    return this === target || this.out.some((n) => n.reaches(target));
  }
}

class FakeContext {
  readonly nodes: FakeNode[] = [];
  readonly starts: FakeNode[] = [];
  state: 'suspended' | 'running' | 'closed' = 'suspended';
  currentTime = 1;
  sampleRate = 8000;
  readonly destination = new FakeNode('destination', this);
  createGain() {
    return new FakeNode('gain', this);
  }
  createOscillator() {
    return new FakeNode('oscillator', this);
  }
  createBiquadFilter() {
    return new FakeNode('filter', this);
  }
  createBufferSource() {
    return new FakeNode('buffer', this);
  }
  createBuffer(_ch: number, n: number) {
    const d = new Float32Array(n);
    return { getChannelData: () => d, data: d };
  }
  resume() {
    this.state = 'running';
    return Promise.resolve();
  }
  suspend() {
    this.state = 'suspended';
    return Promise.resolve();
  }
  close() {
    this.state = 'closed';
    return Promise.resolve();
  }
  sources() {
    return this.nodes.filter((n) => n.kind === 'oscillator' || n.kind === 'buffer');
  }
}

const LEVELS: SoundLevels = { volume: 0.8, effects: true, ambience: false, muted: false };

async function running(levels: SoundLevels = LEVELS): Promise<{ engine: SoundEngine; ctx: FakeContext; created: () => number }> {
  let made = 0;
  const ctx = new FakeContext();
  const engine = new SoundEngine(() => {
    made++;
    return ctx as unknown as AudioContext;
  });
  engine.setLevels(levels);
  engine.unlock();
  await Promise.resolve();
  return { engine, ctx, created: () => made };
}

describe('sound engine', () => {
  it('creates no context and plays nothing before the first gesture', () => {
    let made = 0;
    const engine = new SoundEngine(() => {
      made++;
      return new FakeContext() as unknown as AudioContext;
    });
    engine.setLevels(LEVELS);
    engine.setPlaying(true);
    expect(engine.play('score')).toBe(false);
    engine.setDigest(true);
    expect(made).toBe(0);
    expect(engine.state).toBe('none');
  });

  it('builds one context on the gesture, resumes it and keeps it for later gestures', async () => {
    const { engine, ctx, created } = await running();
    expect(engine.state).toBe('running');
    engine.unlock();
    engine.unlock();
    expect(created()).toBe(1);
    // master → destination, at the volume.
    const master = ctx.nodes.find((n) => n.kind === 'gain' && n.out.includes(ctx.destination));
    expect(master?.gain.value).toBeCloseTo(0.8);
  });

  it.each(Object.keys(CUE_VOICES) as CueName[])('cue %s schedules its voices into the destination', async (cue) => {
    const { engine, ctx } = await running();
    const before = ctx.starts.length;
    expect(engine.play(cue)).toBe(true);
    const started = ctx.starts.slice(before);
    expect(started.length).toBe(CUE_VOICES[cue].length);
    for (const src of started) {
      expect(src.stopped).toBe(1); // every voice ends by itself
      expect(src.reaches(ctx.destination)).toBe(true);
    }
  });

  it('makes the two swallows differently', () => {
    expect(CUE_VOICES.swallowCell).not.toEqual(CUE_VOICES.swallowAgar);
    expect(CUE_VOICES.swallowCell[0]!.dur).toBeGreaterThan(CUE_VOICES.swallowAgar[0]!.dur);
  });

  it('is silent while muted or with effects off, and after close', async () => {
    const { engine, ctx } = await running({ ...LEVELS, muted: true });
    expect(engine.play('tick')).toBe(false);
    engine.setLevels({ ...LEVELS, effects: false });
    expect(engine.play('tick')).toBe(false);
    engine.setLevels(LEVELS);
    expect(engine.play('tick')).toBe(true);
    engine.close();
    expect(ctx.state).toBe('closed');
    expect(engine.play('tick')).toBe(false);
  });

  it('starts the digest tone once while playing and fades it out when it stops', async () => {
    const { engine, ctx } = await running();
    engine.setDigest(true);
    expect(engine.digesting).toBe(false); // not while the world stands (menus, pause)
    engine.setPlaying(true);
    engine.setDigest(true);
    engine.setDigest(true);
    expect(engine.digesting).toBe(true);
    const oscs = ctx.starts.filter((n) => n.kind === 'oscillator');
    expect(oscs.map((o) => o.frequency.value)).toEqual([...DIGEST_TONE.freqs]);
    expect(oscs.every((o) => o.reaches(ctx.destination))).toBe(true);
    engine.setDigest(false);
    expect(engine.digesting).toBe(false);
    expect(oscs.every((o) => o.stopped === 1)).toBe(true);
    // Pausing stops it too.
    engine.setDigest(true);
    engine.setPlaying(false);
    expect(engine.digesting).toBe(false);
  });

  it('plays the ambience only when asked and not muted', async () => {
    const { engine, ctx } = await running();
    expect(engine.ambiencePlaying).toBe(false);
    engine.setLevels({ ...LEVELS, ambience: true });
    expect(engine.ambiencePlaying).toBe(true);
    const water = ctx.starts.find((n) => n.kind === 'buffer');
    expect(water?.loop).toBe(true);
    const samples = (water!.buffer as { data: Float32Array }).data;
    expect(samples.some((v) => v !== 0)).toBe(true);
    engine.setLevels({ ...LEVELS, ambience: true, muted: true });
    expect(engine.ambiencePlaying).toBe(false);
    expect(water!.stopped).toBe(1);
  });

  it('suspends while the page is hidden and resumes when it is visible', async () => {
    const { engine, ctx } = await running();
    engine.setHidden(true);
    expect(ctx.state).toBe('suspended');
    expect(engine.play('click')).toBe(false);
    engine.unlock(); // a gesture while hidden does not wake it
    expect(ctx.state).toBe('suspended');
    engine.setHidden(false);
    expect(ctx.state).toBe('running');
  });

  it('stays quiet without errors where Web Audio is unavailable', () => {
    const engine = new SoundEngine(() => null);
    engine.setLevels({ ...LEVELS, ambience: true });
    expect(() => engine.unlock()).not.toThrow();
    expect(engine.state).toBe('unavailable');
    expect(engine.play('end')).toBe(false);
    expect(() => {
      engine.setDigest(true);
      engine.setHidden(true);
      engine.close();
    }).not.toThrow();
  });
});
