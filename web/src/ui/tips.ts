// The HUD's line of advice in a game round: one short tip that matches what is on screen now
// (the green arrow's tip only while the renderer draws an arrow, and only for a while), with the
// words of the device (Q or EAT). Once the player has scored and nothing is going on, no tip.
// Pure (no DOM), tested in tips.test.ts.

/** What the advice depends on this frame. */
export interface TipContext {
  /** A touch screen is in use: EAT, not Q. */
  touch: boolean;
  /** The player has crawled this round. */
  moved: boolean;
  consuming: boolean;
  swallowing: boolean;
  agarInside: number;
  rigidInside: number;
  /** Bacteria inside (they score nothing: Chase's prey). */
  bacteriaInside: number;
  /** What there is to swallow: agar, or bacteria in a dish without agar (Chase). */
  food: 'agar' | 'bacteria';
  /** Q or the EAT button held. */
  eatHeld: boolean;
  /** Green arrows the renderer drew in the last frame. */
  arrowsOnScreen: number;
  /** The player has digested something this round. */
  scored: boolean;
}

/** How long the green arrow's tip shows in a round, seconds: after that the arrows speak for
 * themselves. */
export const ARROW_TIP_SECONDS = 8;

export class TipAdvisor {
  private arrowSeconds = 0;

  /** A new round. */
  reset(): void {
    this.arrowSeconds = 0;
  }

  /** The tip for `c`; `dt`: seconds since the last call (counts the arrow tip's time). */
  tip(c: TipContext, dt: number): string {
    const key = c.touch ? 'EAT' : 'Q';
    const scoring = c.agarInside + c.rigidInside;
    const inside = scoring + c.bacteriaInside;
    if (c.consuming && inside > 0) return `Digesting… keep holding ${key}`;
    if (c.swallowing) return 'Swallowing the cell…';
    if (inside > 0) {
      const what = [
        c.agarInside > 0 ? `${c.agarInside} agar` : '',
        c.rigidInside > 0 ? `${c.rigidInside} cell` : '',
        c.bacteriaInside > 0 ? `${c.bacteriaInside} ${c.bacteriaInside === 1 ? 'bacterium' : 'bacteria'}` : '',
      ]
        .filter(Boolean)
        .join(' + ');
      return `${what} inside: hold ${key} to digest${scoring > 0 ? ' for points' : ''}`;
    }
    const first = c.food === 'bacteria' ? 'catch a bacterium (a small rod)' : 'swallow a dark dot (agar)';
    if (c.eatHeld) return `Nothing inside to digest: ${first} first, then hold ${key}`;
    if (!c.moved)
      return c.touch ? 'Touch and hold where your cell should crawl' : 'Hold the mouse button where your cell should crawl, or steer with the arrow keys';
    if (c.arrowsOnScreen > 0 && this.arrowSeconds < ARROW_TIP_SECONDS) {
      this.arrowSeconds += Math.max(0, dt);
      return 'Green arrow: small enough to swallow. Push into it';
    }
    if (c.scored) return '';
    return c.food === 'bacteria' ? 'Push into the bacteria (the small rods) to catch them' : 'Push into the dark dots (agar) to swallow them';
  }
}
