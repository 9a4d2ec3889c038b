// A game round as the page plays it: the rules (game_rules.ts) fed with the core's consumption
// events, the best score of the scene and time limit, the HUD's score, clock and tip, and the
// "+points" the renderer shows where something was eaten.
import type { StateBuffer } from '../core/state_buffer';
import { AmoebaFlag, EventType, SoftBodyFlag, SoftBodyKind } from '../core/state_layout';
import type { Camera } from '../render/camera';
import type { Hud } from '../ui/hud';
import { GameRound, type RoundSummary } from './game_rules';
import { loadBest, recordBest, type KeyValueStore } from './settings';
import * as F from './state_fields';

export interface RoundOutput {
  hud: Hud;
  /** Shows "+points" at a world point. */
  showGain(x: number, y: number, points: number): void;
  /** The session's events (web/src/embed/events.ts documents the payloads). */
  emit?(type: 'score' | 'consume', detail: object): void;
}

export interface RoundResult extends RoundSummary {
  best: number;
  newBest: boolean;
}

export class Round {
  readonly rules: GameRound;
  private bestScore: number;
  /** Whether the player has steered yet (the first tip says how). */
  private moved = false;

  constructor(
    timeLimit: number,
    private readonly scene: string,
    private readonly store: KeyValueStore | null,
    private readonly out: RoundOutput,
  ) {
    this.rules = new GameRound(timeLimit);
    this.bestScore = loadBest(store, scene, timeLimit);
  }

  get score(): number {
    return this.rules.score;
  }

  get best(): number {
    return this.bestScore;
  }

  timeLeft(s: StateBuffer): number {
    return this.rules.timeLeft(s.time);
  }

  stepLimit(s: StateBuffer): number {
    return this.rules.stepsLeft(s.time, s.timeStep);
  }

  noteMove(): void {
    this.moved = true;
  }

  /** Scores the consumption events of the player's cell in `s` and shows their gain. */
  readEvents(s: StateBuffer): void {
    const p = F.playerIndex(s);
    if (p < 0) return;
    const id = s.amoebaId(p);
    for (let i = 0; i < s.eventCount; i++) {
      if (s.eventType(i) !== EventType.Consumed || s.eventCell(i) !== id) continue;
      const kind = s.eventKind(i), size = s.eventSize(i);
      const points = this.rules.consume(kind, size);
      if (points <= 0) continue;
      this.out.hud.flashGain(points);
      this.out.emit?.('consume', { kind, size, points, score: this.rules.score, x: s.eventX(i), y: s.eventY(i) });
      this.out.emit?.('score', { score: this.rules.score, points });
      this.out.showGain(s.eventX(i), s.eventY(i), points);
    }
  }

  /** Score, clock and tip on the HUD for the state `s`. */
  show(s: StateBuffer, camera: Camera, touch: boolean): void {
    this.out.hud.update(this.rules.score, this.rules.timeLeft(s.time), this.bestScore);
    this.out.hud.setTip(this.tip(s, camera, touch));
  }

  /** The HUD at the round's start (no time has run). */
  showStart(s: StateBuffer, camera: Camera, touch: boolean): void {
    this.out.hud.update(0, this.rules.timeLimit, this.bestScore);
    this.out.hud.setTip(this.tip(s, camera, touch));
  }

  isOver(s: StateBuffer): boolean {
    return this.rules.isOver(s.time);
  }

  /** Records the score as the best if it is, and clears the HUD's clock and tip. */
  finish(): RoundResult {
    const before = this.bestScore;
    const score = this.rules.score;
    this.bestScore = recordBest(this.store, this.scene, this.rules.timeLimit, score);
    this.out.hud.update(score, 0, this.bestScore);
    this.out.hud.setTip('');
    return { ...this.rules.summary(), best: this.bestScore, newBest: score > before };
  }

  /** One short line of advice for a newcomer, from what is happening now. */
  private tip(s: StateBuffer, camera: Camera, touch: boolean): string {
    const p = F.playerIndex(s);
    if (p < 0) return '';
    const key = touch ? 'EAT' : 'Q';
    const flags = s.amoebaFlags(p);
    const agar = s.amoebaAgarInside(p), rigid = s.amoebaRigidInside(p);
    if (flags & AmoebaFlag.Consuming && agar + rigid > 0) return `Digesting… keep holding ${key}`;
    if (flags & AmoebaFlag.Frozen) return 'Swallowing the cell…';
    if (agar + rigid > 0) {
      const what = [agar > 0 ? `${agar} agar` : '', rigid > 0 ? `${rigid} cell` : ''].filter(Boolean).join(' + ');
      return `${what} inside: hold ${key} to digest for points`;
    }
    if (!this.moved) return touch ? 'Touch and hold where your cell should crawl' : 'Hold the mouse button where your cell should crawl';
    if (absorbableInView(s, camera)) return 'Green arrow: small enough to swallow. Push into it';
    return 'Push into the dark dots (agar) to swallow them';
  }
}

/** Whether a rigid cell the player could absorb now is on screen (with its green arrow). */
function absorbableInView(s: StateBuffer, c: Camera): boolean {
  const hw = c.width / 2 / c.zoom, hh = c.height / 2 / c.zoom;
  for (let i = 0; i < s.softBodyCount; i++) {
    if (s.softBodyKind(i) !== SoftBodyKind.RigidCell || !(s.softBodyFlags(i) & SoftBodyFlag.Absorbable)) continue;
    if (Math.abs(s.softBodyKernelX(i) - c.x) < hw && Math.abs(s.softBodyKernelY(i) - c.y) < hh) return true;
  }
  return false;
}
