// The rules of the game's small physical feedback ("juice", docs/game.md): the score pulsing on a
// gain, a vignette tightening in the last seconds of a round, and an optional vibration on
// swallowing. Pure, tested in juice.test.ts; the HUD and the session apply it. None of it may hide
// the microscope picture: the vignette only darkens the edges a little, and the pulse and the
// vignette are off with reduced motion or with the effects setting off.

/** The settings the feedback depends on (web/src/app/settings.ts). */
export interface JuiceSettings {
  effects: boolean;
  reducedMotion: boolean;
  /** Vibrate on swallowing (touch devices); off by default. */
  vibrate: boolean;
}

/** Seconds before the end at which the vignette starts to tighten (the clock turns red too). */
export const VIGNETTE_SECONDS = 10;
/** Darkest the vignette gets at the edges at the end, 0 … 1: the middle always stays clear. */
export const VIGNETTE_MAX = 0.45;
/** Milliseconds of the vibration on swallowing: a tap, not a buzz. */
export const SWALLOW_VIBRATION_MS = 25;

/** Whether visual feedback is shown at all: the effects setting on and no reduced motion. */
export function juiceOn(s: JuiceSettings): boolean {
  return s.effects && !s.reducedMotion;
}

/** How tight the vignette is `timeLeft` seconds before the end of a round, 0 (none) … 1. It
 * grows over the last VIGNETTE_SECONDS with an ease-in, so the final seconds press hardest. */
export function vignetteAmount(timeLeft: number, s: JuiceSettings): number {
  if (!juiceOn(s) || !(timeLeft < VIGNETTE_SECONDS)) return 0;
  const p = 1 - Math.max(0, timeLeft) / VIGNETTE_SECONDS;
  return p * p;
}

/** The vibration pattern for a swallow, or 0 for none (the setting off or no Vibration API).
 * Vibration is not motion on screen: reduced motion does not turn it off, its own setting does. */
export function swallowVibration(s: JuiceSettings, canVibrate: boolean): number {
  return s.vibrate && canVibrate ? SWALLOW_VIBRATION_MS : 0;
}
