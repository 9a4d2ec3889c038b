// The look of one cytoplasm particle, chosen by the renderer from the physical facts the core
// writes (docs/state-buffer.md, particles): its id (fixed for its life) and the growth generation
// it came from. Initial cytoplasm (generation 0) is mostly pale grey-beige hyaloplasm with darker
// refractive granules (thesis 4.1.1); grown cytoplasm is drawn in another, greener tint so the
// player sees how much the cell grew (thesis B.2).
import { hash01 } from './rng';

/** Share of initial particles drawn as dark refractive granules. */
const DARK_SHARE = 0.14;

/** Tint as RGBA bytes in memory order (`tint & 0xff` is red), alpha 255. */
export function particleTint(id: number, generation: number): number {
  const u = hash01(id * 7 + 11),
    v = hash01(id * 13 + 5);
  let r: number, g: number, b: number;
  if (generation > 0) {
    const l = Math.floor(176 + 30 * u);
    r = l - 14;
    g = l + 6;
    b = l - 34;
  } else if (u < DARK_SHARE) {
    const l = Math.floor(88 + 40 * v);
    r = l;
    g = l - 4;
    b = l - 12;
  } else {
    const l = Math.floor(178 + 44 * v),
      warm = Math.floor(10 * hash01(id * 17 + 3));
    r = l;
    g = l - (warm >> 1);
    b = l - warm;
  }
  return (r | (g << 8) | (b << 16) | (255 << 24)) >>> 0;
}

/** Drawn radius per physical radius: mostly small, a few large (0.6 to 1.6), fixed for life. */
export function particleSizeFactor(id: number): number {
  const u = hash01(id * 3 + 2);
  return 0.6 + u * u;
}
