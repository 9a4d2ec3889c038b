import { describe, expect, it } from 'vitest';
import { ARROW_TIP_SECONDS, TipAdvisor, type TipContext } from './tips';

const base: TipContext = {
  touch: false,
  moved: true,
  consuming: false,
  swallowing: false,
  agarInside: 0,
  rigidInside: 0,
  bacteriaInside: 0,
  food: 'agar',
  eatHeld: false,
  arrowsOnScreen: 0,
  scored: false,
};

describe('TipAdvisor', () => {
  it('mentions the green arrow only while one is drawn', () => {
    const t = new TipAdvisor();
    expect(t.tip({ ...base, arrowsOnScreen: 0 }, 0.1)).not.toMatch(/Green arrow/);
    expect(t.tip({ ...base, arrowsOnScreen: 2 }, 0.1)).toMatch(/Green arrow/);
    expect(t.tip({ ...base, arrowsOnScreen: 0 }, 0.1)).toBe('Push into the dark dots (agar) to swallow them');
  });

  it('stops repeating the green arrow tip after a few seconds of it in a round', () => {
    const t = new TipAdvisor();
    let shown = 0;
    for (let i = 0; i < 200; i++) if (/Green arrow/.test(t.tip({ ...base, arrowsOnScreen: 1 }, 0.1))) shown++;
    expect(shown * 0.1).toBeGreaterThanOrEqual(ARROW_TIP_SECONDS - 1e-9);
    expect(shown * 0.1).toBeLessThan(ARROW_TIP_SECONDS + 0.2);
    t.reset();
    expect(t.tip({ ...base, arrowsOnScreen: 1 }, 0.1)).toMatch(/Green arrow/);
  });

  it('answers a held Q (or EAT) with nothing inside', () => {
    const t = new TipAdvisor();
    expect(t.tip({ ...base, eatHeld: true }, 0.1)).toMatch(/^Nothing inside to digest.*hold Q$/);
    expect(t.tip({ ...base, eatHeld: true, touch: true }, 0.1)).toMatch(/hold EAT$/);
    expect(t.tip({ ...base, eatHeld: true, agarInside: 1, consuming: true }, 0.1)).toBe('Digesting… keep holding Q');
  });

  it('says what is inside and which key digests it, in the words of the device', () => {
    const t = new TipAdvisor();
    expect(t.tip({ ...base, agarInside: 2, rigidInside: 1 }, 0.1)).toBe('2 agar + 1 cell inside: hold Q to digest for points');
    expect(t.tip({ ...base, agarInside: 1, touch: true }, 0.1)).toBe('1 agar inside: hold EAT to digest for points');
  });

  it('in a dish of bacteria and no agar (Chase) it names the bacteria, and counts those inside, which score nothing', () => {
    const t = new TipAdvisor();
    const chase: TipContext = { ...base, food: 'bacteria' };
    expect(t.tip(chase, 0.1)).toBe('Push into the bacteria (the small rods) to catch them');
    expect(t.tip({ ...chase, eatHeld: true }, 0.1)).toBe('Nothing inside to digest: catch a bacterium (a small rod) first, then hold Q');
    expect(t.tip({ ...chase, bacteriaInside: 1, eatHeld: true }, 0.1)).toBe('1 bacterium inside: hold Q to digest');
    expect(t.tip({ ...chase, bacteriaInside: 2, agarInside: 1 }, 0.1)).toBe('1 agar + 2 bacteria inside: hold Q to digest for points');
    expect(t.tip({ ...chase, bacteriaInside: 1, consuming: true }, 0.1)).toBe('Digesting… keep holding Q');
  });

  it('teaches crawling first, and falls silent once the player has scored', () => {
    const t = new TipAdvisor();
    expect(t.tip({ ...base, moved: false }, 0.1)).toMatch(/arrow keys/);
    expect(t.tip({ ...base, moved: false, touch: true }, 0.1)).toBe('Touch and hold where your cell should crawl');
    expect(t.tip({ ...base, scored: true }, 0.1)).toBe('');
  });
});
