// The slide under the cells: two tiling layers in world space (fine dust and mottling, broad
// unevenness) at scales that do not divide each other, so the repeat is not visible, plus the
// lamp's uneven, vignetted illumination in screen space, multiplied over everything, and a faint
// film grain that changes every frame, as in the 16 mm reference footage.
import { Container, Sprite, TilingSprite } from 'pixi.js';
import type { Camera } from './camera';
import { createRng, type Rng } from './rng';
import { grainTile, illuminationTile, slideTile, vignette } from './textures';

/** World units covered by one repeat of each tile. */
const DUST_TILE_WORLD = 47;
const BROAD_TILE_WORLD = 173;
/** Strength of the film grain (its texels are already faint). */
const GRAIN_ALPHA = 0.6;

export class SlideBackground {
  /** Goes under everything, in screen space (it computes its own tiling offsets). */
  readonly view = new Container();
  /** Goes over everything, in screen space: the lamp's vignette and the grain. */
  readonly lamp = new Container();
  private readonly vignette: Sprite;
  private readonly grain: TilingSprite;
  private readonly rng: Rng;
  private readonly dust: TilingSprite;
  private readonly broad: TilingSprite;

  constructor(seed: number) {
    this.dust = new TilingSprite({ texture: slideTile(seed) });
    this.broad = new TilingSprite({ texture: illuminationTile(seed) });
    this.view.addChild(this.broad, this.dust);
    this.vignette = new Sprite(vignette());
    this.vignette.blendMode = 'multiply';
    this.grain = new TilingSprite({ texture: grainTile(seed) });
    this.grain.alpha = GRAIN_ALPHA;
    this.rng = createRng(seed ^ 0x9a1);
    this.lamp.addChild(this.vignette, this.grain);
  }

  update(camera: Camera): void {
    const w = camera.width, h = camera.height;
    for (const [tile, world] of [[this.dust, DUST_TILE_WORLD], [this.broad, BROAD_TILE_WORLD]] as const) {
      tile.width = w;
      tile.height = h;
      const scale = (world * camera.zoom) / tile.texture.width;
      tile.tileScale.set(scale, scale);
      // The world point at the screen's top-left decides the offset; y flips (world y is up).
      tile.tilePosition.set(-(camera.x * camera.zoom) + w / 2, camera.y * camera.zoom + h / 2);
    }
    this.vignette.width = this.grain.width = w;
    this.vignette.height = this.grain.height = h;
    this.grain.tilePosition.set(Math.floor(this.rng() * 256), Math.floor(this.rng() * 256));
  }
}
