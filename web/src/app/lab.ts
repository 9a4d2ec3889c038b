// The lab mode's tools (docs/lab.md): inspect an object (its card, read from the state buffer
// every frame), measure a distance, track an object (trail, speed, CSV), pause and single-step,
// the time-lapse or real time. It reads each frame's state and the scene's microscope block and
// changes nothing in the world but through the session (pause, step) and the pointer, which does
// not steer while a tool other than Steer is chosen.
import type { StateBuffer } from '../core/state_buffer';
import { BacteriumWord, Section, SoftBodyKind } from '../core/state_layout';
import type { InputController } from '../input/input_controller';
import type { Camera, Point } from '../render/camera';
import type { LabPanel, LabTool } from '../ui/lab_panel';
import { aboutObject } from './biology';
import { describe, indexOf, pick, type ObjectRef } from './lab_objects';
import { pathSpeed, Track, trackCsv } from './lab_track';
import { formatTimeFactor, timeFactorName, type Microscope } from './microscope';
import { formatLength } from './scale_bar_length';
import * as F from './state_fields';

/** Pointer grace for picking small objects, CSS px. */
const PICK_SLACK_PX = 8;
/** The track's speed is read over this much of the organisms' time, s. */
const SPEED_WINDOW = 60;
/** Trail points drawn at most (the newest). */
const TRAIL_POINTS = 600;

export interface LabHost {
  readonly camera: Camera;
  latest(): StateBuffer | null;
  paused(): boolean;
  /** Where the CSV goes (a download on the page). */
  save(filename: string, text: string): void;
}

export interface LabSnapshot {
  tool: LabTool;
  realTime: boolean;
  /** Simulated seconds per wall second: 1 at the scene's time-lapse, 1/timeFactor in real time. */
  timeScale: number;
  selected: { kind: string; id: number; name: string; x: number; y: number; sizeMicrometres: number; activity: string } | null;
  measure: { micrometres: number; from: Point; to: Point } | null;
  track: { id: number; name: string; samples: number; speedMicrometresPerMinute: number | null; csv: string } | null;
  /** The guided experiment shown (?experiment=, the embed's experiment option), or null. */
  experiment: string | null;
}

export class Lab {
  tool: LabTool = 'steer';
  realTime = false;
  private selected: ObjectRef | null = null;
  /** The selection's name when last seen (a digested object keeps its card). */
  private selectedName = '';
  private measureFrom: Point | null = null;
  private measureTo: Point | null = null;
  private measuring: number | null = null;
  private track: Track | null = null;
  private readonly p: Point = { x: 0, y: 0 };
  private readonly detach: () => void;

  constructor(
    private readonly panel: LabPanel,
    private readonly canvas: HTMLElement,
    private readonly input: InputController,
    private readonly microscope: Microscope,
    private readonly host: LabHost,
  ) {
    const down = (e: Event) => this.onDown(e as PointerEvent),
      move = (e: Event) => this.onMove(e as PointerEvent),
      up = (e: Event) => this.onUp(e as PointerEvent);
    canvas.addEventListener('pointerdown', down);
    canvas.addEventListener('pointermove', move);
    canvas.addEventListener('pointerup', up);
    canvas.addEventListener('pointercancel', up);
    this.detach = () => {
      canvas.removeEventListener('pointerdown', down);
      canvas.removeEventListener('pointermove', move);
      canvas.removeEventListener('pointerup', up);
      canvas.removeEventListener('pointercancel', up);
    };
    this.setTool('steer');
    this.setRealTime(false);
    panel.visible = true;
  }

  /** Simulated seconds per wall second (the frame loop's clock runs this much faster). */
  get timeScale(): number {
    return this.realTime ? 1 / this.microscope.timeFactor : 1;
  }

  setTool(tool: LabTool): void {
    this.tool = tool;
    this.input.pointerSteers = tool === 'steer';
    this.input.releaseAll();
    this.panel.setTool(tool);
    this.canvas.style.cursor = tool === 'steer' ? '' : 'crosshair';
    // From the keyboard, Inspect and Track start with the cell being steered.
    const s = this.host.latest();
    if (s && (tool === 'inspect' || tool === 'track') && !this.selected) {
      const p = F.playerIndex(s);
      if (p >= 0) this.select({ kind: 'amoeba', id: s.amoebaId(p) });
    }
  }

  setRealTime(on: boolean): void {
    this.realTime = on;
    const f = this.microscope.timeFactor;
    this.panel.setRealTime(on, formatTimeFactor(f), timeFactorName(f));
  }

  select(ref: ObjectRef | null): void {
    this.selected = ref;
    if (!ref) this.panel.hideCard();
    this.refresh();
  }

  /** The next object after the selected one, nearest to the view's centre first. */
  nextObject(): void {
    const s = this.host.latest();
    if (!s) return;
    const c = this.host.camera;
    const all: (ObjectRef & { d: number })[] = [];
    for (let i = 0; i < s.amoebaCount; i++)
      all.push({ kind: 'amoeba', id: s.amoebaId(i), d: Math.hypot(s.amoebaCentroidX(i) - c.x, s.amoebaCentroidY(i) - c.y) });
    for (let i = 0; i < s.softBodyCount; i++) {
      const kind = s.softBodyKind(i) === SoftBodyKind.RigidCell ? 'rigidCell' : 'platelet';
      all.push({ kind, id: s.softBodyId(i), d: Math.hypot(s.softBodyKernelX(i) - c.x, s.softBodyKernelY(i) - c.y) });
    }
    for (let i = 0; i < s.agarCount; i++) all.push({ kind: 'agar', id: s.agarId(i), d: Math.hypot(s.agarX(i) - c.x, s.agarY(i) - c.y) });
    for (let i = 0; i < s.bacteriumCount; i++) {
      const r = s.record(Section.Bacteria, i);
      all.push({ kind: 'bacterium', id: s.u32[r + BacteriumWord.id]!, d: Math.hypot(s.f32[r + BacteriumWord.x]! - c.x, s.f32[r + BacteriumWord.y]! - c.y) });
    }
    all.sort((a, b) => a.d - b.d || a.id - b.id);
    const at = this.selected ? all.findIndex((o) => o.id === this.selected!.id) : -1;
    const next = all[(at + 1) % Math.max(1, all.length)];
    if (next) this.select({ kind: next.kind, id: next.id });
  }

  trackSelected(): void {
    const s = this.host.latest();
    if (!s || !this.selected) return;
    const info = describe(s, this.microscope, this.selected);
    if (!info) return;
    this.track = new Track(info.id, info.name);
    this.track.add(s.time, info.x, info.y);
    this.refresh();
  }

  stopTrack(): void {
    this.track = null;
    this.refresh();
  }

  downloadCsv(): void {
    if (!this.track) return;
    const name = this.track.name
      .replace(/[^a-z0-9]+/gi, '-')
      .replace(/^-|-$/g, '')
      .toLowerCase();
    this.host.save(`phago-track-${name}-${this.track.id}.csv`, this.csv());
  }

  private csv(): string {
    return this.track ? trackCsv(this.track.samples, this.microscope.micrometresPerUnit, this.microscope.timeFactor) : '';
  }

  /** After every frame that stepped and every single step: the tracked object's position. */
  sample(s: StateBuffer): void {
    const t = this.track;
    if (!t) return;
    const info = describe(s, this.microscope, this.refOf(t, s));
    if (info) t.add(s.time, info.x, info.y);
  }

  /** Every drawn frame: the card, the read-outs and the screen-space drawing follow the camera. */
  refresh(): void {
    const s = this.host.latest();
    const panel = this.panel;
    panel.setPaused(this.host.paused());
    if (s && this.selected) {
      const info = describe(s, this.microscope, this.selected);
      if (info) {
        this.selectedName = info.name;
        panel.showCard(
          info.name,
          info.widthMicrometres !== undefined
            ? `About ${formatLength(info.sizeMicrometres)} long, ${formatLength(info.widthMicrometres)} wide`
            : `About ${formatLength(info.sizeMicrometres)} ${info.kind === 'rigidCell' ? 'long' : 'across'}`,
          `Now: ${info.activity}`,
          aboutObject(info.name),
        );
      } else panel.showCard(this.selectedName, 'Gone', 'Now: digested, nothing is left of it', aboutObject(this.selectedName));
    }
    const c = this.host.camera;
    if (this.measureFrom && this.measureTo) {
      const a = c.worldToScreen(this.measureFrom.x, this.measureFrom.y),
        b = c.worldToScreen(this.measureTo.x, this.measureTo.y);
      const line = panel.measureLine;
      line.setAttribute('x1', String(a.x));
      line.setAttribute('y1', String(a.y));
      line.setAttribute('x2', String(b.x));
      line.setAttribute('y2', String(b.y));
      line.style.display = '';
      panel.showMeasure(`Distance: ${formatLength(this.measured()!)}`);
    } else {
      panel.measureLine.style.display = 'none';
      panel.showMeasure(null);
    }
    const t = this.track;
    if (t) {
      const pts: string[] = [];
      for (let i = Math.max(0, t.samples.length - TRAIL_POINTS); i < t.samples.length; i++) {
        const q = c.worldToScreen(t.samples[i]!.x, t.samples[i]!.y, this.p);
        pts.push(`${q.x.toFixed(1)},${q.y.toFixed(1)}`);
      }
      panel.trail.setAttribute('points', pts.join(' '));
      const v = this.speed();
      panel.showTrack(`Tracking the ${t.name}: ${v === null ? 'speed after a few seconds' : `${v.toFixed(1)} µm/min`} · ${t.samples.length} points`);
    } else {
      panel.trail.setAttribute('points', '');
      panel.showTrack(null);
    }
  }

  snapshot(): Omit<LabSnapshot, 'experiment'> {
    const s = this.host.latest();
    const info = s && this.selected ? describe(s, this.microscope, this.selected) : null;
    const t = this.track;
    const m = this.measured();
    return {
      tool: this.tool,
      realTime: this.realTime,
      timeScale: this.timeScale,
      selected: info
        ? { kind: info.kind, id: info.id, name: info.name, x: info.x, y: info.y, sizeMicrometres: info.sizeMicrometres, activity: info.activity }
        : null,
      measure: m !== null ? { micrometres: m, from: { ...this.measureFrom! }, to: { ...this.measureTo! } } : null,
      track: t ? { id: t.id, name: t.name, samples: t.samples.length, speedMicrometresPerMinute: this.speed(), csv: this.csv() } : null,
    };
  }

  dispose(): void {
    this.detach();
    this.input.pointerSteers = true;
    this.canvas.style.cursor = '';
    this.panel.visible = false;
    this.panel.hideCard();
  }

  private measured(): number | null {
    const a = this.measureFrom,
      b = this.measureTo;
    return a && b ? Math.hypot(b.x - a.x, b.y - a.y) * this.microscope.micrometresPerUnit : null;
  }

  private speed(): number | null {
    const t = this.track;
    if (!t || t.samples.length < 2) return null;
    const { micrometresPerUnit, timeFactor } = this.microscope;
    const last = t.samples[t.samples.length - 1]!.t;
    return pathSpeed(t.samples, micrometresPerUnit, timeFactor, last - SPEED_WINDOW / timeFactor);
  }

  /** The tracked object's kind is found again by its id (it is the selection's, or an amoeba's). */
  private refOf(t: Track, s: StateBuffer): ObjectRef {
    for (const kind of ['amoeba', 'rigidCell', 'agar', 'bacterium'] as const) if (indexOf(s, { kind, id: t.id }) >= 0) return { kind, id: t.id };
    return { kind: 'platelet', id: t.id };
  }

  private world(e: PointerEvent): Point {
    const r = this.canvas.getBoundingClientRect();
    return this.host.camera.screenToWorld(e.clientX - r.left, e.clientY - r.top, { x: 0, y: 0 });
  }

  private onDown(e: PointerEvent): void {
    if (this.tool === 'steer' || e.button !== 0) return;
    const w = this.world(e);
    const s = this.host.latest();
    if (this.tool === 'measure') {
      this.measureFrom = w;
      this.measureTo = { ...w };
      this.measuring = e.pointerId;
      this.canvas.setPointerCapture?.(e.pointerId);
    } else if (s) {
      const ref = pick(s, w.x, w.y, PICK_SLACK_PX / this.host.camera.zoom);
      if (this.tool === 'inspect') this.select(ref);
      else if (ref) {
        this.select(ref);
        this.trackSelected();
      }
    }
    e.preventDefault();
    this.refresh();
  }

  private onMove(e: PointerEvent): void {
    if (this.measuring !== e.pointerId) return;
    this.measureTo = this.world(e);
    this.refresh();
  }

  private onUp(e: PointerEvent): void {
    if (this.measuring !== e.pointerId) return;
    this.measureTo = this.world(e);
    this.measuring = null;
    this.refresh();
  }
}
