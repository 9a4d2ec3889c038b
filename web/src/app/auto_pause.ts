// Pausing when the player cannot see the page: a hidden tab or a window that lost focus.
import type { PauseReason } from '../ui/pause_menu';

/** Calls `pause` with the reason when the document is hidden or the window blurs; returns the
 * function that stops listening. */
export function listenForAutoPause(pause: (reason: Extract<PauseReason, 'hidden' | 'blur'>) => void): () => void {
  const hidden = () => {
    if (document.visibilityState === 'hidden') pause('hidden');
  };
  const blur = () => pause('blur');
  document.addEventListener('visibilitychange', hidden);
  window.addEventListener('blur', blur);
  return () => {
    document.removeEventListener('visibilitychange', hidden);
    window.removeEventListener('blur', blur);
  };
}
