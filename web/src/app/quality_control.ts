// Which quality level the world runs at: the player's choice (a level or "auto") and, under
// "auto", the controller that moves between levels from measured physics load (quality.ts).
import { AUTO, AutoQuality, findLevel, resolveQualityChoice, type QualityDoc, type QualityLevel } from './quality';

export class QualityControl {
  /** A level name or "auto". */
  choice: string;
  /** A visible message when ?quality= named no level, or null. */
  readonly notice: string | null;
  private active: QualityLevel;
  private auto: AutoQuality | null = null;

  /** `apply` re-parameterises the world when the level changes (after construction). */
  constructor(
    private readonly doc: QualityDoc,
    fromUrl: string | null,
    stored: string | null,
    private readonly apply: (level: QualityLevel) => void,
  ) {
    const q = resolveQualityChoice(fromUrl, stored, doc);
    this.choice = q.choice;
    this.notice = q.notice;
    this.active = findLevel(doc, q.choice) ?? findLevel(doc, doc.default)!;
    if (q.choice === AUTO) this.auto = this.newAuto();
  }

  get level(): QualityLevel {
    return this.active;
  }

  get isAuto(): boolean {
    return this.auto !== null;
  }

  /** The player's choice from the settings; an unknown name changes nothing. */
  choose(choice: string): void {
    if (choice === AUTO) {
      this.choice = AUTO;
      this.auto = this.newAuto();
      return;
    }
    const level = findLevel(this.doc, choice);
    if (!level) return;
    this.choice = choice;
    this.auto = null;
    this.switchTo(level);
  }

  /** One stepped frame's figures for the automatic controller (no-op for a fixed level). */
  sample(stepMs: number, simMs: number, wallMs: number): void {
    const next = this.auto?.sample(stepMs, simMs, wallMs) ?? null;
    if (next !== null) this.switchTo(this.doc.levels[next]!);
  }

  private switchTo(level: QualityLevel): void {
    if (level === this.active) return;
    this.apply(level);
    this.active = level;
  }

  private newAuto(): AutoQuality {
    const names = this.doc.levels.map((l) => l.name);
    return new AutoQuality(names.length, Math.max(0, names.indexOf(this.active.name)));
  }
}
