// Records a world's input log (docs/replay.md, `phago-input-log` version 1) as the page plays:
// every set_input, set_view and set_quality call with the step it applies from. Replaying the log
// (scripts/replay.mjs) on the same build ends on the same state hash, so a session seen in the
// page can be reproduced headless: window.phago.inputLog().
import type { CallRecorder } from '../core/phago_core';

export type LogEntry = [kind: 'i' | 'v' | 'q', step: number, ...args: unknown[]];

export interface InputLogDoc {
  format: 'phago-input-log';
  version: 1;
  scene: string;
  seed: number;
  entries: LogEntry[];
  final: { step: number; hash: number };
  /** True when the log stopped growing at MAX_ENTRIES (the final hash is then not reproducible). */
  truncated?: boolean;
}

/** About half an hour of continuous crawling (an input and a view entry per frame); beyond it
 * recording stops rather than eat memory, and the log says it was truncated. */
const MAX_ENTRIES = 200_000;

export class InputLog implements CallRecorder {
  readonly entries: LogEntry[] = [];
  truncated = false;
  private readonly last: Partial<Record<'i' | 'v', string>> = {};

  constructor(
    readonly scene: string,
    readonly seed: number,
  ) {}

  record(kind: 'i' | 'v' | 'q', step: number, args: unknown[]): void {
    // A call that repeats the previous one of its kind changes nothing in the core: skip it.
    if (kind !== 'q') {
      const key = args.join(',');
      if (this.last[kind] === key) return;
      this.last[kind] = key;
    }
    if (this.entries.length >= MAX_ENTRIES) {
      this.truncated = true;
      return;
    }
    this.entries.push([kind, step, ...args]);
  }

  toJSON(final: { step: number; hash: number }): InputLogDoc {
    const doc: InputLogDoc = { format: 'phago-input-log', version: 1, scene: this.scene, seed: this.seed, entries: this.entries.slice(), final };
    if (this.truncated) doc.truncated = true;
    return doc;
  }
}
