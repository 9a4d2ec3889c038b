// The view onto the dish: a centre in world units and a zoom in CSS pixels per world unit.
// World y points up (Box2D), screen y down; every conversion between the two lives here.

export interface Point {
  x: number;
  y: number;
}

export interface CameraLimits {
  minZoom: number;
  maxZoom: number;
}

/** Zoom range in CSS px per world unit: from the whole dish down to a few platelets. */
export const DEFAULT_LIMITS: CameraLimits = { minZoom: 5, maxZoom: 40 };

export class Camera {
  x = 0;
  y = 0;
  zoom: number;
  /** Where zoom is easing to; input changes this, never `zoom` itself. */
  targetZoom: number;
  width = 1;
  height = 1;

  constructor(
    zoom: number,
    readonly limits: CameraLimits = DEFAULT_LIMITS,
  ) {
    this.zoom = this.targetZoom = this.clampZoom(zoom);
  }

  setViewport(width: number, height: number): void {
    this.width = Math.max(1, width);
    this.height = Math.max(1, height);
  }

  /** Multiplies the target zoom; > 1 zooms in. Clamped to the limits. */
  zoomBy(factor: number): void {
    if (Number.isFinite(factor) && factor > 0) this.targetZoom = this.clampZoom(this.targetZoom * factor);
  }

  /** Lowers the target zoom, if need be, until a box `width` x `height` world units fits the view
   * (the player's cells after a division); never zooms in, so the player's own zoom stays. */
  fit(width: number, height: number): void {
    const z = Math.min(this.width / Math.max(width, 1e-3), this.height / Math.max(height, 1e-3));
    if (z < this.targetZoom) this.targetZoom = this.clampZoom(z);
  }

  clampZoom(zoom: number): number {
    return Math.min(this.limits.maxZoom, Math.max(this.limits.minZoom, zoom));
  }

  /** Eases the centre toward (x, y) and the zoom toward its target; frame-rate independent. */
  follow(x: number, y: number, dt: number): void {
    const k = 1 - Math.exp(-dt * 4); // about a quarter second to close most of the gap
    this.x += (x - this.x) * k;
    this.y += (y - this.y) * k;
    const z = 1 - Math.exp(-dt * 10);
    this.zoom = Math.exp(Math.log(this.zoom) + (Math.log(this.targetZoom) - Math.log(this.zoom)) * z);
  }

  /** Keeps the view over the dish: at most `margin` world units of wall show beyond each side,
   * and a dish smaller than the view is centred. */
  keepInside(minX: number, minY: number, maxX: number, maxY: number, margin: number): void {
    this.x = clampAxis(this.x, minX - margin, maxX + margin, this.width / 2 / this.zoom);
    this.y = clampAxis(this.y, minY - margin, maxY + margin, this.height / 2 / this.zoom);
  }

  /** Jumps to (x, y) and the target zoom, e.g. on the first frame. */
  snap(x: number, y: number): void {
    this.x = x;
    this.y = y;
    this.zoom = this.targetZoom;
  }

  screenToWorld(sx: number, sy: number, out: Point = { x: 0, y: 0 }): Point {
    out.x = this.x + (sx - this.width / 2) / this.zoom;
    out.y = this.y - (sy - this.height / 2) / this.zoom;
    return out;
  }

  worldToScreen(wx: number, wy: number, out: Point = { x: 0, y: 0 }): Point {
    out.x = (wx - this.x) * this.zoom + this.width / 2;
    out.y = (this.y - wy) * this.zoom + this.height / 2;
    return out;
  }
}

function clampAxis(c: number, lo: number, hi: number, half: number): number {
  if (hi - lo <= 2 * half) return (lo + hi) / 2;
  return Math.min(hi - half, Math.max(lo + half, c));
}
