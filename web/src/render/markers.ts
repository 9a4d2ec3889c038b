// On-world markers of the game (thesis 3.3.2, Figure 3.13), drawn in screen space over the
// microscope view so they read at every zoom: a green arrow over every rigid cell the player can
// absorb now (soft body flags bit 0), a score-gain number that rises and fades from a world point,
// and a consumption marker (an amber chevron) over every object absorbed by the player, with the
// key to hold written once above them. All off until enabled (`SceneRenderer.setHints`).
// The placement and timing rules are in marker_rules.ts.
import { BitmapFont, BitmapText, Container, Sprite } from 'pixi.js';
import { Section, type StateBuffer } from '../core/state_buffer';
import type { Atlas } from './atlas';
import type { Camera } from './camera';
import {
  agarOwner,
  agarStage,
  amoebaRigidInside,
  hasSoftOwner,
  SOFT_BODY_RIGID,
  SOFT_FLAG_ABSORBABLE,
  softFlags,
  softOwner,
  softStage,
  Stage,
} from './state_fields';
import { ARROW_PX, arrowPlacement, CHEVRON_PX, clearOfLabel, DEFAULT_HINTS, insidePolygon, labelPlacement, SCORE_SECONDS, scorePopup, type Hints } from './marker_rules';

const FONT = 'PhagoMarker';
const MAX_SCORES = 16;

interface ScoreGain {
  x: number;
  y: number;
  text: BitmapText;
  start: number;
}

export class MarkerLayer {
  readonly view = new Container();
  private hints: Hints = { ...DEFAULT_HINTS };
  private readonly arrows: Sprite[] = [];
  private readonly chevrons: Sprite[] = [];
  private readonly chevronXY: { x: number; y: number }[] = [];
  private label: BitmapText | null = null;
  private readonly scores: ScoreGain[] = [];
  private readonly idleTexts: BitmapText[] = [];
  private fontReady = false;
  private clock = 0;
  private readonly pt = { x: 0, y: 0 };
  private readonly labelBox = { x: 0, y: 0, w: 0, h: 0 };
  /** Green arrows drawn by the last update (the HUD's tip mentions them only then). */
  arrowsShown = 0;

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
    this.ensureFont();
    if (this.scores.length >= MAX_SCORES) this.retire(this.scores.shift()!);
    const text = this.idleTexts.pop() ?? new BitmapText({ text: '', style: { fontFamily: FONT, fontSize: 26 } });
    text.anchor.set(0.5, 1);
    text.tint = 0xfff1a8;
    text.text = `+${Math.round(points)}`;
    this.view.addChild(text);
    this.scores.push({ x, y, text, start: this.clock });
  }

  /** `elapsed`: wall seconds since the last frame (popups keep their pace however fast the
   * simulation runs; a frame counts at most 0.1 s, so a stalled page still shows them). */
  update(s: StateBuffer, camera: Camera, elapsed: number, reducedMotion: boolean): void {
    this.clock += Math.min(0.1, Math.max(0, elapsed));
    const time = this.clock;
    let arrows = 0, chevrons = 0;
    const pt = this.pt;
    const p = s.playerIndex;
    const player = p >= 0 && p < s.amoebaCount ? p : -1;
    const f = s.f32, u = s.u32;
    if (this.hints.absorbableArrows || this.hints.consumeMarker) {
      const pid = player >= 0 ? s.amoebaId(player) : -1;
      const vStride = s.stride(Section.Vertices);
      for (let i = 0; i < s.softBodyCount; i++) {
        if (s.softBodyKind(i) !== SOFT_BODY_RIGID) continue;
        const r = s.record(Section.SoftBodies, i);
        const stage = softStage(s, i);
        const kx = f[r + 4]!, ky = f[r + 5]!;
        if (this.hints.absorbableArrows && stage === Stage.Free && softFlags(s, i) & SOFT_FLAG_ABSORBABLE) {
          // The cell's top on screen: its highest outline point.
          const first = u[r + 2]!, n = u[r + 3]!, satR = f[r + 7]!;
          let top = -Infinity;
          for (let k = 0; k < n; k++) top = Math.max(top, f[s.record(Section.Vertices, first) + k * vStride + 1]!);
          camera.worldToScreen(kx, top + satR, pt);
          const at = arrowPlacement(pt.x, pt.y, time, reducedMotion);
          if (this.onScreen(camera, at.x, at.y, 40)) this.place(this.arrows, arrows++, 'arrow', at.x, at.y, ARROW_PX.w, ARROW_PX.h, 1);
        }
        if (this.hints.consumeMarker && player >= 0 && stage >= Stage.Absorbed && this.ownedRigid(s, i, player, pid, kx, ky)) {
          chevrons = this.addChevron(camera, kx, ky, f[r + 11]! * 0.5, stage, chevrons);
        }
      }
      if (this.hints.consumeMarker && player >= 0) {
        for (let i = 0; i < s.agarCount; i++) {
          const stage = agarStage(s, i);
          if (stage < Stage.Absorbed || agarOwner(s, i) !== pid) continue;
          const r = s.record(Section.Agar, i);
          chevrons = this.addChevron(camera, f[r]!, f[r + 1]!, f[r + 2]!, stage, chevrons);
        }
      }
    }
    hideFrom(this.arrows, arrows);
    this.arrowsShown = arrows;
    hideFrom(this.chevrons, chevrons);
    const at = chevrons > 0 ? labelPlacement(this.chevronXY, chevrons) : null;
    if (at) {
      this.ensureFont();
      if (!this.label) {
        this.label = new BitmapText({ text: this.hints.consumeKeyLabel, style: { fontFamily: FONT, fontSize: 20 } });
        this.label.anchor.set(0.5, 1);
        this.view.addChild(this.label);
      }
      this.label.visible = true;
      this.label.position.set(Math.round(at.x), Math.round(at.y));
    } else if (this.label) this.label.visible = false;
    const lb = this.labelBox, label = at && this.label ? this.label : null;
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
      const y = clearOfLabel(pt.x, pt.y - 12 - pop.rise, g.text.width, g.text.height, label ? lb : null);
      g.text.position.set(Math.round(pt.x), Math.round(y));
      g.text.alpha = pop.alpha;
    }
  }

  /** An absorbed rigid cell belongs to the player: by its owner word when the core writes one
   * (proposed soft-body word 16), else by lying inside the player's outline while the player
   * reports a rigid cell inside. */
  private ownedRigid(s: StateBuffer, i: number, player: number, pid: number, kx: number, ky: number): boolean {
    if (hasSoftOwner(s)) return softOwner(s, i) === pid;
    if (amoebaRigidInside(s, player) === 0) return false;
    const first = s.amoebaFirstVertex(player), n = s.amoebaVertexCount(player);
    return insidePolygon(kx, ky, n, (k) => s.vertexX(first + k), (k) => s.vertexY(first + k));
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
  private place(pool: Sprite[], i: number, frame: 'arrow' | 'chevron', x: number, y: number, w: number, h: number, alpha: number): void {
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
    g.text.removeFromParent();
    this.idleTexts.push(g.text);
  }

  private ensureFont(): void {
    if (this.fontReady) return;
    this.fontReady = true;
    BitmapFont.install({
      name: FONT,
      style: {
        fontFamily: 'system-ui, "DejaVu Sans", Arial, sans-serif',
        fontSize: 40,
        fontWeight: 'bold',
        fill: '#ffffff',
        stroke: { color: '#1b1710', width: 7, join: 'round' },
      },
      chars: [['a', 'z'], ['A', 'Z'], ['0', '9'], ' +-:!?.,/()←→↑↓'],
      resolution: Math.min(2, globalThis.devicePixelRatio || 1),
      padding: 6,
    });
  }
}

function hideFrom(pool: Sprite[], from: number): void {
  for (let i = from; i < pool.length; i++) pool[i]!.visible = false;
}
