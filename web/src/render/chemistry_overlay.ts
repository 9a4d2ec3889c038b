// The chemistry overlay (issue 17): a faint colour map of attractant 0 of the chemical field over
// the dish, one texel per grid cell, bilinearly filtered, from the state buffer's chemistry
// section. Logarithmic up to the frame's peak (a point source's plume spans decades, so its tail
// still shows) and drawn with normal blending over the focal plane. Nothing is drawn in scenes
// without chemistry.
import { CanvasSource, Sprite, Texture } from './pixi';
import type { StateBuffer } from '../core/state_buffer';
import { Section } from '../core/state_layout';

/** Opacity at the peak concentration. */
const PEAK_ALPHA = 0.5;
/** Decades below the peak that the map spans; anything weaker is transparent. */
const DECADES = 3;
/** Colour ramp from low to high: blue to orange, unlike anything the microscope shows. */
const LOW = [50, 100, 235] as const;
const HIGH = [255, 130, 20] as const;

export class ChemistryOverlay {
  readonly view = new Sprite(Texture.EMPTY);
  private canvas: HTMLCanvasElement | null = null;
  private image: ImageData | null = null;
  private texture: Texture | null = null;

  constructor() {
    this.view.visible = false;
  }

  update(s: StateBuffer, on: boolean): void {
    const columns = s.chemistryColumns,
      rows = s.chemistryRows;
    const cells = columns * rows;
    this.view.visible = on && cells > 0 && s.chemistryCellCount >= cells;
    if (!this.view.visible) return;
    this.ensure(columns, rows);
    const img = this.image!;
    const f = s.f32;
    const first = s.record(Section.Chemistry, 0);
    let peak = 0;
    for (let k = 0; k < cells; k++) peak = Math.max(peak, f[first + k]!);
    const inv = peak > 0 ? 1 / peak : 0;
    const perDecade = 1 / (DECADES * Math.LN10);
    const d = img.data;
    // Texture row 0 is the grid's top row: the world is drawn with y up.
    for (let j = 0; j < rows; j++)
      for (let i = 0; i < columns; i++) {
        const c = f[first + j * columns + i]! * inv;
        const t = c > 0 ? Math.max(0, 1 + Math.log(c) * perDecade) : 0;
        const o = ((rows - 1 - j) * columns + i) * 4;
        d[o] = LOW[0] + (HIGH[0] - LOW[0]) * t;
        d[o + 1] = LOW[1] + (HIGH[1] - LOW[1]) * t;
        d[o + 2] = LOW[2] + (HIGH[2] - LOW[2]) * t;
        d[o + 3] = 255 * PEAK_ALPHA * t;
      }
    this.canvas!.getContext('2d')!.putImageData(img, 0, 0);
    this.texture!.source.update();
    this.view.position.set(s.boundsMinX, s.boundsMaxY);
    this.view.scale.set((s.boundsMaxX - s.boundsMinX) / columns, -(s.boundsMaxY - s.boundsMinY) / rows);
  }

  private ensure(columns: number, rows: number): void {
    if (this.canvas && this.canvas.width === columns && this.canvas.height === rows) return;
    this.texture?.destroy(true);
    this.canvas = document.createElement('canvas');
    this.canvas.width = columns;
    this.canvas.height = rows;
    this.image = new ImageData(columns, rows);
    // Texture.from is attached by Pixi's index (textureFrom.ts), which render/pixi.ts leaves out.
    this.texture = new Texture({ source: new CanvasSource({ resource: this.canvas, scaleMode: 'linear' }) });
    this.view.texture = this.texture;
  }
}
