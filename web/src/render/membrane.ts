// The amoeba membrane's cross-section, drawn once into the atlas as a profile texture and laid
// across the outline as a band (amoeba_layer.ts): a soft halo outside, the dark membrane line on
// the outline, a refractive bright line just inside, then the body's own transmission, so the
// band's inner edge meets the fill polygon without a seam. Pure, tested in colour.test.ts.

import { smooth } from './smooth';

const bell = (x: number, c: number, w: number): number => Math.exp(-(((x - c) / w) ** 2));

/** The membrane band's cross-section, in link radii from the outline (positive outside):
 * the band spans [-BAND_INSIDE, BAND_OUTSIDE]; its inner edge meets the fill polygon. */
export const BAND_OUTSIDE = 1.3;
export const BAND_INSIDE = 0.8;
/** The amoeba body's transmission (the fill under the cytoplasm). */
export const BODY_FILL: readonly [number, number, number] = [0.914, 0.906, 0.886];

/** The membrane band's transmission across it (u = 0 outside … 1 inside), opaque RGB. */
export function membraneProfile(u: number): [number, number, number] {
  const d = BAND_OUTSIDE - u * (BAND_OUTSIDE + BAND_INSIDE); // link radii, positive outside
  const halo = 1 - 0.24 * 0.22 * (1 - smooth(0.45, 0.75, Math.abs(d))) - 0.24 * 0.25 * (1 - smooth(0.25, 0.45, Math.abs(d)));
  const line = 0.56 * (1 - smooth(0.06, 0.13, Math.abs(d)));
  const dark = [0.43, 0.41, 0.38];
  const inside = smooth(-0.02, -0.1, d); // 1 inside the outline
  const bright = bell(d, -0.45, 0.12); // the refractive bright line, just inside
  return [0, 1, 2].map((c) => {
    let t = halo * (1 - line + line * dark[c]!);
    t *= 1 - inside * (1 - BODY_FILL[c]!) * (1 - bright);
    return t;
  }) as [number, number, number];
}
