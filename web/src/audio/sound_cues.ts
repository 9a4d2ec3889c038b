// What to play, from what the player sees: the state buffer's events of the player's cell this
// frame, its flags (digesting), its growth and the round's clock. Pure: no Web Audio here, so the
// mapping is tested without a browser (sound_cues.test.ts); sound_engine.ts turns names into sound.
import { AmoebaFlag, EventType, ObjectKind } from '../core/state_layout';

/** One-shot sounds. */
export type CueName = 'contact' | 'swallowAgar' | 'swallowCell' | 'score' | 'grow' | 'tick' | 'end' | 'click';

/** One event of the buffer, as far as sound cares. */
export interface CueEvent {
  type: number;
  kind: number;
  /** The cell the event belongs to (the amoeba's id). */
  cell: number;
}

/** What one frame offers the mapping. */
export interface CueFrame {
  /** The player's amoeba id, or null when there is none. */
  player: number | null;
  /** The events of the steps taken this frame (empty when no step ran). */
  events: readonly CueEvent[];
  /** The player's amoeba flags (AmoebaFlag bits). */
  flags: number;
  /** Agar pellets plus rigid cells inside the player's cell. */
  inside: number;
  /** The player's area consumed so far (world units²) and its area at the start. */
  areaConsumed: number;
  startArea: number;
  /** Whether a scored round is running (score gains, the last seconds and the end sound only then). */
  scored: boolean;
  /** Seconds left of the round (scored only). */
  timeLeft: number;
}

/** Tunables of the mapping, with their defaults. */
export interface CueDef {
  /** The clock ticks once per whole second within this many seconds of the end. */
  tickSeconds: number;
  /** A growth sound each time the consumed area passes another such fraction of the start area. */
  growthStep: number;
}

export const DEFAULT_CUES: CueDef = { tickSeconds: 10, growthStep: 0.1 };

export interface CueOutput {
  /** One-shot cues of this frame, each at most once, in a fixed order. */
  play: CueName[];
  /** Whether the sustained digesting tone should sound now. */
  digest: boolean;
}

/** Follows the frames of one world; make a new one (or reset()) for a new round. */
export class SoundCues {
  private lastTick = Infinity;
  private growthSteps = 0;
  private ended = false;

  constructor(private readonly def: CueDef = DEFAULT_CUES) {}

  reset(): void {
    this.lastTick = Infinity;
    this.growthSteps = 0;
    this.ended = false;
  }

  frame(f: CueFrame): CueOutput {
    const play = new Set<CueName>();
    if (f.player !== null) {
      for (const e of f.events) {
        if (e.cell !== f.player) continue;
        if (e.type === EventType.AbsorptionStarted) play.add('contact');
        else if (e.type === EventType.Absorbed) play.add(e.kind === ObjectKind.RigidCell ? 'swallowCell' : 'swallowAgar');
        else if (e.type === EventType.Consumed && f.scored) play.add('score');
      }
      const steps = f.startArea > 0 ? Math.floor(f.areaConsumed / (f.startArea * this.def.growthStep)) : 0;
      if (steps > this.growthSteps) play.add('grow');
      this.growthSteps = Math.max(this.growthSteps, steps);
    }
    if (f.scored) {
      if (f.timeLeft <= 0) {
        if (!this.ended) play.add('end');
        this.ended = true;
      } else {
        // A tick as the clock passes each whole second of the last ones (10 … 1).
        const second = Math.ceil(f.timeLeft);
        if (second <= this.def.tickSeconds && second < this.lastTick) play.add('tick');
        this.lastTick = Math.min(this.lastTick, second);
      }
    }
    const digest = f.player !== null && (f.flags & AmoebaFlag.Consuming) !== 0 && f.inside > 0;
    return { play: ORDER.filter((c) => play.has(c)), digest };
  }
}

const ORDER: readonly CueName[] = ['contact', 'swallowAgar', 'swallowCell', 'score', 'grow', 'tick', 'end', 'click'];
