// The slide and the lamp in one full-screen pass (one draw call, one shader): the mounting
// medium's colour, two tiling layers fixed in world space (fine dust and mottling every 47 units,
// broad unevenness every 173 units: the periods do not divide each other, so the repeat does not
// show), a faint film grain that jumps every frame as in the 16 mm reference footage, the dish
// walls (the chamber beyond the inner faces darker, a shading band along each face) and the lamp's
// uneven, vignetted illumination.
//
// Everything drawn above the slide in the focal plane is multiplied on (transmission), and
// multiplication commutes, so darkening the slide by the vignette and the walls here is the same
// as multiplying them over the finished picture, without a second full-screen pass. The one layer
// drawn with normal blending (the out-of-focus depth layer) takes the vignette as its tint
// (`vignetteAt`), so it is lit like the rest.
import { Geometry, GlProgram, Mesh, Shader, type Texture } from './pixi';
import type { Camera } from './camera';
import type { Bounds } from './depth_layer';
import { createRng, type Rng } from './rng';
import type { TextureImages } from './texture_images';
import { toTexture } from './texture_source';

/** World units covered by one repeat of each tile. */
export const DUST_TILE_WORLD = 47;
const BROAD_TILE_WORLD = 173;
/** How far the wall shading reaches into the dish, world units. */
const SHADE_DEPTH = 9;
/** The slide's base tone where nothing lies on it: warm, light grey-beige. */
export const SLIDE_RGB: readonly [number, number, number] = [0xe4 / 255, 0xdf / 255, 0xd2 / 255];
/** The chamber beyond the walls (multiplied). */
const OUTSIDE_RGB = [0x9c / 255, 0x94 / 255, 0x86 / 255];
/** Strength of the film grain (its texels are already faint). */
export const GRAIN_ALPHA = 0.6;

/** The lamp's radial falloff: brightness (0 … 1 per channel) at stops of the normalised radius. */
const VIGNETTE_STOPS: readonly (readonly [number, number, number, number])[] = [
  [0, 255 / 255, 255 / 255, 253 / 255],
  [0.35, 251 / 255, 249 / 255, 244 / 255],
  [0.62, 232 / 255, 226 / 255, 214 / 255],
  [0.85, 196 / 255, 188 / 255, 174 / 255],
  [1, 150 / 255, 142 / 255, 128 / 255],
];
/** The lamp's bright spot is slightly off-centre; the falloff radius, as a share of the view. */
const VIGNETTE_CENTRE = [0.47, 0.45] as const;
const VIGNETTE_RADIUS = 0.725;

/** The lamp's brightness at a point of the view given as fractions (0 … 1) of its width and
 * height, averaged over the channels: the tint the normally blended depth layer takes. */
export function vignetteAt(fx: number, fy: number): number {
  const r = Math.hypot(fx - VIGNETTE_CENTRE[0], fy - VIGNETTE_CENTRE[1]) / VIGNETTE_RADIUS;
  const S = VIGNETTE_STOPS;
  if (r <= 0) return (S[0]![1] + S[0]![2] + S[0]![3]) / 3;
  for (let i = 1; i < S.length; i++) {
    const a = S[i - 1]!,
      b = S[i]!;
    if (r <= b[0]) {
      const t = (r - a[0]) / (b[0] - a[0]);
      return (a[1] + (b[1] - a[1]) * t + a[2] + (b[2] - a[2]) * t + a[3] + (b[3] - a[3]) * t) / 3;
    }
  }
  const z = S[S.length - 1]!;
  return (z[1] + z[2] + z[3]) / 3;
}

/** The full-view passes' vertex shader: a quad over the view in CSS px, its pixel position handed
 * on as vPix. Shared by the optics pass (optics_pass.ts). */
export const VIEW_VERTEX_GLSL = `
attribute vec2 aPosition;
uniform mat3 uProjectionMatrix;
uniform mat3 uWorldTransformMatrix;
uniform mat3 uTransformMatrix;
varying vec2 vPix;
void main(void) {
  mat3 mvp = uProjectionMatrix * uWorldTransformMatrix * uTransformMatrix;
  gl_Position = vec4((mvp * vec3(aPosition, 1.0)).xy, 0.0, 1.0);
  vPix = aPosition;
}`;

const stop = (i: number): string => {
  const s = VIGNETTE_STOPS[i]!;
  return `vec3(${s[1].toFixed(4)}, ${s[2].toFixed(4)}, ${s[3].toFixed(4)})`;
};

/** The lamp's brightness at a point of the view given as fractions of its size (GLSL), shared by
 * the optics pass (optics_pass.ts). */
export const LAMP_GLSL = `
vec3 lamp(vec2 q) {
  float r = length(q - vec2(${VIGNETTE_CENTRE[0]}, ${VIGNETTE_CENTRE[1]})) / ${VIGNETTE_RADIUS};
  vec3 c = mix(${stop(0)}, ${stop(1)}, clamp(r / ${VIGNETTE_STOPS[1]![0]}, 0.0, 1.0));
  c = mix(c, ${stop(2)}, clamp((r - ${VIGNETTE_STOPS[1]![0]}) / ${(VIGNETTE_STOPS[2]![0] - VIGNETTE_STOPS[1]![0]).toFixed(4)}, 0.0, 1.0));
  c = mix(c, ${stop(3)}, clamp((r - ${VIGNETTE_STOPS[2]![0]}) / ${(VIGNETTE_STOPS[3]![0] - VIGNETTE_STOPS[2]![0]).toFixed(4)}, 0.0, 1.0));
  c = mix(c, ${stop(4)}, clamp((r - ${VIGNETTE_STOPS[3]![0]}) / ${(VIGNETTE_STOPS[4]![0] - VIGNETTE_STOPS[3]![0]).toFixed(4)}, 0.0, 1.0));
  return c;
}
`;

const fragment = `
precision highp float;
varying vec2 vPix;
uniform sampler2D uDust;
uniform sampler2D uBroad;
uniform sampler2D uGrain;
uniform sampler2D uWall;
uniform vec2 uView;
uniform vec2 uCam;
uniform float uZoom;
uniform vec2 uGrainOffset;
uniform vec4 uBounds;
uniform float uGrainAlpha;

vec3 over(vec3 c, vec4 t) { return t.rgb + c * (1.0 - t.a); }
// A transmission from a premultiplied texel meant for multiply: mix(1, rgb, a).
vec3 transmission(vec4 t) { return vec3(1.0 - t.a) + t.rgb; }

${LAMP_GLSL}
void main(void) {
  vec2 world = uCam + vec2(vPix.x - 0.5 * uView.x, 0.5 * uView.y - vPix.y) / uZoom;
  vec2 tex = vec2(world.x, -world.y);
  vec3 c = vec3(${SLIDE_RGB.map((v) => v.toFixed(4)).join(', ')});
  c = over(c, texture2D(uBroad, tex / ${BROAD_TILE_WORLD.toFixed(1)}));
  c = over(c, texture2D(uDust, tex / ${DUST_TILE_WORLD.toFixed(1)}));
  c = over(c, texture2D(uGrain, (vPix + uGrainOffset) / 256.0) * uGrainAlpha);
  // Walls: beyond a face the chamber; inside, a shading band along each face (corners darken twice).
  float dx = min(world.x - uBounds.x, uBounds.z - world.x);
  float dy = min(world.y - uBounds.y, uBounds.w - world.y);
  vec3 wall;
  if (dx < 0.0 || dy < 0.0) {
    wall = vec3(${OUTSIDE_RGB.map((v) => v.toFixed(4)).join(', ')});
  } else {
    wall = transmission(texture2D(uWall, vec2(dx / ${SHADE_DEPTH.toFixed(1)}, 0.5)))
         * transmission(texture2D(uWall, vec2(dy / ${SHADE_DEPTH.toFixed(1)}, 0.5)));
  }
  gl_FragColor = vec4(c * wall * lamp(vPix / uView), 1.0);
}`;

export class SlideBackground {
  /** Goes under everything, in screen space (it maps itself onto the world). */
  readonly view: Mesh<Geometry, Shader>;
  private readonly positions = new Float32Array(8);
  private readonly geometry: Geometry;
  private readonly uniforms: {
    uView: Float32Array;
    uCam: Float32Array;
    uZoom: number;
    uGrainOffset: Float32Array;
    uBounds: Float32Array;
    uGrainAlpha: number;
  };
  private readonly rng: Rng;
  /** The tiles (held by the shader only, so not freed with the scene graph). */
  readonly textures: Texture[];
  private width = -1;
  private height = -1;

  /** `images`: the tiles drawn for `seed` (texture_images.ts). */
  constructor(seed: number, images: TextureImages) {
    this.rng = createRng(seed ^ 0x9a1);
    const dust = toTexture(images.dust, { repeat: true }),
      broad = toTexture(images.broad, { repeat: true });
    const grain = toTexture(images.grain, { repeat: true }),
      wall = toTexture(images.wall);
    this.textures = [dust, broad, grain, wall];
    this.geometry = new Geometry({
      attributes: { aPosition: { buffer: this.positions, format: 'float32x2' } },
      indexBuffer: new Uint32Array([0, 1, 2, 0, 2, 3]),
    });
    const shader = new Shader({
      glProgram: GlProgram.from({ vertex: VIEW_VERTEX_GLSL, fragment, name: 'phago-slide' }),
      resources: {
        uDust: dust.source,
        uBroad: broad.source,
        uGrain: grain.source,
        uWall: wall.source,
        slide: {
          uView: { value: new Float32Array([1, 1]), type: 'vec2<f32>' },
          uCam: { value: new Float32Array(2), type: 'vec2<f32>' },
          uZoom: { value: 1, type: 'f32' },
          uGrainOffset: { value: new Float32Array(2), type: 'vec2<f32>' },
          uBounds: { value: new Float32Array(4), type: 'vec4<f32>' },
          uGrainAlpha: { value: GRAIN_ALPHA, type: 'f32' },
        },
      },
    });
    this.uniforms = (shader.resources.slide as { uniforms: SlideBackground['uniforms'] }).uniforms;
    this.view = new Mesh({ geometry: this.geometry, shader });
  }

  update(camera: Camera, bounds: Bounds, grain: boolean, animateGrain: boolean): void {
    const w = camera.width,
      h = camera.height;
    if (w !== this.width || h !== this.height) {
      this.width = w;
      this.height = h;
      this.positions.set([0, 0, w, 0, w, h, 0, h]);
      this.geometry.getBuffer('aPosition').update();
    }
    const u = this.uniforms;
    u.uView[0] = w;
    u.uView[1] = h;
    u.uCam[0] = camera.x;
    u.uCam[1] = camera.y;
    u.uZoom = camera.zoom;
    u.uBounds[0] = bounds.minX;
    u.uBounds[1] = bounds.minY;
    u.uBounds[2] = bounds.maxX;
    u.uBounds[3] = bounds.maxY;
    u.uGrainAlpha = grain ? GRAIN_ALPHA : 0;
    if (animateGrain) {
      u.uGrainOffset[0] = Math.floor(this.rng() * 256);
      u.uGrainOffset[1] = Math.floor(this.rng() * 256);
    }
  }
}
