// A game round as the page plays it: the rules (game_rules.ts) fed with the core's consumption
// events, the best score of the scene and time limit, the HUD's score, clock and tip, and the
// "+points" the renderer shows where something was eaten.
import type { StateBuffer } from '../core/state_buffer';
import { AgarWord, AmoebaFlag, EventType, Section, Stage } from '../core/state_layout';
import type { Hud } from '../ui/hud';
import { TipAdvisor } from '../ui/tips';
import { challengeFor, isSuccess, loadRecord, markSuccess, recordTime, type Challenge, type Outcome } from './challenge';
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
  /** Issue 17: how it ended, the scene's goal, the round's simulated seconds and the scene's
   * record time (clear and survive scenes), and whether it opened the next scene. */
  outcome: Outcome;
  goal: Challenge['goal'];
  seconds: number;
  record: number | null;
  newRecord: boolean;
  success: boolean;
  /** A clear round's prey (Chase): how many were caught of how many, else null. */
  prey: PreyTally | null;
}

export interface PreyTally {
  caught: number;
  total: number;
}

/** What the round's tip needs to know beyond the state buffer. */
export interface TipInputs {
  /** A touch screen is in use: EAT, not Q. */
  touch: boolean;
  /** Q or the EAT button held. */
  eatHeld: boolean;
  /** Green arrows the renderer drew in the last frame. */
  arrowsOnScreen: number;
}

export class Round {
  readonly rules: GameRound;
  private bestScore: number;
  /** Whether the player has steered yet (the first tip says how). */
  private moved = false;
  private readonly tips = new TipAdvisor();
  readonly challenge: Challenge;
  /** The scene's best time when the round began (Chase, Survival), else null. */
  readonly record: number | null;
  /** The most prey seen at once: the round's prey (a digested one leaves the state buffer). */
  private preyTotal = 0;

  constructor(
    timeLimit: number,
    private readonly scene: string,
    private readonly store: KeyValueStore | null,
    private readonly out: RoundOutput,
  ) {
    this.challenge = challengeFor(scene);
    this.rules = new GameRound(this.challenge.goal === 'score' ? timeLimit : this.challenge.cap);
    this.bestScore = loadBest(store, scene, this.rules.timeLimit);
    this.record = this.challenge.goal === 'score' ? null : loadRecord(store, scene);
  }

  /** In a clear round (Chase), the prey caught so far of the round's prey; else null. */
  prey(s: StateBuffer): PreyTally | null {
    if (this.challenge.goal !== 'clear') return null;
    this.preyTotal = Math.max(this.preyTotal, preyPresent(s));
    return { caught: Math.max(0, this.preyTotal - preyLeft(s)), total: this.preyTotal };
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

  /** Scores the consumption events of the player's cells in `s` (all of them together, after a
   * division) and shows their gain. */
  readEvents(s: StateBuffer): void {
    const ids = F.playerCells(s).map((i) => s.amoebaId(i));
    if (ids.length === 0) return;
    for (let i = 0; i < s.eventCount; i++) {
      if (s.eventType(i) !== EventType.Consumed || !ids.includes(s.eventCell(i))) continue;
      const kind = s.eventKind(i),
        size = s.eventSize(i);
      const points = this.rules.consume(kind, size);
      if (points <= 0) continue;
      this.out.hud.flashGain(points);
      this.out.emit?.('consume', { kind, size, points, score: this.rules.score, x: s.eventX(i), y: s.eventY(i) });
      this.out.emit?.('score', { score: this.rules.score, points });
      this.out.showGain(s.eventX(i), s.eventY(i), points);
    }
  }

  /** Score, clock and tip on the HUD for the state `s`, `dt` simulated seconds after the last. */
  show(s: StateBuffer, view: TipInputs, dt: number): void {
    const prey = this.prey(s);
    if (this.challenge.goal === 'score') this.out.hud.update(this.rules.score, this.rules.timeLeft(s.time), this.bestScore);
    else if (prey) this.out.hud.updateCaught(prey.caught, prey.total, s.time, this.record);
    else this.out.hud.update(this.rules.score, s.time, this.bestScore, true);
    this.out.hud.setTip(this.tip(s, view, dt));
  }

  /** The HUD at the round's start (no time has run). */
  showStart(s: StateBuffer, view: TipInputs): void {
    const prey = this.prey(s);
    if (prey) this.out.hud.updateCaught(prey.caught, prey.total, 0, this.record);
    else this.out.hud.update(0, this.rules.timeLimit, this.bestScore);
    this.out.hud.setTip(this.tip(s, view, 0));
  }

  /** The round ends when the clock runs out, when the player's cell is engulfed (issue 17) and,
   * in a clear scene, when no prey is left free. */
  isOver(s: StateBuffer): boolean {
    return this.outcome(s) !== null;
  }

  private outcome(s: StateBuffer): Outcome | null {
    const p = F.playerIndex(s);
    if (p >= 0 && s.amoebaFlags(p) & AmoebaFlag.Engulfed) return 'engulfed';
    if (this.challenge.goal === 'clear' && preyLeft(s) === 0) return 'cleared';
    return this.rules.isOver(s.time) ? 'time' : null;
  }

  /** Records what is still inside (undigested, it scores nothing: docs/game.md) and the score as
   * the best if it is, and clears the HUD's clock and tip. */
  finish(s: StateBuffer): RoundResult {
    const p = F.playerIndex(s);
    if (p >= 0) this.rules.finish(s.amoebaAgarInside(p), s.amoebaRigidInside(p));
    const before = this.bestScore;
    const score = this.rules.score;
    this.bestScore = recordBest(this.store, this.scene, this.rules.timeLimit, score);
    const prey = this.prey(s);
    if (prey) this.out.hud.updateCaught(prey.caught, prey.total, s.time, this.record);
    else this.out.hud.update(score, 0, this.bestScore);
    this.out.hud.setTip('');
    const outcome = this.outcome(s) ?? 'time',
      goal = this.challenge.goal,
      seconds = s.time;
    const success = isSuccess(goal, outcome, score, seconds);
    // A clear scene's record is the time of a clear; a survive scene's, any round's length.
    const timed = goal === 'survive' || (goal === 'clear' && outcome === 'cleared');
    const newRecord = timed && recordTime(this.store, this.scene, goal, seconds);
    if (success) markSuccess(this.store, this.scene);
    return {
      ...this.rules.summary(),
      best: this.bestScore,
      newBest: score > before,
      outcome,
      goal,
      seconds,
      record: loadRecord(this.store, this.scene),
      newRecord,
      success,
      prey,
    };
  }

  /** Time shown on the HUD and in the snapshot: left in a score round, elapsed in the others. */
  clock(s: StateBuffer): number {
    return this.challenge.goal === 'score' ? this.rules.timeLeft(s.time) : s.time;
  }

  /** One short line of advice for a newcomer, from what is on screen now (ui/tips.ts). */
  private tip(s: StateBuffer, view: TipInputs, dt: number): string {
    const p = F.playerIndex(s);
    if (p < 0) return '';
    const flags = s.amoebaFlags(p);
    return this.tips.tip(
      {
        touch: view.touch,
        moved: this.moved,
        consuming: (flags & AmoebaFlag.Consuming) !== 0,
        // Frozen while it swallows, or while it is being engulfed itself (no tip for that).
        swallowing: (flags & AmoebaFlag.Frozen) !== 0 && !(flags & (AmoebaFlag.BeingEngulfed | AmoebaFlag.Engulfed)),
        agarInside: s.amoebaAgarInside(p),
        rigidInside: s.amoebaRigidInside(p),
        bacteriaInside: bacteriaInside(s, s.amoebaId(p)),
        food: s.agarCount === 0 && s.bacteriumCount > 0 ? 'bacteria' : 'agar',
        eatHeld: view.eatHeld,
        arrowsOnScreen: view.arrowsOnScreen,
        scored: this.rules.score > 0,
      },
      dt,
    );
  }
}

/** Bacteria inside the cell `id` (absorbed or being digested): the state buffer counts agar and
 * rigid cells per cell, bacteria only by their owner. */
function bacteriaInside(s: StateBuffer, id: number): number {
  let n = 0;
  for (let i = 0; i < s.bacteriumCount; i++) n += s.bacteriumOwner(i) === id && s.bacteriumStage(i) >= Stage.Absorbed ? 1 : 0;
  return n;
}

/** Prey in the state buffer, caught or not: the bacteria of a clear scene, or its agar if it has none. */
function preyPresent(s: StateBuffer): number {
  return s.bacteriumCount > 0 ? s.bacteriumCount : s.agarCount;
}

/** Prey not yet caught (free, or in a gate): the bacteria of a clear scene, or its agar if it has none. */
function preyLeft(s: StateBuffer): number {
  let n = 0;
  if (s.bacteriumCount > 0) {
    for (let i = 0; i < s.bacteriumCount; i++) n += s.bacteriumStage(i) < Stage.Absorbed ? 1 : 0;
    return n;
  }
  for (let i = 0; i < s.agarCount; i++) n += s.u32[s.record(Section.Agar, i) + AgarWord.stage]! < Stage.Absorbed ? 1 : 0;
  return n;
}
