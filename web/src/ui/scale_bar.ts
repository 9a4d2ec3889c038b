// The scale bar in the view's corner (docs/lab.md): a round length of the slide (scale_bar_length.ts)
// drawn at its true length for the current zoom, and the time-lapse factor beside it.
import { formatLength, scaleBar, type ScaleBar } from '../app/scale_bar_length';
import { h, setText } from './dom';

/** The bar is at most this long, CSS px. */
const MAX_BAR_PX = 160;

export class ScaleBarView {
  readonly el: HTMLElement;
  private readonly line: HTMLElement;
  private readonly label: HTMLElement;
  private readonly time: HTMLElement;
  /** What the bar shows now (the snapshot reports it). */
  current: ScaleBar | null = null;

  constructor() {
    this.line = h('div', { class: 'scale-line', id: 'scale-bar-line' });
    this.label = h('div', { class: 'scale-label', id: 'scale-bar-label' });
    this.time = h('div', { class: 'scale-time', id: 'scale-time', title: 'How much faster than life the slide runs' });
    this.el = h('div', { class: 'scale-bar', id: 'scale-bar', role: 'img', 'aria-label': 'Scale bar', hidden: true }, this.label, this.line, this.time);
  }

  set visible(v: boolean) {
    this.el.hidden = !v;
  }

  /** The bar for `zoom` CSS px per world unit; `time`: the time-lapse label, or '' for none. */
  update(zoom: number, micrometresPerUnit: number, time: string): void {
    const bar = (this.current = scaleBar(zoom, micrometresPerUnit, MAX_BAR_PX));
    const w = `${bar.pixels.toFixed(2)}px`;
    if (this.line.style.width !== w) this.line.style.width = w;
    const text = formatLength(bar.micrometres);
    setText(this.label, text);
    this.el.setAttribute('aria-label', `Scale bar: ${text}`);
    setText(this.time, time);
    this.time.hidden = time === '';
  }
}
