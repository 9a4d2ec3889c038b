// A marker's text (a score gain, the engulfing warning, the key label): the string drawn once on a
// canvas in the markers' bold face with a dark outline, shown as a sprite whose anchor is the
// bottom centre of its line. In place of PixiJS's BitmapText, which draws with Pixi's Graphics and
// so brought Pixi's graphics, text-style and text-metrics code and earcut (about 32 kB gzip, a
// sixth of the first frame's JavaScript) for three labels.
import { CanvasSource, Sprite, Texture } from './pixi';

const FACE = 'system-ui, "DejaVu Sans", Arial, sans-serif';
/** The outline's width and the padding around it, in ems (7 and 6 px at 40 px, as before). */
const STROKE_EM = 7 / 40;
const PADDING_EM = 6 / 40;
const STROKE_COLOUR = '#1b1710';

export class MarkerText {
  readonly view = new Sprite();
  private shown: string | null = null;

  constructor(
    private readonly fontSize: number,
    text: string,
  ) {
    this.text = text;
  }

  get text(): string {
    return this.shown ?? '';
  }

  /** Redraws the canvas when the string changes (a texture per string; the markers change them rarely). */
  set text(text: string) {
    if (text === this.shown) return;
    this.shown = text;
    const resolution = Math.min(2, globalThis.devicePixelRatio || 1);
    const px = this.fontSize * resolution;
    const canvas = document.createElement('canvas');
    const font = `bold ${px}px ${FACE}`;
    let ctx = canvas.getContext('2d')!;
    ctx.font = font;
    const m = ctx.measureText(text || ' ');
    const pad = Math.ceil(PADDING_EM * px);
    const ascent = Math.ceil(m.fontBoundingBoxAscent),
      descent = Math.ceil(m.fontBoundingBoxDescent);
    canvas.width = Math.ceil(m.width) + 2 * pad;
    canvas.height = ascent + descent + 2 * pad;
    ctx = canvas.getContext('2d')!; // (resizing reset its state)
    ctx.font = font;
    ctx.lineJoin = 'round';
    ctx.lineWidth = STROKE_EM * px;
    ctx.strokeStyle = STROKE_COLOUR;
    ctx.fillStyle = '#ffffff';
    ctx.strokeText(text, pad, pad + ascent);
    ctx.fillText(text, pad, pad + ascent);
    const old = this.view.texture;
    this.view.texture = new Texture({ source: new CanvasSource({ resource: canvas, resolution }) });
    this.view.anchor.set(0.5, (pad + ascent + descent) / canvas.height);
    if (old !== Texture.EMPTY) old.destroy(true);
  }
}
