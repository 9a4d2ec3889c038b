// The imaging modes' one full-screen pass (docs/optics.md). The focal plane is drawn, with the
// optical-path-length images (opl_images.ts) in place of the bright-field ones, into a render
// texture with mipmaps (`target`); this pass reads the OPL from it and makes the picture of one
// contrast method, with the lamp, the film grain, the slide's dust and the dish walls:
// - phase contrast: the OPL against its surround (a ring average over HALO world units, taken
//   from the mipmaps): thicker than the surround is dark, thinner is bright. That is what the
//   phase ring does to the light the specimen leaves undiffracted, and its side effects come
//   with it: a bright halo outside every edge and large flat areas fading toward the background
//   (shade-off);
// - dark field: only scattered light, the OPL's gradient and its small-scale excess (particles
//   finer than the surround), on black;
// - DIC: the OPL's derivative along the shear (two images sheared by a fraction of a micrometre
//   interfering), on a grey bias: relief lit from the upper left, no halo.
// Everything runs on the GPU; per frame the CPU sets a few uniforms.
import { Geometry, GlProgram, Mesh, RenderTexture, Shader, UniformGroup, type Texture } from './pixi';
import type { Camera } from './camera';
import type { Bounds } from './depth_layer';
import { OPL_ENCODING } from './atlas_layout';
import type { Optics } from './optics';
import { createRng, type Rng } from './rng';
import { DUST_TILE_WORLD, LAMP_GLSL, VIEW_VERTEX_GLSL } from './slide_background';

/** The passes' tunables (docs/optics.md explains each). */
export interface OpticsDef {
  /** Phase contrast: radius of the surround the phase ring compares with, world units; the gain
   * (the field's brightness falls as exp(−gain · the OPL's excess over the surround, in waves):
   * an exponential, so halos near white and thick cells near black both stay graded) and the
   * background's brightness. */
  haloRadius: number;
  phaseGain: number;
  phaseBackground: number;
  /** A little of the absolute OPL too: shade-off is strong but not complete. */
  phaseAbsolute: number;
  /** Dark field: brightness per wave per world unit of OPL gradient, per wave of small-scale
   * excess, and per dust speck. */
  darkGradient: number;
  darkParticle: number;
  darkDust: number;
  /** DIC: the shear (CSS px, at least a device pixel), its direction (degrees, screen, 0 = to the
   * right, 90 = down: the light seems to come from the opposite side), gain (brightness per wave
   * per world unit), background. */
  shearPx: number;
  shearAngle: number;
  dicGain: number;
  dicBackground: number;
  /** The dish wall as an OPL step (waves) at its inner face. */
  wallOpl: number;
}

export const DEFAULT_OPTICS_DEF: OpticsDef = {
  haloRadius: 3,
  phaseGain: 7,
  phaseBackground: 0.58,
  phaseAbsolute: 0.6,
  darkGradient: 2.2,
  darkParticle: 12,
  darkDust: 0.9,
  shearPx: 1.2,
  shearAngle: 45,
  dicGain: 1.1,
  dicBackground: 0.52,
  wallOpl: 0.4,
};

const f = (v: number): string => v.toFixed(5);

/** What every mode shares: the OPL lookup, world coordinates, walls, dust, grain, the lamp. */
const prelude = (d: OpticsDef) => `
precision highp float;
varying vec2 vPix;
uniform sampler2D uOpl;
uniform sampler2D uDust;
uniform sampler2D uGrain;
uniform vec2 uView;
uniform vec2 uCam;
uniform float uZoom;
uniform float uRes;
uniform vec2 uGrainOffset;
uniform vec4 uBounds;
uniform float uGrainAlpha;
${LAMP_GLSL}
// OPL in waves at a point of the view (CSS px), from mip level lod of the render texture.
float opl(vec2 px, float lod) {
  vec3 t = texture2D(uOpl, px / uView, lod).rgb;
  return -log(max((t.r + t.g + t.b) / 3.0, 0.004)) / ${f(OPL_ENCODING)};
}
vec2 worldAt(vec2 px) { return uCam + vec2(px.x - 0.5 * uView.x, 0.5 * uView.y - px.y) / uZoom; }
// The dish wall: an OPL step over the inner faces, softened by soft world units.
float wall(vec2 px, float soft) {
  vec2 w = worldAt(px);
  float inside = min(min(w.x - uBounds.x, uBounds.z - w.x), min(w.y - uBounds.y, uBounds.w - w.y));
  return ${f(d.wallOpl)} * (1.0 - smoothstep(-soft, soft, inside));
}
float dust(vec2 px) {
  vec2 w = worldAt(px);
  return texture2D(uDust, vec2(w.x, -w.y) / ${DUST_TILE_WORLD.toFixed(1)}).a;
}
vec3 finish(vec3 c) {
  vec4 g = texture2D(uGrain, (vPix + uGrainOffset) / 256.0) * uGrainAlpha;
  return g.rgb + c * (1.0 - g.a);
}
`;

/** Taps of a ring of `n` at `radius` (a GLSL expression) and rotated by `turn` of a step. */
const ring = (n: number, radius: string, turn: number, lod: string): string =>
  Array.from({ length: n }, (_, i) => {
    const a = ((i + turn) / n) * Math.PI * 2;
    return `opl(px + vec2(${f(Math.cos(a))}, ${f(Math.sin(a))}) * ${radius}, ${lod})`;
  }).join(' + ');

const fragments: Record<Exclude<Optics, 'brightfield'>, (d: OpticsDef) => string> = {
  phase: (d) => `${prelude(d)}
void main(void) {
  vec2 px = vPix;
  float R = max(${f(d.haloRadius)} * uZoom, 4.0);
  // Five taps, the middle and four on a ring at 0.6 R, from the mip level whose texels are about
  // half R wide (each tap a box average, blended between two levels): together a smooth disc
  // average over about R, for a few texture reads.
  float lod = log2(max(1.0, R * uRes * 0.5));
  float here = opl(px, 0.0) + wall(px, 0.12);
  float surround = 0.2 * opl(px, lod) + 0.2 * (${ring(4, 'R * 0.6', 0.5, 'lod')}) + wall(px, ${f(d.haloRadius)} * 0.8);
  float v = ${f(d.phaseBackground)} * exp(-${f(d.phaseGain)} * (here - surround)) * (1.0 - ${f(d.phaseAbsolute)} * here) - 0.25 * dust(px);
  vec3 c = vec3(v) * vec3(0.95, 0.98, 0.97);
  gl_FragColor = vec4(finish(clamp(c, 0.0, 1.0) * lamp(px / uView)), 1.0);
}`,
  darkfield: (d) => `${prelude(d)}
void main(void) {
  vec2 px = vPix;
  // Forward differences over a pixel and a half (bilinear taps smooth them).
  float h = max(1.0 / uRes, 0.75) * 1.5;
  float o = opl(px, 0.0);
  float gx = opl(px + vec2(h, 0.0), 0.0) - o;
  float gy = opl(px + vec2(0.0, h), 0.0) - o;
  float grad = length(vec2(gx, gy)) / h * uZoom;
  float fine = max(0.0, o - opl(px, 2.0));
  float w = wall(px, 0.12);
  float edge = length(vec2(wall(px + vec2(h, 0.0), 0.12) - w, wall(px + vec2(0.0, h), 0.12) - w)) / h * uZoom;
  float s = ${f(d.darkGradient)} * (grad + edge) + ${f(d.darkParticle)} * fine + ${f(d.darkDust)} * dust(px);
  float v = 0.012 + s * s / (1.0 + s * s) * 0.95 + 0.3 * s / (1.0 + s);
  vec3 c = vec3(v) * vec3(1.0, 0.97, 0.92);
  gl_FragColor = vec4(finish(clamp(c, 0.0, 1.0) * lamp(px / uView)), 1.0);
}`,
  dic: (d) => {
    const a = (d.shearAngle * Math.PI) / 180;
    return `${prelude(d)}
void main(void) {
  vec2 px = vPix;
  float h = max(${f(d.shearPx)}, 1.0 / uRes);
  vec2 s = vec2(${f(Math.cos(a))}, ${f(Math.sin(a))}) * h;
  float ahead = opl(px + s, 0.5) + wall(px + s, 0.12);
  float behind = opl(px - s, 0.5) + wall(px - s, 0.12);
  float slope = (ahead - behind) / (2.0 * h) * uZoom;
  float v = ${f(d.dicBackground)} + ${f(d.dicGain)} * slope - 0.12 * dust(px);
  vec3 c = vec3(v) * vec3(1.0, 0.985, 0.96);
  gl_FragColor = vec4(finish(clamp(c, 0.0, 1.0) * lamp(px / uView)), 1.0);
}`;
  },
};

export class OpticsPass {
  /** The pass, in screen space, drawn in place of the slide, the depth layer and the focal plane. */
  readonly view: Mesh<Geometry, Shader>;
  /** The focal plane's OPL this frame (drawn by the renderer, mipmapped). */
  target: RenderTexture;
  private readonly positions = new Float32Array(8);
  private readonly geometry: Geometry;
  private readonly shaders = new Map<Optics, Shader>();
  /** One uniform group shared by the modes' programs: the frame's values are set once. */
  private readonly group = new UniformGroup({
    uView: { value: new Float32Array([1, 1]), type: 'vec2<f32>' },
    uCam: { value: new Float32Array(2), type: 'vec2<f32>' },
    uZoom: { value: 1, type: 'f32' },
    uRes: { value: 1, type: 'f32' },
    uGrainOffset: { value: new Float32Array(2), type: 'vec2<f32>' },
    uBounds: { value: new Float32Array(4), type: 'vec4<f32>' },
    uGrainAlpha: { value: 0.6, type: 'f32' },
  });
  private readonly rng: Rng;
  private width = -1;
  private height = -1;
  private resolution = -1;
  private mode: Exclude<Optics, 'brightfield'> = 'phase';

  /** `dust`, `grain`: the slide's tiles (slide_background.ts), shared. */
  constructor(
    seed: number,
    private readonly dust: Texture,
    private readonly grain: Texture,
    private readonly def: OpticsDef = DEFAULT_OPTICS_DEF,
  ) {
    this.rng = createRng(seed ^ 0x0971c5);
    this.target = makeTarget(1, 1, 1);
    this.geometry = new Geometry({
      attributes: { aPosition: { buffer: this.positions, format: 'float32x2' } },
      indexBuffer: new Uint32Array([0, 1, 2, 0, 2, 3]),
    });
    this.view = new Mesh({ geometry: this.geometry, shader: this.shader('phase') });
  }

  /** Chooses the mode's program (compiled on first use). */
  setMode(mode: Exclude<Optics, 'brightfield'>): void {
    this.mode = mode;
    this.view.shader = this.shader(mode);
  }

  get current(): Optics {
    return this.mode;
  }

  /** Sizes the target to the view and sets the frame's uniforms; `grain` at 0 stills it. */
  update(camera: Camera, bounds: Bounds, resolution: number, grainAlpha: number, animateGrain: boolean): void {
    const w = camera.width,
      h = camera.height;
    if (w !== this.width || h !== this.height || resolution !== this.resolution) {
      this.width = w;
      this.height = h;
      this.resolution = resolution;
      this.positions.set([0, 0, w, 0, w, h, 0, h]);
      this.geometry.getBuffer('aPosition').update();
      // A new texture rather than a resize: the mip chain's length follows the size.
      const old = this.target;
      this.target = makeTarget(w, h, resolution);
      for (const s of this.shaders.values()) s.resources.uOpl = this.target.source;
      old.destroy(true);
    }
    const u = this.group.uniforms;
    u.uView[0] = w;
    u.uView[1] = h;
    u.uCam[0] = camera.x;
    u.uCam[1] = camera.y;
    u.uZoom = camera.zoom;
    u.uRes = resolution;
    u.uBounds[0] = bounds.minX;
    u.uBounds[1] = bounds.minY;
    u.uBounds[2] = bounds.maxX;
    u.uBounds[3] = bounds.maxY;
    u.uGrainAlpha = grainAlpha;
    if (animateGrain) {
      u.uGrainOffset[0] = Math.floor(this.rng() * 256);
      u.uGrainOffset[1] = Math.floor(this.rng() * 256);
    }
  }

  destroy(): void {
    this.view.destroy();
    for (const s of this.shaders.values()) s.destroy();
    this.target.destroy(true);
  }

  private shader(mode: Exclude<Optics, 'brightfield'>): Shader {
    let s = this.shaders.get(mode);
    if (!s) {
      s = new Shader({
        glProgram: GlProgram.from({ vertex: VIEW_VERTEX_GLSL, fragment: fragments[mode](this.def), name: `phago-optics-${mode}` }),
        resources: {
          uOpl: this.target.source,
          uDust: this.dust.source,
          uGrain: this.grain.source,
          optics: this.group,
        },
      });
      this.shaders.set(mode, s);
    }
    return s;
  }
}

function makeTarget(width: number, height: number, resolution: number): RenderTexture {
  return RenderTexture.create({ width, height, resolution, autoGenerateMipmaps: true, scaleMode: 'linear', antialias: false });
}
