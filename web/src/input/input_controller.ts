// Collects DOM input into plain state the frame loop reads once per frame: the held pointer's
// screen position (converted to world units every frame, since the camera moves under a still
// cursor), held buttons and a pending zoom factor.
import { buttonBits, type HeldControls } from './buttons';
import { keyAction, KEY_ZOOM_RATE, KEY_ZOOM_STEP, wheelZoomFactor } from './key_map';

export class InputController implements HeldControls {
  move = false;
  consume = false;
  /** Pointer position in CSS pixels relative to the canvas. */
  screenX = 0;
  screenY = 0;
  private heldPointer: number | null = null;
  private zoomIn = false;
  private zoomOut = false;
  private pendingZoom = 1;
  private readonly detach: () => void;

  constructor(private readonly target: HTMLElement) {
    const listeners: [EventTarget, string, EventListener, AddEventListenerOptions?][] = [
      [target, 'pointerdown', (e) => this.onPointerDown(e as PointerEvent)],
      [target, 'pointermove', (e) => this.onPointerMove(e as PointerEvent)],
      [target, 'pointerup', (e) => this.onPointerUp(e as PointerEvent)],
      [target, 'pointercancel', (e) => this.onPointerUp(e as PointerEvent)],
      [target, 'wheel', (e) => this.onWheel(e as WheelEvent), { passive: false }],
      [target, 'contextmenu', (e) => e.preventDefault()],
      [window, 'keydown', (e) => this.onKey(e as KeyboardEvent, true)],
      [window, 'keyup', (e) => this.onKey(e as KeyboardEvent, false)],
      [window, 'blur', () => this.releaseAll()],
    ];
    for (const [t, type, fn, opts] of listeners) t.addEventListener(type, fn, opts);
    this.detach = () => {
      for (const [t, type, fn] of listeners) t.removeEventListener(type, fn);
    };
  }

  get buttons(): number {
    return buttonBits(this);
  }

  /** The zoom factor to apply this frame: taps and wheel since the last call plus held keys. */
  takeZoom(dt: number): number {
    let f = this.pendingZoom;
    this.pendingZoom = 1;
    if (this.zoomIn !== this.zoomOut) f *= Math.pow(KEY_ZOOM_RATE, this.zoomIn ? dt : -dt);
    return f;
  }

  dispose(): void {
    this.detach();
  }

  private setPosition(e: PointerEvent): void {
    const r = this.target.getBoundingClientRect();
    this.screenX = e.clientX - r.left;
    this.screenY = e.clientY - r.top;
  }

  private onPointerDown(e: PointerEvent): void {
    // Left mouse button, or the primary contact of touch and pen (both report button 0).
    if (e.button !== 0 || this.heldPointer !== null) return;
    this.heldPointer = e.pointerId;
    this.move = true;
    this.setPosition(e);
    this.target.setPointerCapture?.(e.pointerId);
    e.preventDefault();
  }

  private onPointerMove(e: PointerEvent): void {
    if (this.heldPointer === null || e.pointerId === this.heldPointer) this.setPosition(e);
  }

  private onPointerUp(e: PointerEvent): void {
    if (e.pointerId !== this.heldPointer) return;
    this.heldPointer = null;
    this.move = false;
  }

  private onWheel(e: WheelEvent): void {
    e.preventDefault();
    this.pendingZoom *= wheelZoomFactor(e.deltaY, e.deltaMode);
  }

  private onKey(e: KeyboardEvent, down: boolean): void {
    const action = keyAction(e.code);
    if (!action || e.ctrlKey || e.metaKey || e.altKey) return;
    e.preventDefault();
    if (action === 'consume') this.consume = down;
    else {
      if (down && !e.repeat) this.pendingZoom *= action === 'zoomIn' ? KEY_ZOOM_STEP : 1 / KEY_ZOOM_STEP;
      if (action === 'zoomIn') this.zoomIn = down;
      else this.zoomOut = down;
    }
  }

  private releaseAll(): void {
    this.heldPointer = null;
    this.move = this.consume = this.zoomIn = this.zoomOut = false;
  }
}
