// The on-screen buttons for touch and pen: EAT (Q on a keyboard), hold it to digest; SPLIT
// (Space), tap it to divide the player's cells.
import { h } from './dom';

export class TouchControls {
  readonly el: HTMLElement;
  private readonly eat: HTMLButtonElement;
  private readonly split: HTMLButtonElement;

  constructor(setHeld: (held: boolean) => void, setSplit: (held: boolean) => void) {
    this.eat = h(
      'button',
      { class: 'eat', id: 'touch-eat', 'aria-label': 'Eat: hold to digest what is inside (Q)' },
      h('span', { class: 'eat-label' }, 'EAT'),
      h('small', {}, 'hold'),
    );
    const down = (e: Event) => {
      e.preventDefault();
      this.eat.classList.add('held');
      setHeld(true);
    };
    const up = () => {
      this.eat.classList.remove('held');
      setHeld(false);
    };
    this.eat.addEventListener('pointerdown', (e) => {
      this.eat.setPointerCapture?.(e.pointerId);
      down(e);
    });
    for (const type of ['pointerup', 'pointercancel', 'lostpointercapture']) this.eat.addEventListener(type, up);
    this.eat.addEventListener('contextmenu', (e) => e.preventDefault());
    // Held from the keyboard too (Space / Enter while focused).
    this.eat.addEventListener('keydown', (e) => {
      if ((e.key === ' ' || e.key === 'Enter') && !e.repeat) down(e);
    });
    this.eat.addEventListener('keyup', (e) => {
      if (e.key === ' ' || e.key === 'Enter') up();
    });
    this.split = h(
      'button',
      { class: 'eat split', id: 'touch-split', 'aria-label': 'Split: divide your cells (Space)' },
      h('span', { class: 'eat-label' }, 'SPLIT'),
      h('small', {}, 'tap'),
    );
    this.split.addEventListener('pointerdown', (e) => {
      e.preventDefault();
      setSplit(true);
    });
    for (const type of ['pointerup', 'pointercancel', 'lostpointercapture']) this.split.addEventListener(type, () => setSplit(false));
    this.split.addEventListener('click', () => setSplit(false)); // keyboard activation (Enter, Space)
    this.split.addEventListener('keydown', (e) => {
      if ((e.key === ' ' || e.key === 'Enter') && !e.repeat) setSplit(true);
    });
    this.split.addEventListener('contextmenu', (e) => e.preventDefault());
    this.el = h('div', { class: 'touch-controls', id: 'touch-controls', hidden: true }, this.split, this.eat);
    this.ready = false; // a fresh cell has nothing inside
  }

  set visible(v: boolean) {
    this.el.hidden = !v;
  }

  /** Whether there is something inside to digest: the button is dimmed when there is not. */
  set ready(v: boolean) {
    if (this.eat.classList.contains('idle') !== v) return;
    this.eat.classList.toggle('idle', !v);
    this.eat.setAttribute('aria-disabled', String(!v));
  }

  /** Whether a split would divide a cell now: the button is dimmed when it would not. */
  set splitReady(v: boolean) {
    if (this.split.classList.contains('idle') !== v) return;
    this.split.classList.toggle('idle', !v);
    this.split.setAttribute('aria-disabled', String(!v));
  }

  get visible(): boolean {
    return !this.el.hidden;
  }
}
