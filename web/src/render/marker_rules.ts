// The rules of the on-world markers (markers.ts draws them): screen-space placement, the score
// popup's rise and fade, and the point-in-outline test for ownership. Pure, tested in
// markers.test.ts.

import { smooth } from './smooth';

export interface Hints {
  /** Green arrows over rigid cells absorbable now. */
  absorbableArrows: boolean;
  /** Chevrons over objects the player has absorbed, with the key label. */
  consumeMarker: boolean;
  /** The key label shown with the consumption marker, e.g. "hold Q". */
  consumeKeyLabel: string;
  /** Issue 17: red arrows over cells that can eat the player (Agar.io's colour rule), green ones
   * over rivals the player can eat, and a warning over a cell engulfing the player. */
  dangerMarkers: boolean;
}

export const DEFAULT_HINTS: Hints = { absorbableArrows: false, consumeMarker: false, consumeKeyLabel: 'hold Q', dangerMarkers: false };

/** The warning written over a cell that is engulfing the player. */
export const ENGULFING_WARNING = 'Engulfing you!';

/** Screen sizes, CSS pixels. */
export const ARROW_PX = { w: 30, h: 34, gap: 8, bob: 4 } as const;
export const CHEVRON_PX = { w: 28, h: 24, gap: 6 } as const;
export const SCORE_SECONDS = 2;
export const SCORE_RISE_PX = 42;

/** Where the arrow over a cell goes: its tip `gap` px above the cell's top on screen, bobbing. */
export function arrowPlacement(centreX: number, topY: number, time: number, reducedMotion: boolean): { x: number; y: number } {
  const bob = reducedMotion ? 0 : ARROW_PX.bob * (0.5 + 0.5 * Math.sin(time * Math.PI * 1.6));
  return { x: centreX, y: topY - ARROW_PX.gap - bob };
}

/** A score popup at `progress` (0 … 1 of SCORE_SECONDS): how far it has risen (px) and its opacity. */
export function scorePopup(progress: number, reducedMotion: boolean): { rise: number; alpha: number } {
  const p = Math.min(1, Math.max(0, progress));
  const rise = reducedMotion ? 0 : SCORE_RISE_PX * (1 - (1 - p) ** 2);
  const alpha = Math.min(1, p * 10) * (1 - smooth(0.55, 1, p));
  return { rise, alpha };
}

/** Where the key label goes: centred over the highest chevron (smallest y), above its top. */
export function labelPlacement(chevrons: readonly { x: number; y: number }[], count = chevrons.length): { x: number; y: number } | null {
  let best: { x: number; y: number } | null = null;
  for (let i = 0; i < count; i++) {
    const c = chevrons[i]!;
    if (!best || c.y < best.y) best = c;
  }
  return best ? { x: best.x, y: best.y - CHEVRON_PX.h - 4 } : null;
}

/** The y (bottom edge, px) of a score popup `w` × `h` px centred at x whose bottom would be at y,
 * moved up so it clears the key label (a `label.w` × `label.h` box, bottom centre at label.x,
 * label.y) when the two would overlap. */
export function clearOfLabel(x: number, y: number, w: number, h: number, label: { x: number; y: number; w: number; h: number } | null): number {
  if (!label) return y;
  const gap = 4;
  const apart = Math.abs(x - label.x) >= (w + label.w) / 2 || y <= label.y - label.h - gap || y - h >= label.y + gap;
  return apart ? y : label.y - label.h - gap;
}
