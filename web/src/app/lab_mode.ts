// The lab mode's part of the session (docs/lab.md): its tools (lab.ts) and their panel, both
// chunks of their own loaded when the lab first starts, so the other modes' first frame does not
// wait for them; the toolbar's actions; the lab's own pause and single step; the guided
// experiment's card. The session owns the world, the loop and the state; this reads and asks.
import type { StateBuffer } from '../core/state_buffer';
import type { InputController } from '../input/input_controller';
import type { Camera } from '../render/camera';
import type { LabActions } from '../ui/lab_panel';
import type { Ui } from '../ui/ui';
import type { Experiment } from './experiments';
import type { FrameLoop } from './frame_loop';
import type { Lab, LabSnapshot } from './lab';
import { formatTimeFactor, timeFactorName, type Microscope } from './microscope';

/** What the lab needs of its session. */
export interface LabModeHost {
  readonly ui: Ui;
  readonly camera: Camera;
  /** Whether the world runs (the lab's pause holds it still). */
  playing(): boolean;
  paused(): boolean;
  /** Whether the lab is still the session's mode (a session destroyed or gone to the menu is not). */
  inLab(): boolean;
  /** Holds the world still without a menu (the session's pause without its panel). */
  holdStill(): void;
  resume(): void;
  loop(): FrameLoop | null;
  canvas(): HTMLCanvasElement | null;
  input(): InputController | null;
  microscope(): Microscope;
  /** ?experiment= of the page, if any. */
  experiment: string | null;
  seed(): number;
}

export class LabMode {
  /** The tools while the lab runs. */
  private tools: Lab | null = null;
  /** What the lab's toolbar and card do (UiActions.lab forwards here). */
  readonly actions: LabActions = {
    tool: (t) => this.tools?.setTool(t),
    togglePause: () => (this.host.playing() ? this.host.holdStill() : this.host.resume()),
    step: () => this.step(),
    realTime: (on) => this.tools?.setRealTime(on),
    closeCard: () => this.tools?.select(null),
    nextObject: () => this.tools?.nextObject(),
    trackSelected: () => this.tools?.trackSelected(),
    stopTrack: () => this.tools?.stopTrack(),
    downloadCsv: () => this.tools?.downloadCsv(),
  };

  constructor(private readonly host: LabModeHost) {}

  get active(): boolean {
    return this.tools !== null;
  }

  /** How much faster than real time the world runs (1 outside the lab). */
  get timeScale(): number {
    return this.tools?.timeScale ?? 1;
  }

  /** Loads the tools and their panel and shows them (if the lab is still wanted by then). */
  async start(): Promise<void> {
    const [{ Lab }, { findExperiment }, panel] = await Promise.all([import('./lab'), import('./experiments'), this.host.ui.lab.get()]);
    const h = this.host,
      canvas = h.canvas(),
      input = h.input(),
      loop = h.loop();
    if (!h.inLab() || this.tools || !canvas || !input || !loop) return;
    this.tools = new Lab(panel, canvas, input, h.microscope(), {
      camera: h.camera,
      latest: () => loop.latest,
      paused: () => h.paused(),
      save: (filename, text) => saveText(filename, text),
    });
    const experiment = h.experiment ? findExperiment(h.experiment) : undefined;
    panel.showExperiment(experiment, (e, query) => this.experimentLink(e, query));
  }

  end(): void {
    this.tools?.dispose();
    this.tools = null;
  }

  /** The lab's single step: holds the world still if it runs, then one physics step. */
  private step(): void {
    const loop = this.host.loop();
    if (!this.tools || !loop) return;
    if (this.host.playing()) this.host.holdStill();
    if (!this.host.paused()) return;
    this.tools.sample(loop.stepOnce());
    this.tools.refresh();
  }

  sample(s: StateBuffer): void {
    this.tools?.sample(s);
  }

  refresh(): void {
    this.tools?.refresh();
  }

  /** The scale bar's time line: the time-lapse factor where it is true, in the lab. */
  timeLine(m: Microscope): string {
    if (!this.tools) return '';
    if (this.tools.realTime) return '×1 real time';
    return `${formatTimeFactor(m.timeFactor)} ${timeFactorName(m.timeFactor)}`;
  }

  snapshot(): LabSnapshot | null {
    return this.tools ? { ...this.tools.snapshot(), experiment: this.host.experiment } : null;
  }

  /** A link to experiment `e` (or the lab's list) on this page, with the same seed. */
  private experimentLink(e: Experiment | undefined, query?: string): string {
    const q = new URLSearchParams({ mode: 'lab' });
    if (e) q.set('experiment', e.id);
    q.set('seed', String(this.host.seed()));
    return `?${q.toString()}${query ? `&${query}` : ''}`;
  }
}

/** Offers `text` as a file download. */
function saveText(filename: string, text: string): void {
  const url = URL.createObjectURL(new Blob([text], { type: 'text/csv' }));
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  a.click();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}
