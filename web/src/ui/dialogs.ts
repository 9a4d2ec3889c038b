// The modal layer: one dimmed overlay holding a stack of panels (start screen, pause, game over,
// and settings / help opened over them). Only the top panel shows; closing it shows the one
// below. Focus moves into each panel as it opens and returns when it closes, and Tab stays in the
// open panel, so everything is reachable by keyboard.
export interface Panel {
  /** The dialog element (role="dialog"). */
  readonly el: HTMLElement;
  /** True for panels opened over another one (settings, help): Esc closes them. */
  readonly sub: boolean;
  /** Called each time the panel becomes the top one again. */
  onShow?(): void;
}

export class Dialogs {
  private readonly stack: Panel[] = [];
  private readonly focusBefore = new Map<Panel, Element | null>();

  /** `overlay`: the dimmed layer (class "overlay", in the UI's root), which holds the panels. */
  constructor(readonly overlay: HTMLElement) {
    this.overlay.addEventListener('keydown', (e) => this.trapTab(e));
  }

  get top(): Panel | null {
    return this.stack[this.stack.length - 1] ?? null;
  }

  get open(): boolean {
    return this.stack.length > 0;
  }

  isOpen(panel: Panel): boolean {
    return this.stack.includes(panel);
  }

  /** Opens `panel` on top of the stack (or moves it there). */
  push(panel: Panel): void {
    const i = this.stack.indexOf(panel);
    if (i >= 0) this.stack.splice(i, 1);
    else this.focusBefore.set(panel, document.activeElement);
    if (!panel.el.parentElement) this.overlay.appendChild(panel.el);
    this.stack.push(panel);
    this.render();
  }

  /** Replaces the whole stack with `panel` (e.g. pause → game over). */
  replace(panel: Panel | null): void {
    this.stack.length = 0;
    this.focusBefore.clear();
    if (panel) this.push(panel);
    else this.render();
  }

  /** Closes the top panel; returns it. */
  pop(): Panel | null {
    const panel = this.stack.pop() ?? null;
    if (panel) {
      const before = this.focusBefore.get(panel);
      this.focusBefore.delete(panel);
      this.render(false);
      if (before instanceof HTMLElement && before.isConnected && !before.closest('[hidden]')) before.focus();
      else this.focusFirst();
    }
    return panel;
  }

  /** Closes `panel` wherever it is in the stack. */
  close(panel: Panel): void {
    if (this.top === panel) this.pop();
    else {
      const i = this.stack.indexOf(panel);
      if (i >= 0) this.stack.splice(i, 1);
      this.render(false);
    }
  }

  private render(focus = true): void {
    const top = this.top;
    for (const el of Array.from(this.overlay.children) as HTMLElement[]) {
      const shown = !!top && el === top.el;
      // A panel the page painted as it loaded (index.html's start screen) did not fade in then; it
      // does each time it appears after that.
      if (shown && el.hidden) el.classList.remove('panel-at-load');
      el.hidden = !shown;
    }
    this.overlay.hidden = !top;
    this.overlay.parentElement?.classList.toggle('modal-open', !!top);
    if (top) {
      top.onShow?.();
      if (focus) this.focusFirst();
    }
  }

  private focusFirst(): void {
    const top = this.top;
    if (!top) return;
    const target = top.el.querySelector<HTMLElement>('[autofocus], [data-autofocus]') ?? focusables(top.el)[0];
    target?.focus({ preventScroll: true });
  }

  private trapTab(e: KeyboardEvent): void {
    if (e.key !== 'Tab' || !this.top) return;
    const items = focusables(this.top.el);
    if (items.length === 0) return;
    const first = items[0]!,
      last = items[items.length - 1]!;
    if (e.shiftKey && document.activeElement === first) {
      e.preventDefault();
      last.focus();
    } else if (!e.shiftKey && document.activeElement === last) {
      e.preventDefault();
      first.focus();
    }
  }
}

function focusables(el: HTMLElement): HTMLElement[] {
  return Array.from(el.querySelectorAll<HTMLElement>('button, select, input, a[href], [tabindex]:not([tabindex="-1"])')).filter(
    (x) => !x.hasAttribute('disabled') && !x.closest('[hidden]'),
  );
}
