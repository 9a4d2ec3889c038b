// The dish edge: the region beyond the walls' inner faces is darker (the chamber wall), with a
// soft shading band running a few units into the dish along each face.
import { Container, Graphics, Sprite } from 'pixi.js';
import type { Bounds } from './depth_layer';
import { wallShade } from './textures';

/** How far the shading reaches into the dish, world units. */
const SHADE_DEPTH = 9;
/** How far the dark region extends beyond the walls, enough for the widest zoom. */
const OUTER = 400;

export class DishWalls {
  readonly view = new Container();
  private bounds: Bounds | null = null;
  private readonly shade = wallShade();

  update(b: Bounds): void {
    const old = this.bounds;
    if (old && old.minX === b.minX && old.minY === b.minY && old.maxX === b.maxX && old.maxY === b.maxY) return;
    this.bounds = { ...b };
    this.view.removeChildren().forEach((c) => c.destroy());
    const outside = new Graphics()
      .rect(b.minX - OUTER, b.minY - OUTER, b.maxX - b.minX + 2 * OUTER, b.maxY - b.minY + 2 * OUTER)
      .fill({ color: 0x9c9486 })
      .rect(b.minX, b.minY, b.maxX - b.minX, b.maxY - b.minY)
      .cut();
    outside.blendMode = 'multiply';
    this.view.addChild(outside);
    // Four shading strips, each starting at a wall face and pointing into the dish.
    const w = b.maxX - b.minX, h = b.maxY - b.minY;
    const faces: { x: number; y: number; length: number; rotation: number }[] = [
      { x: b.minX, y: b.minY, length: h, rotation: 0 }, // left face, shade toward +x
      { x: b.maxX, y: b.maxY, length: h, rotation: Math.PI }, // right face, toward -x
      { x: b.maxX, y: b.minY, length: w, rotation: Math.PI / 2 }, // bottom face, toward +y
      { x: b.minX, y: b.maxY, length: w, rotation: -Math.PI / 2 }, // top face, toward -y
    ];
    for (const f of faces) {
      const s = new Sprite(this.shade);
      s.blendMode = 'multiply';
      // The texture's u runs from the face inward; its v spans the face's length.
      s.width = SHADE_DEPTH;
      s.height = f.length;
      s.position.set(f.x, f.y);
      s.rotation = f.rotation;
      this.view.addChild(s);
    }
  }
}
