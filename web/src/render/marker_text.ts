// The markers' text: the score gains, the engulfing warning and the key label, in PixiJS's bitmap
// text. Its own chunk, loaded after the first frame (MarkerLayer.loadText): Pixi draws bitmap text
// with its Graphics, so this brings Pixi's graphics, text style and text metrics code and earcut,
// about a fifth of the first frame's JavaScript, which no first frame shows.
import { BitmapFont } from 'pixi.js/lib/scene/text-bitmap/BitmapFont';
import { BitmapText } from 'pixi.js/lib/scene/text-bitmap/BitmapText';

const FONT = 'PhagoMarker';
let installed = false;

/** A marker text at `fontSize` CSS pixels, anchored at its bottom centre. */
export function markerText(text: string, fontSize: number): BitmapText {
  if (!installed) {
    installed = true;
    BitmapFont.install({
      name: FONT,
      style: {
        fontFamily: 'system-ui, "DejaVu Sans", Arial, sans-serif',
        fontSize: 40,
        fontWeight: 'bold',
        fill: '#ffffff',
        stroke: { color: '#1b1710', width: 7, join: 'round' },
      },
      chars: [['a', 'z'], ['A', 'Z'], ['0', '9'], ' +-:!?.,/()←→↑↓'],
      resolution: Math.min(2, globalThis.devicePixelRatio || 1),
      padding: 6,
    });
  }
  const t = new BitmapText({ text, style: { fontFamily: FONT, fontSize } });
  t.anchor.set(0.5, 1);
  return t;
}
