// Keyboard bindings, by physical key (KeyboardEvent.code) so they hold on any layout.

/** Held controls of the cell and the camera. */
export type KeyAction = 'zoomIn' | 'zoomOut' | 'consume' | 'split' | 'up' | 'down' | 'left' | 'right';
/** One-shot commands of the page (pause menu, overlays). */
export type KeyCommand = 'pause' | 'fps' | 'help' | 'mute' | 'optics' | 'chemistry';

// Arrows and WASD steer, as players expect; zoom is on + and - (and the wheel, pinch).
const BINDINGS: Readonly<Record<string, KeyAction>> = {
  ArrowUp: 'up',
  KeyW: 'up',
  ArrowDown: 'down',
  KeyS: 'down',
  ArrowLeft: 'left',
  KeyA: 'left',
  ArrowRight: 'right',
  KeyD: 'right',
  Minus: 'zoomOut',
  NumpadSubtract: 'zoomOut',
  Equal: 'zoomIn',
  NumpadAdd: 'zoomIn',
  KeyQ: 'consume',
  Space: 'split',
};

const COMMANDS: Readonly<Record<string, KeyCommand>> = {
  Escape: 'pause',
  KeyP: 'pause',
  KeyF: 'fps',
  KeyH: 'help',
  KeyM: 'mute',
  KeyO: 'optics',
  KeyC: 'chemistry',
};

export function keyAction(code: string): KeyAction | null {
  return BINDINGS[code] ?? null;
}

export function keyCommand(code: string): KeyCommand | null {
  return COMMANDS[code] ?? null;
}

/** The keys as the help panel lists them (one source for the panel and the docs). */
export const KEY_HELP: readonly { keys: string[]; action: string }[] = [
  { keys: ['Hold left mouse', 'Touch and hold'], action: 'Crawl toward the pointer (same speed however far it is)' },
  { keys: ['Arrow keys', 'WASD'], action: 'Crawl up, left, down, right; two keys crawl diagonally' },
  { keys: ['Q', 'EAT button'], action: 'Hold to consume what is inside the cell (the cell slows while it eats)' },
  {
    keys: ['Space', 'SPLIT button'],
    action: 'Divide: a big enough cell splits in two across the pointer direction; sisters fuse again when they touch after 20 s',
  },
  { keys: ['-', 'Wheel down', 'Pinch in'], action: 'Zoom out' },
  { keys: ['+', 'Wheel up', 'Pinch out'], action: 'Zoom in' },
  { keys: ['Esc', 'P'], action: 'Pause and resume' },
  { keys: ['F'], action: 'Show or hide the FPS and physics-time overlay' },
  { keys: ['C'], action: 'Show or hide the chemistry overlay (the attractant bacteria release)' },
  { keys: ['H'], action: 'Show this help' },
  { keys: ['M', 'Speaker button'], action: 'Mute or unmute the sound' },
  { keys: ['O'], action: 'Next imaging mode: bright field, phase contrast, dark field, DIC' },
  { keys: ['Tab', 'Enter'], action: 'Move between and press buttons in menus' },
];

/** Zoom applied at once on a key press, so a quick tap always changes the view. */
export const KEY_ZOOM_STEP = 1.15;
/** Zoom per second while a zoom key stays down. */
export const KEY_ZOOM_RATE = 2.2;
/** Zoom per wheel pixel (deltaY > 0, scrolling down, zooms out). */
const WHEEL_ZOOM_PER_PIXEL = 0.0015;

export function wheelZoomFactor(deltaY: number, deltaMode: number): number {
  // deltaMode 1 = lines, 2 = pages; turn both into rough pixels.
  const pixels = deltaMode === 1 ? deltaY * 16 : deltaMode === 2 ? deltaY * 400 : deltaY;
  return Math.exp(-Math.max(-500, Math.min(500, pixels)) * WHEEL_ZOOM_PER_PIXEL);
}

/** Zoom factor of a pinch whose fingers moved from `before` to `after` apart (CSS px); bounded
 * per event so a glitching touch screen cannot throw the view. */
export function pinchZoomFactor(before: number, after: number): number {
  if (!(before > 8) || !(after > 8)) return 1;
  return Math.max(0.5, Math.min(2, after / before));
}
