// The lab's controls and read-outs over the microscope view (docs/lab.md): a toolbar (steer,
// inspect, measure, track; pause, single step, time-lapse or real time; the guided experiments),
// the card of the object in view, the measure and track read-outs, the experiment's text and an
// SVG layer for the measured line and the track's trail. It only displays and forwards; the lab
// (app/lab.ts) decides. Every label is text in the page, so it can be translated.
import type { Experiment } from '../app/experiments';
import { EXPERIMENTS } from '../app/experiments';
import { h, setChildren, setText } from './dom';

export type LabTool = 'steer' | 'inspect' | 'measure' | 'track';

export interface LabActions {
  tool(tool: LabTool): void;
  togglePause(): void;
  step(): void;
  realTime(on: boolean): void;
  closeCard(): void;
  nextObject(): void;
  trackSelected(): void;
  stopTrack(): void;
  downloadCsv(): void;
}

const TOOLS: readonly { tool: LabTool; label: string; title: string }[] = [
  { tool: 'steer', label: 'Steer', title: 'Hold the pointer where the cell should crawl' },
  { tool: 'inspect', label: 'Inspect', title: 'Click or tap any object to read what it is' },
  { tool: 'measure', label: 'Measure', title: 'Drag across the slide to read a distance in µm' },
  { tool: 'track', label: 'Track', title: 'Click or tap a cell to follow it: trail, speed, CSV' },
];

const SVG = 'http://www.w3.org/2000/svg';

export class LabPanel {
  readonly el: HTMLElement;
  /** Screen-space drawing over the view (measured line, trail); never takes the pointer. */
  readonly svg: SVGSVGElement;
  readonly measureLine: SVGLineElement;
  readonly trail: SVGPolylineElement;
  private readonly toolButtons = new Map<LabTool, HTMLButtonElement>();
  private readonly pauseButton: HTMLButtonElement;
  private readonly stepButton: HTMLButtonElement;
  private readonly speedButton: HTMLButtonElement;
  private readonly guideButton: HTMLButtonElement;
  private readonly card: HTMLElement;
  private readonly cardName: HTMLElement;
  private readonly cardSize: HTMLElement;
  private readonly cardActivity: HTMLElement;
  private readonly cardAbout: HTMLElement;
  private readonly measure: HTMLElement;
  private readonly track: HTMLElement;
  private readonly trackText: HTMLElement;
  private readonly guide: HTMLElement;
  private readonly hint: HTMLElement;
  private toolHint = '';
  private flashTimer = 0;
  private realTime = false;

  constructor(actions: LabActions) {
    const bar = h('div', { class: 'lab-bar', id: 'lab-bar', role: 'toolbar', 'aria-label': 'Lab tools' });
    for (const t of TOOLS) {
      const b = h(
        'button',
        { class: 'lab-btn', id: `lab-tool-${t.tool}`, title: t.title, 'aria-pressed': 'false', onclick: () => actions.tool(t.tool) },
        t.label,
      );
      this.toolButtons.set(t.tool, b);
      bar.append(b);
    }
    this.pauseButton = h('button', { class: 'lab-btn', id: 'lab-pause', onclick: () => actions.togglePause() }, 'Pause');
    this.stepButton = h('button', { class: 'lab-btn', id: 'lab-step', title: 'Advance one physics step', onclick: () => actions.step() }, 'Step');
    this.speedButton = h(
      'button',
      { class: 'lab-btn', id: 'lab-speed', 'aria-pressed': 'false', onclick: () => actions.realTime(!this.realTime) },
      'Real time',
    );
    this.guideButton = h('button', { class: 'lab-btn', id: 'lab-guide-toggle', 'aria-expanded': 'true', onclick: () => this.toggleGuide() }, 'Experiment');
    bar.append(h('span', { class: 'lab-sep', 'aria-hidden': 'true' }), this.pauseButton, this.stepButton, this.speedButton, this.guideButton);

    this.hint = h('div', { class: 'lab-hint', id: 'lab-hint', role: 'status' });
    this.measure = h('div', { class: 'lab-readout', id: 'lab-measure', hidden: true });
    this.trackText = h('span', { id: 'lab-track-text' });
    this.track = h(
      'div',
      { class: 'lab-readout', id: 'lab-track', hidden: true },
      this.trackText,
      h('button', { class: 'lab-btn lab-small', id: 'lab-csv', onclick: () => actions.downloadCsv() }, 'Download CSV'),
      h('button', { class: 'lab-btn lab-small', id: 'lab-track-stop', onclick: () => actions.stopTrack() }, 'Stop'),
    );

    this.cardName = h('h2', { class: 'lab-card-name', id: 'lab-card-name' });
    this.cardSize = h('p', { class: 'lab-card-size', id: 'lab-card-size' });
    this.cardActivity = h('p', { class: 'lab-card-activity', id: 'lab-card-activity' });
    this.cardAbout = h('p', { class: 'lab-card-about', id: 'lab-card-about' });
    this.card = h(
      'section',
      { class: 'lab-card', id: 'lab-card', 'aria-labelledby': 'lab-card-name', 'aria-live': 'polite', hidden: true },
      this.cardName,
      this.cardSize,
      this.cardActivity,
      this.cardAbout,
      h(
        'div',
        { class: 'lab-row' },
        h('button', { class: 'lab-btn lab-small', id: 'lab-card-next', onclick: () => actions.nextObject() }, 'Next object'),
        h('button', { class: 'lab-btn lab-small', id: 'lab-card-track', onclick: () => actions.trackSelected() }, 'Track this'),
        h('button', { class: 'lab-btn lab-small', id: 'lab-card-close', onclick: () => actions.closeCard() }, 'Close'),
      ),
    );
    this.guide = h('section', { class: 'lab-guide', id: 'lab-guide', 'aria-label': 'Experiment' });

    this.svg = document.createElementNS(SVG, 'svg');
    this.svg.setAttribute('class', 'lab-draw');
    this.svg.setAttribute('aria-hidden', 'true');
    this.trail = document.createElementNS(SVG, 'polyline');
    this.trail.setAttribute('class', 'lab-trail');
    this.measureLine = document.createElementNS(SVG, 'line');
    this.measureLine.setAttribute('class', 'lab-measure-line');
    this.svg.append(this.trail, this.measureLine);

    this.el = h(
      'div',
      { class: 'lab', id: 'lab', hidden: true },
      h('div', { class: 'lab-top' }, bar, this.hint, this.measure, this.track),
      this.card,
      this.guide,
    );
  }

  set visible(v: boolean) {
    this.el.hidden = !v;
    this.svg.style.display = v ? '' : 'none';
  }

  setTool(tool: LabTool): void {
    for (const [t, b] of this.toolButtons) b.setAttribute('aria-pressed', String(t === tool));
    const t = TOOLS.find((x) => x.tool === tool)!;
    this.toolHint = `${t.label}: ${t.title.charAt(0).toLowerCase()}${t.title.slice(1)}.`;
    if (!this.flashTimer) setText(this.hint, this.toolHint);
  }

  /** Why a key did nothing (a refused split, an overlay with nothing to show), in the hint line
   * under the toolbar for a few seconds: the game's tip line would run over the guide here. */
  flashHint(text: string, ms = 3500): void {
    clearTimeout(this.flashTimer);
    setText(this.hint, text);
    this.flashTimer = window.setTimeout(() => {
      this.flashTimer = 0;
      setText(this.hint, this.toolHint);
    }, ms);
  }

  setPaused(paused: boolean): void {
    setText(this.pauseButton, paused ? 'Play' : 'Pause');
    this.pauseButton.setAttribute('aria-pressed', String(paused));
  }

  /** The speed button says what pressing it switches to (the pond drop's ×0.25 is slow motion, not a
   * time-lapse); a scene shown at ×1 has nothing to switch. */
  setRealTime(on: boolean, sceneFactor: string, sceneName: 'time-lapse' | 'slow motion'): void {
    this.realTime = on;
    this.speedButton.setAttribute('aria-pressed', String(on));
    setText(this.speedButton, on ? `${sceneName.charAt(0).toUpperCase()}${sceneName.slice(1)} ${sceneFactor}` : 'Real time ×1');
    this.speedButton.hidden = sceneFactor === '×1';
  }

  showCard(name: string, size: string, activity: string, about: string): void {
    setText(this.cardName, name);
    setText(this.cardSize, size);
    setText(this.cardActivity, activity);
    setText(this.cardAbout, about);
    this.card.hidden = false;
  }

  hideCard(): void {
    this.card.hidden = true;
  }

  get cardShown(): boolean {
    return !this.card.hidden;
  }

  showMeasure(text: string | null): void {
    this.measure.hidden = text === null;
    if (text !== null) setText(this.measure, text);
  }

  showTrack(text: string | null): void {
    this.track.hidden = text === null;
    if (text !== null) setText(this.trackText, text);
  }

  /** The experiment's text, or the list of experiments when none is chosen. */
  showExperiment(e: Experiment | undefined, linkFor: (e: Experiment | undefined, query?: string) => string): void {
    if (!e) {
      setChildren(
        this.guide,
        h('h2', { class: 'lab-guide-title' }, 'Guided experiments'),
        h('ul', { class: 'lab-guide-list' }, ...EXPERIMENTS.map((x) => h('li', {}, h('a', { href: linkFor(x), id: `lab-exp-${x.id}` }, x.title)))),
      );
      return;
    }
    setChildren(
      this.guide,
      h('h2', { class: 'lab-guide-title', id: 'lab-guide-title' }, e.title),
      h('ol', { class: 'lab-guide-steps' }, ...e.steps.map((s) => h('li', {}, s))),
      e.links ? h('p', { class: 'lab-row' }, ...e.links.map((l) => h('a', { class: 'lab-link', href: linkFor(e, l.query) }, l.label))) : null,
      e.missing ? h('p', { class: 'lab-missing', id: 'lab-guide-missing' }, e.missing) : null,
      h('p', { class: 'lab-row' }, h('a', { class: 'lab-link', href: linkFor(undefined) }, 'All experiments')),
    );
  }

  private toggleGuide(): void {
    const open = this.guide.hidden;
    this.guide.hidden = !open;
    this.guideButton.setAttribute('aria-expanded', String(open));
  }
}
