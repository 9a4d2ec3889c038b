// The loading indicator: what is loading and how far along (the wasm core is most of the bytes).
import { setText } from './dom';

export class LoadingView {
  private readonly label: HTMLElement;
  private readonly bar: HTMLElement;
  private readonly percent: HTMLElement;

  constructor(private readonly el: HTMLElement) {
    this.label = el.querySelector<HTMLElement>('.loading-label') ?? el;
    this.bar = el.querySelector<HTMLElement>('.loading-bar > span') ?? el;
    this.percent = el.querySelector<HTMLElement>('.loading-percent') ?? el;
  }

  /** `fraction` 0..1 of the whole load. */
  progress(fraction: number, label: string): void {
    const f = Math.max(0, Math.min(1, fraction));
    this.el.hidden = false;
    setText(this.label, label);
    this.bar.style.width = `${(f * 100).toFixed(1)}%`;
    setText(this.percent, `${Math.round(f * 100)}%`);
    this.el.setAttribute('aria-valuenow', String(Math.round(f * 100)));
  }

  hide(): void {
    this.el.hidden = true;
  }
}
