// A small FPS / physics-time overlay, toggled with F or from the settings.
import type { FrameTimings } from '../app/frame_loop';
import { h, setText } from './dom';

export interface OverlayFacts {
  timings: FrameTimings;
  quality: string;
  auto: boolean;
  bodies: number;
  particles: number;
  drawCalls: number;
}

export class FpsOverlay {
  readonly el: HTMLElement;
  private lastUpdate = 0;

  constructor() {
    this.el = h('div', { class: 'fps', id: 'fps', hidden: true, 'aria-hidden': 'true' });
  }

  get visible(): boolean {
    return !this.el.hidden;
  }

  set visible(v: boolean) {
    this.el.hidden = !v;
  }

  /** Refreshes at most four times a second (the numbers are moving averages anyway). */
  update(f: OverlayFacts, now: number): void {
    if (this.el.hidden || now - this.lastUpdate < 250) return;
    this.lastUpdate = now;
    const t = f.timings;
    setText(
      this.el,
      `${t.fps.toFixed(0)} fps · frame ${t.frameMs.toFixed(1)} ms\n` +
        `physics ${t.stepMsPerStep.toFixed(2)} ms/step × ${t.stepsPerFrame.toFixed(1)}\n` +
        `draw ${(t.updateMs + t.renderMs).toFixed(1)} ms · ${f.drawCalls} calls\n` +
        `quality ${f.auto ? `auto → ${f.quality}` : f.quality} · ${f.bodies} bodies · ${f.particles} particles`,
    );
  }
}
