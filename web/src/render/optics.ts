// The microscope's contrast methods (issue 18, docs/optics.md): bright field, the look the
// renderer always had, and three that image the specimen's optical path length (OPL) instead of
// its absorption: phase contrast, dark field and differential interference contrast. Pure names
// and rules (no Pixi), shared by the URL, the settings, the key, the embed API and the renderer;
// tested in optics.test.ts.

export const OPTICS_MODES = ['brightfield', 'phase', 'darkfield', 'dic'] as const;
export type Optics = (typeof OPTICS_MODES)[number];

export const DEFAULT_OPTICS: Optics = 'brightfield';

/** Names shown to people (settings, the key's notice, docs). */
export const OPTICS_LABELS: Readonly<Record<Optics, string>> = {
  brightfield: 'Bright field',
  phase: 'Phase contrast',
  darkfield: 'Dark field',
  dic: 'DIC (differential interference contrast)',
};

export function isOptics(v: unknown): v is Optics {
  return typeof v === 'string' && (OPTICS_MODES as readonly string[]).includes(v);
}

/** The mode after `mode` in the cycle the key steps through (bright field → phase → dark field →
 * DIC → bright field). */
export function nextOptics(mode: Optics): Optics {
  return OPTICS_MODES[(OPTICS_MODES.indexOf(mode) + 1) % OPTICS_MODES.length]!;
}

/** Why `text` is not a mode, for an error message naming the value and the choices. */
export function opticsChoices(): string {
  return OPTICS_MODES.join(', ');
}
