// Collects DOM input into plain state the frame loop reads once per frame: the held pointer's
// screen position (converted to world units every frame, since the camera moves under a still
// cursor), the held direction keys (a goal ahead of the cell, key_steer.ts), held buttons and a
// pending zoom factor. Mouse, touch and pen all go through pointer
// events: one held pointer crawls, two touching fingers pinch to zoom (and stop the crawl until
// every finger is lifted). One-shot keys (pause, overlays) are passed to `onCommand`.
import { buttonBits, type HeldControls } from './buttons';
import { keyAction, keyCommand, KEY_ZOOM_RATE, KEY_ZOOM_STEP, pinchZoomFactor, wheelZoomFactor, type KeyCommand } from './key_map';
import { steerDirection, type SteerKeys } from './key_steer';

export class InputController implements HeldControls {
  /** A pointer held on the view, or direction keys held. */
  get move(): boolean {
    return this.pointerHeld || this.steer !== null;
  }
  /** The held direction keys' direction (world y up), or null; a held pointer wins over it. */
  get steer(): { x: number; y: number } | null {
    return steerDirection(this.steerKeys);
  }
  /** Whether the goal comes from the pointer (else from the keys, when `steer` is set). */
  get pointerHeld(): boolean {
    return this.heldPointer !== null;
  }
  /** Q held or the on-screen consume button held. */
  get consume(): boolean {
    return this.consumeKey || this.consumeButton;
  }
  /** Space or the SPLIT button held, or pressed since the last step read the buttons (a tap
   * shorter than a frame still divides). */
  get split(): boolean {
    return this.splitKey || this.splitButton || this.splitTap;
  }
  /** Pointer position in CSS pixels relative to the canvas. */
  screenX = 0;
  screenY = 0;
  /** The kind of the last pointer that touched the view ("mouse", "touch", "pen"). */
  lastPointerType = 'mouse';
  /** Called on one-shot keys (Esc/P, F, H), not on repeats. */
  onCommand: ((command: KeyCommand) => void) | null = null;
  /** Called on a split press (Space, SPLIT, split()), not on repeats. */
  onSplitPress: (() => void) | null = null;
  /** Called whenever a touch or pen first touches the view (to show touch controls). */
  onTouchSeen: (() => void) | null = null;
  /** Whether a held pointer steers the cell; off while a lab tool takes the pointer (keys still
   * steer, pinch and wheel still zoom). */
  pointerSteers = true;
  private consumeKey = false;
  private consumeButton = false;
  private splitKey = false;
  private splitButton = false;
  private splitTap = false;
  private heldPointer: number | null = null;
  private readonly steerKeys: SteerKeys = { up: false, down: false, left: false, right: false };
  private readonly touches = new Map<number, { x: number; y: number }>();
  private pinchDistance = 0;
  /** After a pinch the crawl stays off until every finger has been lifted. */
  private pinched = false;
  private zoomIn = false;
  private zoomOut = false;
  private pendingZoom = 1;
  private readonly detach: () => void;

  /** `keyTarget`: where keys are read (the window on the standalone page, the instance's
   * focusable box when embedded, so two instances do not both hear one key). */
  constructor(
    private readonly target: HTMLElement,
    keyTarget: EventTarget = window,
  ) {
    const listeners: [EventTarget, string, EventListener, AddEventListenerOptions?][] = [
      [target, 'pointerdown', (e) => this.onPointerDown(e as PointerEvent)],
      [target, 'pointermove', (e) => this.onPointerMove(e as PointerEvent)],
      [target, 'pointerup', (e) => this.onPointerUp(e as PointerEvent)],
      [target, 'pointercancel', (e) => this.onPointerUp(e as PointerEvent)],
      [target, 'wheel', (e) => this.onWheel(e as WheelEvent), { passive: false }],
      [target, 'contextmenu', (e) => e.preventDefault()],
      [keyTarget, 'keydown', (e) => this.onKey(e as KeyboardEvent, true)],
      [keyTarget, 'keyup', (e) => this.onKey(e as KeyboardEvent, false)],
      [window, 'blur', () => this.releaseAll()],
    ];
    for (const [t, type, fn, opts] of listeners) t.addEventListener(type, fn, opts);
    this.detach = () => {
      for (const [t, type, fn] of listeners) t.removeEventListener(type, fn);
    };
  }

  /** The bits for one step (read once per step: it takes a pending split tap). */
  get buttons(): number {
    const bits = buttonBits(this);
    this.splitTap = false;
    return bits;
  }

  /** The on-screen SPLIT button (touch) or the embedding API's split(): held or released. */
  setSplitButton(held: boolean): void {
    if (held && !this.splitButton) {
      this.splitTap = true;
      this.onSplitPress?.();
    }
    this.splitButton = held;
  }

  /** The on-screen consume button (touch) is held or released. */
  setConsumeButton(held: boolean): void {
    this.consumeButton = held;
  }

  /** The zoom factor to apply this frame: taps, wheel and pinch since the last call plus held keys. */
  takeZoom(dt: number): number {
    let f = this.pendingZoom;
    this.pendingZoom = 1;
    if (this.zoomIn !== this.zoomOut) f *= Math.pow(KEY_ZOOM_RATE, this.zoomIn ? dt : -dt);
    return f;
  }

  /** Lets go of everything (menus opening, window blur). */
  releaseAll(): void {
    this.heldPointer = null;
    this.touches.clear();
    this.pinched = false;
    this.consumeKey = this.consumeButton = this.zoomIn = this.zoomOut = false;
    this.splitKey = this.splitButton = this.splitTap = false;
    const k = this.steerKeys;
    k.up = k.down = k.left = k.right = false;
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
    this.lastPointerType = e.pointerType || 'mouse';
    if (e.pointerType === 'touch' || e.pointerType === 'pen') this.onTouchSeen?.();
    if (e.pointerType === 'touch') {
      this.touches.set(e.pointerId, { x: e.clientX, y: e.clientY });
      this.target.setPointerCapture?.(e.pointerId);
      e.preventDefault();
      if (this.touches.size >= 2) {
        // Second finger: a pinch, not a crawl.
        this.heldPointer = null;
        this.pinched = true;
        this.pinchDistance = this.touchSpread();
        return;
      }
      if (this.pinched) return;
    }
    // Left mouse button, or the primary contact of touch and pen (both report button 0).
    if (e.button !== 0 || this.heldPointer !== null || !this.pointerSteers) return;
    this.heldPointer = e.pointerId;
    this.setPosition(e);
    this.target.setPointerCapture?.(e.pointerId);
    e.preventDefault();
  }

  private onPointerMove(e: PointerEvent): void {
    const t = this.touches.get(e.pointerId);
    if (t) {
      t.x = e.clientX;
      t.y = e.clientY;
      if (this.touches.size >= 2) {
        const d = this.touchSpread();
        this.pendingZoom *= pinchZoomFactor(this.pinchDistance, d);
        this.pinchDistance = d;
        return;
      }
    }
    if (this.heldPointer === null || e.pointerId === this.heldPointer) this.setPosition(e);
  }

  private onPointerUp(e: PointerEvent): void {
    if (this.touches.delete(e.pointerId)) {
      if (this.touches.size >= 2) this.pinchDistance = this.touchSpread();
      if (this.touches.size === 0) this.pinched = false;
    }
    if (e.pointerId !== this.heldPointer) return;
    this.heldPointer = null;
  }

  /** Distance between the first two touching fingers, CSS px. */
  private touchSpread(): number {
    const [a, b] = [...this.touches.values()];
    return a && b ? Math.hypot(a.x - b.x, a.y - b.y) : 0;
  }

  private onWheel(e: WheelEvent): void {
    e.preventDefault();
    this.pendingZoom *= wheelZoomFactor(e.deltaY, e.deltaMode);
  }

  private onKey(e: KeyboardEvent, down: boolean): void {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const t = e.target as HTMLElement | null;
    const inField = !!t && (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA');
    const command = keyCommand(e.code);
    if (command) {
      if (down && !e.repeat && (!inField || command === 'pause')) {
        e.preventDefault();
        this.onCommand?.(command);
      }
      return;
    }
    const action = keyAction(e.code);
    if (!action || (inField && down)) return;
    e.preventDefault();
    if (action === 'consume') this.consumeKey = down;
    else if (action === 'split') {
      if (down && !e.repeat) {
        this.splitTap = true;
        this.onSplitPress?.();
      }
      this.splitKey = down;
    } else if (action === 'up' || action === 'down' || action === 'left' || action === 'right') this.steerKeys[action] = down;
    else {
      if (down && !e.repeat) this.pendingZoom *= action === 'zoomIn' ? KEY_ZOOM_STEP : 1 / KEY_ZOOM_STEP;
      if (action === 'zoomIn') this.zoomIn = down;
      else this.zoomOut = down;
    }
  }
}
