// A mesh whose vertices carry a colour (RGBA bytes, alpha as opacity) besides position and UV, drawn
// with `multiply` blending: each texel says how much light passes (the light model of the whole
// focal plane). Per-vertex colour lets one mesh hold many objects that fade, tint and pulse on
// their own, so each layer stays one draw call; the shader samples one texture (the atlas), which
// also keeps it cheap on a software rasteriser.
//
// Buffers are plain typed arrays owned here. Layers write into them every frame and call
// `upload*()`; `allocate()` replaces the geometry only when the vertex or index count changes.
import { Geometry, GlProgram, Mesh, Shader, type Texture } from './pixi';

const vertex = `
attribute vec2 aPosition;
attribute vec2 aUV;
attribute vec4 aColor;
uniform mat3 uProjectionMatrix;
uniform mat3 uWorldTransformMatrix;
uniform mat3 uTransformMatrix;
uniform vec4 uColor;
varying vec2 vUV;
varying vec4 vColor;
void main(void) {
  mat3 mvp = uProjectionMatrix * uWorldTransformMatrix * uTransformMatrix;
  gl_Position = vec4((mvp * vec3(aPosition, 1.0)).xy, 0.0, 1.0);
  vUV = aUV;
  vColor = vec4(aColor.rgb * aColor.a, aColor.a) * uColor;
}`;

const fragment = `
varying vec2 vUV;
varying vec4 vColor;
uniform sampler2D uTexture;
void main(void) {
  gl_FragColor = texture2D(uTexture, vUV) * vColor;
}`;

export class TransmissionMesh {
  positions = new Float32Array(0);
  uvs = new Float32Array(0);
  colors = new Uint32Array(0);
  indices = new Uint32Array(0);
  readonly mesh: Mesh<Geometry, Shader>;
  private geometry: Geometry;
  private readonly shader: Shader;

  constructor(texture: Texture) {
    this.shader = new Shader({
      glProgram: GlProgram.from({ vertex, fragment, name: 'phago-transmission' }),
      resources: { uTexture: texture.source, uSampler: texture.source.style },
    });
    this.geometry = this.makeGeometry();
    this.mesh = new Mesh({ geometry: this.geometry, shader: this.shader, texture });
    this.mesh.blendMode = 'multiply';
    this.mesh.visible = false;
  }

  get vertexCount(): number {
    return this.positions.length / 2;
  }

  /** Sizes the buffers for `vertices` and `indices`; a no-op when both are unchanged. Returns
   * whether the geometry was replaced (the caller then writes UVs, colours and indices anew). */
  allocate(vertices: number, indices: number): boolean {
    if (vertices === this.vertexCount && indices === this.indices.length) return false;
    this.positions = new Float32Array(vertices * 2);
    this.uvs = new Float32Array(vertices * 2);
    this.colors = new Uint32Array(vertices);
    this.indices = new Uint32Array(indices);
    const old = this.geometry;
    this.geometry = this.makeGeometry();
    this.mesh.geometry = this.geometry;
    this.mesh.visible = indices > 0;
    old.destroy();
    return true;
  }

  /** Uploads positions, all or only vertices [from, to) (a sub-range costs less to send). */
  uploadPositions(from = 0, to = this.vertexCount): void {
    if (to <= from) return;
    const b = this.geometry.getBuffer('aPosition');
    if (from === 0 && to === this.vertexCount) b.update();
    else b.update((to - from) * 8, from * 8);
  }

  uploadUVs(): void {
    this.geometry.getBuffer('aUV').update();
  }

  uploadColors(): void {
    this.geometry.getBuffer('aColor').update();
  }

  uploadIndices(): void {
    this.geometry.indexBuffer.update();
  }

  private makeGeometry(): Geometry {
    // A mesh with nothing to draw still needs a valid (degenerate) triangle.
    const empty = this.indices.length === 0;
    return new Geometry({
      attributes: {
        aPosition: { buffer: empty ? new Float32Array(6) : this.positions, format: 'float32x2' },
        aUV: { buffer: empty ? new Float32Array(6) : this.uvs, format: 'float32x2' },
        aColor: { buffer: empty ? new Uint32Array(3) : this.colors, format: 'unorm8x4' },
      },
      indexBuffer: empty ? new Uint32Array(3) : this.indices,
    });
  }
}
