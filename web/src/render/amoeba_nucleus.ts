// The amoeboid cell's segmented nucleus (visual only, amoeba_layer.ts): lobes of the atlas' lobe
// image on an arc behind the cell's centre, joined by thin strands, slowly writhing.
import type { Texture } from './pixi';
import type { ParticleBatch } from './particle_batch';
import { packColor } from './colour';

const NUCLEUS_LOBES = 4;
/** Lobes differ in size, as in a real segmented nucleus. */
const LOBE_SIZES = [0.85, 1.1, 1, 0.75];
/** Nucleus lobe tint: a slightly cool grey, darker than the cytoplasm. */
const NUCLEUS_TINT = 0xd4ced2; // bytes r, g, b = 0xd2, 0xce, 0xd4

/** A cell's nucleus centre, eased so it lags behind the body like a real nucleus. */
export interface NucleusCentre {
  nx: number;
  ny: number;
}

export class SegmentedNucleus {
  /** Scratch: the lobes' centres of the nucleus being drawn. */
  private readonly lobeXY = new Float32Array(NUCLEUS_LOBES * 2);

  /** Draws the nucleus of a cell centred at (cx, cy) heading (dx, dy), of `radius`, into `batch`
   * (`tex`: the lobe image); eases `centre` after the body. */
  draw(
    centre: NucleusCentre,
    batch: ParticleBatch,
    tex: Texture,
    cx: number,
    cy: number,
    dx: number,
    dy: number,
    radius: number,
    time: number,
    dt: number,
  ): void {
    const k = 1 - Math.exp(-dt * 1.5);
    centre.nx += (cx - dx * radius * 0.18 - centre.nx) * k;
    centre.ny += (cy - dy * radius * 0.18 - centre.ny) * k;
    const px = -dy,
      py = dx; // across the heading
    const span = radius * 0.62,
      lobeR = radius * 0.15;
    const pos = this.lobeXY;
    const texPx = tex.frame.width;
    for (let i = 0; i < NUCLEUS_LOBES; i++) {
      const t = i / (NUCLEUS_LOBES - 1) - 0.5; // -0.5..0.5 across
      // A C-shaped arc opening toward the front, writhing slowly.
      const bend = -(t * t) * radius * 0.9 + Math.sin(time * 0.7 + i * 1.9) * radius * 0.06;
      const x = centre.nx + px * t * span * 1.6 + dx * bend;
      const y = centre.ny + py * t * span * 1.6 + dy * bend;
      pos[i * 2] = x;
      pos[i * 2 + 1] = y;
      const lobe = batch.next(tex);
      lobe.x = x;
      lobe.y = y;
      const wob = 1 + 0.12 * Math.sin(time * 0.9 + i * 2.3);
      const size = LOBE_SIZES[i % LOBE_SIZES.length]!;
      lobe.scaleX = (lobeR * 2.2 * wob * size) / texPx;
      lobe.scaleY = (lobeR * 2.7 * size) / wob / texPx;
      lobe.rotation = Math.atan2(py, px) + Math.sin(time * 0.5 + i) * 0.4;
      lobe.color = packColor(NUCLEUS_TINT, 0.9);
    }
    for (let i = 0; i < NUCLEUS_LOBES - 1; i++) {
      const st = batch.next(tex);
      st.x = (pos[i * 2]! + pos[i * 2 + 2]!) / 2;
      st.y = (pos[i * 2 + 1]! + pos[i * 2 + 3]!) / 2;
      st.scaleX = st.scaleY = (lobeR * 0.6) / texPx;
      st.color = packColor(NUCLEUS_TINT, 0.6);
    }
  }
}
