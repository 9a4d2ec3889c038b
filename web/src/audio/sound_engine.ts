// The audio graph of one Phago instance, all synthesised (oscillators, a noise buffer from a seeded
// generator, filters and envelopes; nothing is fetched). One AudioContext per instance, created on
// the first user gesture (browsers keep a context made earlier suspended), suspended while the page
// is hidden, closed on destroy. Graph: voices → effects gain ┐
//                                      digest tone → world gain ┼→ master gain → destination
//                                      ambience → ambience gain ┘ (world: silent while paused)
import { createRng } from '../render/rng';
import type { CueName } from './sound_cues';

/** One enveloped sound: an oscillator (or the noise buffer) gliding from `from` to `to` Hz,
 * optionally through a filter gliding likewise; attack 5 ms, exponential decay over `dur`. */
export interface VoiceDef {
  wave: OscillatorType | 'noise';
  /** Start and end frequency (Hz); for noise, the playback rate (1 = as made). */
  from: number;
  to: number;
  /** Start after the cue (s) and length (s). */
  at: number;
  dur: number;
  /** Peak gain. */
  gain: number;
  filter?: { type: BiquadFilterType; from: number; to: number; q: number };
}

/** How each cue is made (docs/game.md, "Sound", lists them). */
export const CUE_VOICES: Readonly<Record<CueName, readonly VoiceDef[]>> = {
  // Pushing into something: a soft low bump and a muffled tap.
  contact: [
    { wave: 'sine', from: 170, to: 90, at: 0, dur: 0.12, gain: 0.22 },
    { wave: 'noise', from: 1, to: 1, at: 0, dur: 0.06, gain: 0.12, filter: { type: 'lowpass', from: 900, to: 300, q: 0.7 } },
  ],
  // An agar pellet slips in: a short rising blip.
  swallowAgar: [{ wave: 'sine', from: 320, to: 640, at: 0, dur: 0.14, gain: 0.2 }],
  // A paramecium goes down: a deep falling gulp and a wet swish.
  swallowCell: [
    { wave: 'triangle', from: 150, to: 60, at: 0, dur: 0.4, gain: 0.3 },
    { wave: 'noise', from: 1, to: 1, at: 0.02, dur: 0.32, gain: 0.14, filter: { type: 'bandpass', from: 300, to: 1400, q: 2 } },
  ],
  // Points: a two-note chime (a fifth).
  score: [
    { wave: 'sine', from: 880, to: 880, at: 0, dur: 0.25, gain: 0.12 },
    { wave: 'sine', from: 1320, to: 1320, at: 0.07, dur: 0.3, gain: 0.1 },
  ],
  // Growth: a rising major arpeggio.
  grow: [
    { wave: 'triangle', from: 440, to: 440, at: 0, dur: 0.2, gain: 0.1 },
    { wave: 'triangle', from: 554, to: 554, at: 0.08, dur: 0.2, gain: 0.1 },
    { wave: 'triangle', from: 659, to: 659, at: 0.16, dur: 0.35, gain: 0.1 },
  ],
  // The last seconds: a dry clock tick.
  tick: [{ wave: 'square', from: 1400, to: 1200, at: 0, dur: 0.03, gain: 0.05, filter: { type: 'bandpass', from: 2000, to: 2000, q: 4 } }],
  // The round's end: a falling tone over a low bell.
  end: [
    { wave: 'triangle', from: 660, to: 330, at: 0, dur: 0.8, gain: 0.16 },
    { wave: 'sine', from: 110, to: 110, at: 0, dur: 1.4, gain: 0.2 },
  ],
  // UI buttons: a tiny click.
  click: [{ wave: 'sine', from: 1800, to: 1500, at: 0, dur: 0.025, gain: 0.06 }],
};

/** The sustained digesting tone: two close sines beating slowly, under a low-pass. */
export const DIGEST_TONE = { freqs: [196, 197.3], gain: 0.05, filter: 600, fade: 0.25 } as const;
/** The ambient bed: brownish noise (water) low-passed, and a lamp's mains hum (50 Hz and 100 Hz). */
export const AMBIENCE = { noiseGain: 0.05, noiseFilter: 500, hum: [50, 100], humGain: 0.012, fade: 1 } as const;

/** Seconds of the noise buffer (it loops for the ambience). */
const NOISE_SECONDS = 2;

export interface SoundLevels {
  /** 0 … 1. */
  volume: number;
  effects: boolean;
  ambience: boolean;
  muted: boolean;
}

export type AudioState = 'none' | 'unavailable' | AudioContextState;

/** The browser's AudioContext, or null where there is none (or it refuses to start). */
export function browserAudioContext(): AudioContext | null {
  const Ctor = (globalThis as { AudioContext?: typeof AudioContext }).AudioContext;
  if (typeof Ctor !== 'function') return null;
  try {
    return new Ctor();
  } catch {
    return null;
  }
}

export class SoundEngine {
  private ctx: AudioContext | null = null;
  private unavailable = false;
  private master: GainNode | null = null;
  private effects: GainNode | null = null;
  private world: GainNode | null = null;
  private ambienceBus: GainNode | null = null;
  private noise: AudioBuffer | null = null;
  private digestNodes: { gain: GainNode; oscs: OscillatorNode[] } | null = null;
  private ambienceNodes: AudioScheduledSourceNode[] = [];
  private levels: SoundLevels = { volume: 0.8, effects: true, ambience: false, muted: false };
  private hidden = false;
  private playing = false;
  private closed = false;

  constructor(
    private readonly createContext: () => AudioContext | null = browserAudioContext,
    private readonly seed = 1,
  ) {}

  /** 'none' before the first gesture, 'unavailable' without Web Audio, else the context's state. */
  get state(): AudioState {
    if (this.unavailable) return 'unavailable';
    return this.ctx ? this.ctx.state : 'none';
  }

  /** Call from a user gesture: creates the context (once) and resumes it. */
  unlock(): void {
    if (this.closed || this.unavailable) return;
    if (!this.ctx) {
      const ctx = this.createContext();
      if (!ctx) {
        this.unavailable = true;
        return;
      }
      this.ctx = ctx;
      this.build(ctx);
    }
    if (!this.hidden && this.ctx.state === 'suspended') void this.ctx.resume().catch(() => {});
  }

  setLevels(levels: SoundLevels): void {
    this.levels = { ...levels, volume: Math.min(1, Math.max(0, Number.isFinite(levels.volume) ? levels.volume : 0)) };
    this.applyLevels();
  }

  /** Whether the world's sounds (digest tone, ambience) may play: false while paused or in menus. */
  setPlaying(playing: boolean): void {
    if (playing === this.playing) return;
    this.playing = playing;
    if (!playing) this.setDigest(false);
    this.applyLevels();
  }

  /** A hidden page suspends the context (no sound, no CPU); visible again resumes it. */
  setHidden(hidden: boolean): void {
    this.hidden = hidden;
    const ctx = this.ctx;
    if (!ctx || this.closed) return;
    if (hidden && ctx.state === 'running') void ctx.suspend().catch(() => {});
    else if (!hidden && ctx.state === 'suspended') void ctx.resume().catch(() => {});
  }

  /** Schedules the voices of `cue`; false when nothing can sound (no context yet, muted, effects off). */
  play(cue: CueName): boolean {
    const ctx = this.ctx;
    if (!ctx || !this.effects || ctx.state !== 'running' || this.levels.muted || !this.levels.effects) return false;
    const t0 = ctx.currentTime;
    for (const v of CUE_VOICES[cue]) this.voice(ctx, v, t0 + v.at);
    return true;
  }

  /** Starts or stops the sustained digesting tone. */
  setDigest(on: boolean): void {
    const ctx = this.ctx;
    if (!ctx || !this.world || this.closed) return;
    const t = ctx.currentTime;
    // The tone is an effect (off with them) of the world (silent while paused).
    if (on && !this.digestNodes && this.playing && this.levels.effects) {
      const gain = ctx.createGain();
      gain.gain.setValueAtTime(0, t);
      gain.gain.linearRampToValueAtTime(DIGEST_TONE.gain, t + DIGEST_TONE.fade);
      const filter = ctx.createBiquadFilter();
      filter.type = 'lowpass';
      filter.frequency.value = DIGEST_TONE.filter;
      filter.connect(gain).connect(this.world);
      const oscs = DIGEST_TONE.freqs.map((f) => {
        const o = ctx.createOscillator();
        o.type = 'sine';
        o.frequency.value = f;
        o.connect(filter);
        o.start(t);
        return o;
      });
      this.digestNodes = { gain, oscs };
    } else if (!on && this.digestNodes) {
      const { gain, oscs } = this.digestNodes;
      this.digestNodes = null;
      gain.gain.cancelScheduledValues(t);
      gain.gain.setValueAtTime(gain.gain.value, t);
      gain.gain.linearRampToValueAtTime(0, t + DIGEST_TONE.fade);
      for (const o of oscs) o.stop(t + DIGEST_TONE.fade + 0.05);
    }
  }

  get digesting(): boolean {
    return this.digestNodes !== null;
  }

  get ambiencePlaying(): boolean {
    return this.ambienceNodes.length > 0;
  }

  /** Closes the context; the engine stays silent afterwards. */
  close(): void {
    if (this.closed) return;
    this.closed = true;
    this.digestNodes = null;
    this.ambienceNodes = [];
    void this.ctx?.close().catch(() => {});
  }

  // ---- the graph ---------------------------------------------------------------------------------

  private build(ctx: AudioContext): void {
    this.master = ctx.createGain();
    this.master.connect(ctx.destination);
    this.effects = ctx.createGain();
    this.effects.connect(this.master);
    this.world = ctx.createGain();
    this.world.connect(this.master);
    this.ambienceBus = ctx.createGain();
    this.ambienceBus.connect(this.world);
    this.noise = noiseBuffer(ctx, this.seed);
    this.applyLevels();
  }

  private applyLevels(): void {
    const ctx = this.ctx;
    if (!ctx || !this.master || this.closed) return;
    const l = this.levels;
    const t = ctx.currentTime;
    this.master.gain.setTargetAtTime(l.muted ? 0 : l.volume, t, 0.02);
    this.effects!.gain.setTargetAtTime(l.effects ? 1 : 0, t, 0.02);
    this.world!.gain.setTargetAtTime(this.playing ? 1 : 0, t, 0.05);
    if (!l.effects) this.setDigest(false);
    const wantAmbience = l.ambience && !l.muted;
    if (wantAmbience && this.ambienceNodes.length === 0) this.startAmbience(ctx);
    else if (!wantAmbience && this.ambienceNodes.length > 0) this.stopAmbience(ctx);
  }

  private startAmbience(ctx: AudioContext): void {
    const bus = this.ambienceBus!;
    const t = ctx.currentTime;
    bus.gain.cancelScheduledValues(t);
    bus.gain.setValueAtTime(0, t);
    bus.gain.linearRampToValueAtTime(1, t + AMBIENCE.fade);
    const water = ctx.createBufferSource();
    water.buffer = this.noise;
    water.loop = true;
    const lp = ctx.createBiquadFilter();
    lp.type = 'lowpass';
    lp.frequency.value = AMBIENCE.noiseFilter;
    const wg = ctx.createGain();
    wg.gain.value = AMBIENCE.noiseGain;
    water.connect(lp).connect(wg).connect(bus);
    water.start(t);
    const hum = AMBIENCE.hum.map((f) => {
      const o = ctx.createOscillator();
      o.type = 'sine';
      o.frequency.value = f;
      const g = ctx.createGain();
      g.gain.value = AMBIENCE.humGain;
      o.connect(g).connect(bus);
      o.start(t);
      return o;
    });
    this.ambienceNodes = [water, ...hum];
  }

  private stopAmbience(ctx: AudioContext): void {
    const t = ctx.currentTime;
    const bus = this.ambienceBus!;
    bus.gain.cancelScheduledValues(t);
    bus.gain.setValueAtTime(bus.gain.value, t);
    bus.gain.linearRampToValueAtTime(0, t + 0.2);
    for (const n of this.ambienceNodes) n.stop(t + 0.25);
    this.ambienceNodes = [];
  }

  private voice(ctx: AudioContext, v: VoiceDef, t: number): void {
    const env = ctx.createGain();
    env.gain.setValueAtTime(0.0001, t);
    env.gain.exponentialRampToValueAtTime(v.gain, t + 0.005);
    env.gain.exponentialRampToValueAtTime(0.0001, t + v.dur);
    env.connect(this.effects!);
    let out: AudioNode = env;
    if (v.filter) {
      const f = ctx.createBiquadFilter();
      f.type = v.filter.type;
      f.Q.value = v.filter.q;
      f.frequency.setValueAtTime(v.filter.from, t);
      f.frequency.exponentialRampToValueAtTime(v.filter.to, t + v.dur);
      f.connect(env);
      out = f;
    }
    let src: AudioScheduledSourceNode;
    if (v.wave === 'noise') {
      const b = ctx.createBufferSource();
      b.buffer = this.noise;
      b.playbackRate.value = v.from;
      src = b;
    } else {
      const o = ctx.createOscillator();
      o.type = v.wave;
      o.frequency.setValueAtTime(v.from, t);
      o.frequency.exponentialRampToValueAtTime(v.to, t + v.dur);
      src = o;
    }
    src.connect(out);
    src.start(t);
    src.stop(t + v.dur + 0.02);
  }
}

/** Brownish noise (integrated white noise, leaky) from the seeded generator: softer than white,
 * like water under a cover glass. */
function noiseBuffer(ctx: BaseAudioContext, seed: number): AudioBuffer {
  const n = Math.floor(ctx.sampleRate * NOISE_SECONDS);
  const buf = ctx.createBuffer(1, n, ctx.sampleRate);
  const data = buf.getChannelData(0);
  const rng = createRng(seed ^ 0x50484147);
  let last = 0;
  for (let i = 0; i < n; i++) {
    last = (last + 0.02 * (rng() * 2 - 1)) * 0.995;
    data[i] = last * 8;
  }
  return buf;
}
