// <phago-game mode="game" scene="demo" quality="auto" seed="42" time-limit="90"> over mount().
// Sizes to its box (display: block, 16:10 by default: set a width, a height or an aspect-ratio in
// CSS), re-dispatches every event as a DOM CustomEvent "phago-<name>" (bubbling, composed) with the
// payload in `detail`, and shows errors inside itself. Changing an attribute restarts with it.
import type { Snapshot } from '../app/snapshot';
import { EVENT_NAMES } from './events';
import { mount, type PhagoHandle } from './mount';
import type { PhagoOptions } from './options';

const ATTRS: Record<string, keyof PhagoOptions> = {
  mode: 'mode',
  scene: 'scene',
  quality: 'quality',
  seed: 'seed',
  'time-limit': 'timeLimit',
  'assets-url': 'assetsUrl',
  muted: 'muted',
  optics: 'optics',
  experiment: 'experiment',
};

export class PhagoGameElement extends HTMLElement {
  static get observedAttributes(): string[] {
    return Object.keys(ATTRS);
  }

  private handle: PhagoHandle | null = null;
  private generation = 0;
  private pending: Promise<PhagoHandle | null> | null = null;

  /** The live handle (null before `phago-ready`, after an error or once disconnected). */
  get game(): PhagoHandle | null {
    return this.handle;
  }

  /** Resolves with the handle once the instance is ready (null if it failed). */
  get whenReady(): Promise<PhagoHandle | null> {
    return this.pending ?? Promise.resolve(this.handle);
  }

  options(): PhagoOptions {
    const o: Record<string, string> = {};
    for (const [attr, key] of Object.entries(ATTRS)) {
      const v = this.getAttribute(attr);
      if (v !== null) o[key] = v;
    }
    return o;
  }

  connectedCallback(): void {
    this.start();
  }

  disconnectedCallback(): void {
    this.stop();
  }

  attributeChangedCallback(_name: string, old: string | null, value: string | null): void {
    if (old !== value && this.isConnected && (this.handle || this.pending)) this.start();
  }

  pause(): void {
    this.handle?.pause();
  }

  resume(): void {
    this.handle?.resume();
  }

  restart(options?: PhagoOptions): Promise<void> {
    return this.handle ? this.handle.restart(options) : Promise.resolve();
  }

  mute(muted = true): void {
    this.handle?.mute(muted);
  }

  /** Switches the imaging mode ("brightfield", "phase", "darkfield", "dic"); throws on another name. */
  setOptics(mode: string): void {
    this.handle?.setOptics(mode);
  }

  split(): void {
    this.handle?.split();
  }

  snapshot(): Snapshot | null {
    return this.handle?.snapshot() ?? null;
  }

  private start(): void {
    this.stop();
    const gen = ++this.generation;
    const on: Record<string, (d: unknown) => void> = {};
    for (const name of EVENT_NAMES) {
      on[name] = (detail) => {
        if (gen === this.generation) this.dispatchEvent(new CustomEvent(`phago-${name}`, { detail, bubbles: true, composed: true }));
      };
    }
    this.pending = mount(this, this.options(), { on })
      .then((h) => {
        if (gen !== this.generation) {
          h.destroy();
          return null;
        }
        this.handle = h;
        return h;
      })
      .catch(() => null) // already shown in the element and sent as phago-error
      .finally(() => {
        if (gen === this.generation) this.pending = null;
      });
  }

  private stop(): void {
    this.generation++;
    this.handle?.destroy();
    this.handle = null;
    // A start-up still in flight (or one that failed) leaves its box: remove it now.
    for (const el of [...this.querySelectorAll(':scope > .phago-box')]) el.remove();
  }
}

/** Defines <phago-game> (once; a second call is a no-op). */
export function defineElement(name = 'phago-game'): void {
  if (!customElements.get(name)) customElements.define(name, class extends PhagoGameElement {});
}
