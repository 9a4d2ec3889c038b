// The PixiJS pieces the renderer uses, imported from their own modules rather than the package's
// index: the index also registers what this app never uses (the asset loader and spritesheets,
// masks, video sources: rendering/init and spritesheet/init), all of it in the first frame's
// JavaScript. The renderer and its stage are pixi_renderer.ts and pixi_app.ts, which list the
// systems and render pipes the view uses. `pixi.js/lib/*` is an alias of the package's lib folder
// (scripts/pixi_lib_alias.mjs); types come from the index as usual.
export { Rectangle } from 'pixi.js/lib/maths/shapes/Rectangle';
export { GlProgram } from 'pixi.js/lib/rendering/renderers/gl/shader/GlProgram';
export { Geometry } from 'pixi.js/lib/rendering/renderers/shared/geometry/Geometry';
export { Shader } from 'pixi.js/lib/rendering/renderers/shared/shader/Shader';
export { UniformGroup } from 'pixi.js/lib/rendering/renderers/shared/shader/UniformGroup';
export { RenderTexture } from 'pixi.js/lib/rendering/renderers/shared/texture/RenderTexture';
export { CanvasSource } from 'pixi.js/lib/rendering/renderers/shared/texture/sources/CanvasSource';
export { ImageSource } from 'pixi.js/lib/rendering/renderers/shared/texture/sources/ImageSource';
export { Texture } from 'pixi.js/lib/rendering/renderers/shared/texture/Texture';
export { Container } from 'pixi.js/lib/scene/container/Container';
export { Mesh } from 'pixi.js/lib/scene/mesh/shared/Mesh';
export { Particle } from 'pixi.js/lib/scene/particle-container/shared/Particle';
export { ParticleContainer } from 'pixi.js/lib/scene/particle-container/shared/ParticleContainer';
export { Sprite } from 'pixi.js/lib/scene/sprite/Sprite';
export { isWebGLSupported } from 'pixi.js/lib/utils/browser/isWebGLSupported';
