// The session's sound: reads the state buffer after each frame's steps (never writes to the world
// or the input log, so the state hash cannot depend on it), maps it to cues (sound_cues.ts) and
// plays them (sound_engine.ts). Also unlocks audio on the first gesture in the instance, clicks for
// UI buttons, and suspends the context while the page is hidden.
import type { StateBuffer } from '../core/state_buffer';
import { playerIndex } from '../app/state_fields';
import { SoundCues, type CueEvent, type CueName } from './sound_cues';
import { SoundEngine, type AudioState, type SoundLevels } from './sound_engine';

export class GameSound {
  readonly engine: SoundEngine;
  private readonly cues = new SoundCues();
  private readonly events: CueEvent[] = [];
  private readonly unlisten: (() => void)[] = [];
  /** The player's area at the start of the world, from its first frame. */
  private startArea = 0;
  /** Cues the engine scheduled (and digest tones started) since the instance began: diagnostics
   * for stats() and the e2e tests. */
  readonly played: Partial<Record<CueName | 'digest', number>> = {};

  /** `gestureTargets`: where a pointer or key press unlocks audio (the instance's box, and the
   * window on the standalone page); `box`: where button clicks sound. */
  constructor(box: HTMLElement, gestureTargets: readonly EventTarget[], engine = new SoundEngine()) {
    this.engine = engine;
    const unlock = () => this.engine.unlock();
    for (const t of gestureTargets) {
      for (const type of ['pointerdown', 'keydown'] as const) {
        t.addEventListener(type, unlock, true);
        this.unlisten.push(() => t.removeEventListener(type, unlock, true));
      }
    }
    const click = (e: Event) => {
      const el = e.target as Element | null;
      if (el?.closest?.('button, select, input')) this.count('click', this.engine.play('click'));
    };
    box.addEventListener('click', click);
    this.unlisten.push(() => box.removeEventListener('click', click));
    const visibility = () => this.engine.setHidden(document.visibilityState === 'hidden');
    document.addEventListener('visibilitychange', visibility);
    this.unlisten.push(() => document.removeEventListener('visibilitychange', visibility));
  }

  get state(): AudioState {
    return this.engine.state;
  }

  setLevels(levels: SoundLevels): void {
    this.engine.setLevels(levels);
  }

  /** Whether the world runs (playing) or stands (menus, pause, game over). */
  setPlaying(playing: boolean): void {
    this.engine.setPlaying(playing);
  }

  /** A fresh world or round: growth, ticks and the end start over. */
  reset(): void {
    this.cues.reset();
    this.startArea = 0;
  }

  /** After each physics step: its events (the frame loop steps one step per call, so each
   * state holds only its own step's events). */
  step(s: StateBuffer): void {
    for (let i = 0; i < s.eventCount; i++) this.events.push({ type: s.eventType(i), kind: s.eventKind(i), cell: s.eventCell(i) });
  }

  /** After a running frame, with the events of its steps (step()); `timeLeft` null outside a round. */
  frame(s: StateBuffer, timeLeft: number | null): CueName[] {
    const p = playerIndex(s);
    if (p >= 0 && this.startArea === 0) this.startArea = s.amoebaArea(p);
    const out = this.cues.frame({
      player: p >= 0 ? s.amoebaId(p) : null,
      events: this.events,
      flags: p >= 0 ? s.amoebaFlags(p) : 0,
      inside: p >= 0 ? s.amoebaAgarInside(p) + s.amoebaRigidInside(p) : 0,
      areaConsumed: p >= 0 ? s.amoebaAreaConsumed(p) : 0,
      startArea: this.startArea,
      scored: timeLeft !== null,
      timeLeft: timeLeft ?? 0,
    });
    this.events.length = 0;
    for (const c of out.play) this.count(c, this.engine.play(c));
    const was = this.engine.digesting;
    this.engine.setDigest(out.digest);
    this.count('digest', !was && this.engine.digesting);
    return out.play;
  }

  private count(what: CueName | 'digest', sounded: boolean): void {
    if (sounded) this.played[what] = (this.played[what] ?? 0) + 1;
  }

  /** Stops listening and closes the audio context. */
  destroy(): void {
    for (const off of this.unlisten.splice(0)) off();
    this.engine.close();
  }
}
