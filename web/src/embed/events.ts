// The events an instance sends (docs/embedding.md). Payloads are plain JSON.
import type { RoundSummary } from '../app/game_rules';

export interface PhagoEventMap {
  /** The world is built and the first frames run. */
  ready: { mode: 'game' | 'simulation' | 'lab' | null; scene: string | null; seed: number; quality: string | null; timeLimit: number };
  /** The player's score changed (game): the new score and the points just gained. */
  score: { score: number; points: number };
  /** The player's cell digested something that scored (game). kind: 1 agar, 2 rigid cell; size:
   * its area in world units²; x, y: where, in world units. */
  consume: { kind: number; size: number; points: number; score: number; x: number; y: number };
  /** A game round ended: the final score and the round's summary. */
  gameover: RoundSummary & { score: number; best: number; newBest: boolean; seed: number; scene: string | null };
  /** Mounting failed or the running instance stopped: the message also shown in the element. */
  error: { message: string };
}

export type PhagoEventName = keyof PhagoEventMap;
export const EVENT_NAMES: readonly PhagoEventName[] = ['ready', 'score', 'consume', 'gameover', 'error'];
export type PhagoListener<K extends PhagoEventName> = (detail: PhagoEventMap[K]) => void;

/** A tiny typed emitter; a throwing listener is reported, not allowed to stop the game. */
export class Emitter {
  private readonly map = new Map<string, Set<(d: never) => void>>();

  on<K extends PhagoEventName>(type: K, fn: PhagoListener<K>): void {
    let set = this.map.get(type);
    if (!set) this.map.set(type, (set = new Set()));
    set.add(fn);
  }

  off<K extends PhagoEventName>(type: K, fn: PhagoListener<K>): void {
    this.map.get(type)?.delete(fn);
  }

  emit<K extends PhagoEventName>(type: K, detail: PhagoEventMap[K]): void {
    for (const fn of [...(this.map.get(type) ?? [])]) {
      try {
        (fn as PhagoListener<K>)(detail);
      } catch (e) {
        console.error(`phago: a "${type}" listener threw`, e);
      }
    }
  }

  clear(): void {
    this.map.clear();
  }
}
