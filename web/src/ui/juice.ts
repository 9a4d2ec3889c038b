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
/** Darkest the vignette gets at the view's edges at the end, 0 … 1: the middle always stays clear.
 * Like a field diaphragm closing: the rim darkens, the specimen in the middle is untouched. */
export const VIGNETTE_MAX = 0.62;
/** How tight the vignette is as soon as the last ten seconds start, so they are felt at once (the
 * ease-in alone stayed under 0.1 for the first four seconds, too faint to notice). */
export const VIGNETTE_ONSET = 0.3;
/** Seconds a beat lasts: each whole second of the last ten, with the tick, the vignette and the
 * clock throb once and settle. */
export const BEAT_SECONDS = 0.35;
/** Milliseconds of the vibration on swallowing: a tap, not a buzz. */
export const SWALLOW_VIBRATION_MS = 25;

/** Whether visual feedback is shown at all: the effects setting on and no reduced motion. */
export function juiceOn(s: JuiceSettings): boolean {
  return s.effects && !s.reducedMotion;
}

/** How tight the vignette is `timeLeft` seconds before the end of a round, 0 (none) … 1. It
 * starts at VIGNETTE_ONSET and grows over the last VIGNETTE_SECONDS with an ease-in, so the final
 * seconds press hardest. */
export function vignetteAmount(timeLeft: number, s: JuiceSettings): number {
  if (!juiceOn(s) || !(timeLeft < VIGNETTE_SECONDS)) return 0;
  const p = 1 - Math.max(0, timeLeft) / VIGNETTE_SECONDS;
  return VIGNETTE_ONSET + (1 - VIGNETTE_ONSET) * p * p;
}

/** The beat of the last seconds, 0 … 1: 1 as the clock passes each whole second of the last ten
 * (when the tick sounds, audio/sound_cues.ts), falling to 0 over BEAT_SECONDS. None before the
 * last ten seconds or at the end (the vignette holds still under the results). Simulated time, so
 * a paused round holds its beat. */
export function lastSecondsBeat(timeLeft: number, s: JuiceSettings): number {
  if (!juiceOn(s) || !(timeLeft < VIGNETTE_SECONDS) || !(timeLeft > 0)) return 0;
  const since = Math.ceil(timeLeft) - timeLeft; // seconds since the clock passed a whole second
  const f = Math.max(0, 1 - since / BEAT_SECONDS);
  return f * f;
}

/** The vibration pattern for a swallow, or 0 for none (the setting off or no Vibration API).
 * Vibration is not motion on screen: reduced motion does not turn it off, its own setting does. */
export function swallowVibration(s: JuiceSettings, canVibrate: boolean): number {
  return s.vibrate && canVibrate ? SWALLOW_VIBRATION_MS : 0;
}
