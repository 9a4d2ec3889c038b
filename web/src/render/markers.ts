// On-world markers of the game (thesis 3.3.2, Figure 3.13), drawn in screen space over the
// microscope view so they read at every zoom: a green arrow over every rigid cell the player can
// absorb now (soft body flags bit 0), a score-gain number that rises and fades from a world point,
// and a consumption marker (an amber chevron) over every object absorbed by the player, with the
// key to hold written once above them. Issue 17: a red arrow over every cell that can eat the
// player (amoeba flag canEatPlayer), a green one over every rival the player can eat, and a red
// warning over a cell engulfing the player. All off until enabled (`SceneRenderer.setHints`).
// The placement and timing rules are in marker_rules.ts.
import { Container, Sprite } from './pixi';
import type { StateBuffer } from '../core/state_buffer';
import { AgarWord, AmoebaFlag, Section, SoftBodyFlag, SoftBodyKind, SoftBodyWord, Stage, VertexWord } from '../core/state_layout';
import type { Atlas } from './atlas';
import type { Camera } from './camera';
import { MarkerText } from './marker_text';
import {
  ARROW_PX,
  arrowPlacement,
  CHEVRON_PX,
  clearOfLabel,
  DEFAULT_HINTS,
  ENGULFING_WARNING,
  labelPlacement,
  SCORE_SECONDS,
  scorePopup,
  type Hints,
} from './marker_rules';

const MAX_SCORES = 16;

interface ScoreGain {
  x: number;
  y: number;
  text: MarkerText;
  start: number;
}

export class MarkerLayer {
  readonly view = new Container();
  private hints: Hints = { ...DEFAULT_HINTS };
  private readonly arrows: Sprite[] = [];
  private readonly chevrons: Sprite[] = [];
  private readonly dangers: Sprite[] = [];
  private warning: MarkerText | null = null;
  private readonly chevronXY: { x: number; y: number }[] = [];
  private label: MarkerText | null = null;
  private readonly scores: ScoreGain[] = [];
  private readonly idleTexts: MarkerText[] = [];
  private clock = 0;
  private readonly pt = { x: 0, y: 0 };
  private readonly labelBox = { x: 0, y: 0, w: 0, h: 0 };
  /** Green arrows drawn by the last update (the HUD's tip mentions them only then). */
  arrowsShown = 0;
  /** Red arrows (cells that can eat the player) drawn by the last update. */
  dangersShown = 0;
  /** "+N" score popups still rising or fading after the last update. */
  scoresShown = 0;

  constructor(private readonly atlas: Atlas) {}

  setHints(h: Partial<Hints>): void {
    this.hints = { ...this.hints, ...h };
    if (this.label) this.label.text = this.hints.consumeKeyLabel;
  }

  get current(): Hints {
    return { ...this.hints };
  }

  /** Queues a "+points" number rising from the world point (x, y). */
  showScoreGain(x: number, y: number, points: number): void {
    if (this.scores.length >= MAX_SCORES) this.retire(this.scores.shift()!);
    const text = this.idleTexts.pop() ?? new MarkerText(26, '');
    text.view.tint = 0xfff1a8;
    text.text = `+${Math.round(points)}`;
    this.view.addChild(text.view);
    this.scores.push({ x, y, text, start: this.clock });
  }

  /** `elapsed`: wall seconds since the last frame (popups keep their pace however fast the
   * simulation runs; a frame counts at most 0.1 s, so a stalled page still shows them). */
  update(s: StateBuffer, camera: Camera, elapsed: number, reducedMotion: boolean): void {
    this.clock += Math.min(0.1, Math.max(0, elapsed));
    const time = this.clock;
    let arrows = 0,
      chevrons = 0;
    const pt = this.pt;
    const p = s.playerIndex;
    const player = p >= 0 && p < s.amoebaCount ? p : -1;
    const f = s.f32,
      u = s.u32;
    if (this.hints.absorbableArrows || this.hints.consumeMarker) {
      const pid = player >= 0 ? s.amoebaId(player) : -1;
      const vStride = s.stride(Section.Vertices);
      for (let i = 0; i < s.softBodyCount; i++) {
        if (s.softBodyKind(i) !== SoftBodyKind.RigidCell) continue;
        const r = s.record(Section.SoftBodies, i);
        const stage = u[r + SoftBodyWord.stage]!;
        const kx = f[r + SoftBodyWord.kernelX]!,
          ky = f[r + SoftBodyWord.kernelY]!;
        if (this.hints.absorbableArrows && stage === Stage.Free && u[r + SoftBodyWord.flags]! & SoftBodyFlag.Absorbable) {
          // The cell's top on screen: its highest outline point.
          const first = u[r + SoftBodyWord.firstVertex]!,
            n = u[r + SoftBodyWord.vertexCount]!,
            satR = f[r + SoftBodyWord.satelliteRadius]!;
          const v0 = s.record(Section.Vertices, first);
          let top = -Infinity;
          for (let k = 0; k < n; k++) top = Math.max(top, f[v0 + k * vStride + VertexWord.y]!);
          camera.worldToScreen(kx, top + satR, pt);
          const at = arrowPlacement(pt.x, pt.y, time, reducedMotion);
          if (this.onScreen(camera, at.x, at.y, 40)) this.place(this.arrows, arrows++, 'arrow', at.x, at.y, ARROW_PX.w, ARROW_PX.h, 1);
        }
        if (this.hints.consumeMarker && player >= 0 && stage >= Stage.Absorbed && u[r + SoftBodyWord.owner] === pid) {
          chevrons = this.addChevron(camera, kx, ky, f[r + SoftBodyWord.restRadius]! * 0.5, stage, chevrons);
        }
      }
      if (this.hints.consumeMarker && player >= 0) {
        for (let i = 0; i < s.agarCount; i++) {
          const r = s.record(Section.Agar, i);
          const stage = u[r + AgarWord.stage]!;
          if (stage < Stage.Absorbed || u[r + AgarWord.owner] !== pid) continue;
          chevrons = this.addChevron(camera, f[r + AgarWord.x]!, f[r + AgarWord.y]!, f[r + AgarWord.radius]!, stage, chevrons);
        }
      }
    }
    let dangers = 0,
      warned = false;
    if (this.hints.dangerMarkers && player >= 0) {
      const vStride = s.stride(Section.Vertices);
      for (let i = 0; i < s.amoebaCount; i++) {
        const flags = s.amoebaFlags(i);
        const eating = (flags & AmoebaFlag.EngulfingPlayer) !== 0;
        const danger = eating || (flags & AmoebaFlag.CanEatPlayer) !== 0;
        if (i === player || (!danger && !(flags & AmoebaFlag.PlayerCanEat))) continue;
        const v0 = s.record(Section.Vertices, s.amoebaFirstVertex(i));
        let top = -Infinity;
        for (let k = 0, n = s.amoebaVertexCount(i); k < n; k++) top = Math.max(top, f[v0 + k * vStride + VertexWord.y]!);
        camera.worldToScreen(s.amoebaCentroidX(i), top + s.amoebaLinkRadius(i), pt);
        const at = arrowPlacement(pt.x, pt.y, time, reducedMotion);
        if (!this.onScreen(camera, at.x, at.y, 40)) continue;
        if (danger) this.place(this.dangers, dangers++, 'danger', at.x, at.y, ARROW_PX.w, ARROW_PX.h, 1);
        else this.place(this.arrows, arrows++, 'arrow', at.x, at.y, ARROW_PX.w, ARROW_PX.h, 1);
        if (eating && !warned) {
          warned = true;
          if (!this.warning) {
            this.warning = new MarkerText(24, ENGULFING_WARNING);
            this.warning.view.tint = 0xff5a4a;
            this.view.addChild(this.warning.view);
          }
          this.warning.view.visible = true;
          this.warning.view.position.set(Math.round(at.x), Math.round(at.y - ARROW_PX.h - 4));
        }
      }
    }
    if (this.warning && !warned) this.warning.view.visible = false;
    hideFrom(this.dangers, dangers);
    this.dangersShown = dangers;
    hideFrom(this.arrows, arrows);
    this.arrowsShown = arrows;
    hideFrom(this.chevrons, chevrons);
    const at = chevrons > 0 ? labelPlacement(this.chevronXY, chevrons) : null;
    if (at) {
      if (!this.label) {
        this.label = new MarkerText(20, this.hints.consumeKeyLabel);
        this.view.addChild(this.label.view);
      }
      this.label.view.visible = true;
      this.label.view.position.set(Math.round(at.x), Math.round(at.y));
    } else if (this.label) this.label.view.visible = false;
    const lb = this.labelBox,
      label = at && this.label ? this.label.view : null;
    if (label) {
      lb.x = label.x;
      lb.y = label.y;
      lb.w = label.width;
      lb.h = label.height;
    }

    for (let i = 0; i < this.scores.length; i++) {
      const g = this.scores[i]!;
      const progress = (time - g.start) / SCORE_SECONDS;
      if (progress >= 1) {
        this.retire(g);
        this.scores.splice(i--, 1);
        continue;
      }
      const pop = scorePopup(progress, reducedMotion);
      camera.worldToScreen(g.x, g.y, pt);
      // A rising "+N" keeps clear of the key label ("hold Q") rather than run through it.
      const text = g.text.view;
      const y = clearOfLabel(pt.x, pt.y - 12 - pop.rise, text.width, text.height, label ? lb : null);
      text.position.set(Math.round(pt.x), Math.round(y));
      text.alpha = pop.alpha;
    }
    this.scoresShown = this.scores.length;
  }

  private addChevron(camera: Camera, x: number, y: number, radius: number, stage: number, count: number): number {
    const pt = this.pt;
    camera.worldToScreen(x, y, pt);
    const tipY = pt.y - radius * camera.zoom - CHEVRON_PX.gap;
    if (!this.onScreen(camera, pt.x, tipY, 30)) return count;
    this.place(this.chevrons, count, 'chevron', pt.x, tipY, CHEVRON_PX.w, CHEVRON_PX.h, stage === Stage.Consuming ? 0.55 : 1);
    const at = (this.chevronXY[count] ??= { x: 0, y: 0 });
    at.x = pt.x;
    at.y = tipY;
    return count + 1;
  }

  /** Shows pooled sprite `i` of `pool` with its tip (bottom centre) at (x, y). */
  private place(pool: Sprite[], i: number, frame: 'arrow' | 'chevron' | 'danger', x: number, y: number, w: number, h: number, alpha: number): void {
    let sp = pool[i];
    if (!sp) {
      sp = new Sprite(this.atlas.frames[frame]);
      sp.anchor.set(0.5, 1);
      pool.push(sp);
      this.view.addChild(sp);
    }
    sp.visible = true;
    sp.position.set(Math.round(x), Math.round(y));
    sp.width = w;
    sp.height = h;
    sp.alpha = alpha;
  }

  private onScreen(camera: Camera, x: number, y: number, margin: number): boolean {
    return x > -margin && x < camera.width + margin && y > -margin && y < camera.height + margin;
  }

  private retire(g: ScoreGain): void {
    g.text.view.removeFromParent();
    this.idleTexts.push(g.text);
  }
}

function hideFrom(pool: Sprite[], from: number): void {
  for (let i = from; i < pool.length; i++) pool[i]!.visible = false;
}
