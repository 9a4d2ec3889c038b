// Keyboard bindings, by physical key (KeyboardEvent.code) so they hold on any layout.

export type KeyAction = 'zoomIn' | 'zoomOut' | 'consume';

const BINDINGS: Readonly<Record<string, KeyAction>> = {
  KeyA: 'zoomOut',
  KeyD: 'zoomIn',
  KeyQ: 'consume',
};

export function keyAction(code: string): KeyAction | null {
  return BINDINGS[code] ?? null;
}

/** Zoom applied at once on a key press, so a quick tap always changes the view. */
export const KEY_ZOOM_STEP = 1.15;
/** Zoom per second while a zoom key stays down. */
export const KEY_ZOOM_RATE = 2.2;
/** Zoom per wheel pixel (deltaY > 0, scrolling down, zooms out). */
export const WHEEL_ZOOM_PER_PIXEL = 0.0015;

export function wheelZoomFactor(deltaY: number, deltaMode: number): number {
  // deltaMode 1 = lines, 2 = pages; turn both into rough pixels.
  const pixels = deltaMode === 1 ? deltaY * 16 : deltaMode === 2 ? deltaY * 400 : deltaY;
  return Math.exp(-Math.max(-500, Math.min(500, pixels)) * WHEEL_ZOOM_PER_PIXEL);
}
