// What this view used of Pixi's Application, without its renderer auto-detection and ticker (the
// frame loop renders after each step): the renderer of pixi_renderer.ts, the stage, and resizing to
// a host element as Application's ResizePlugin does (on window resize, once per animation frame,
// the renderer takes the host's client size and the stage is drawn at once).
import type { WebGLOptions } from 'pixi.js/lib/rendering/renderers/gl/WebGLRenderer';
import type { Rectangle } from 'pixi.js/lib/maths/shapes/Rectangle';
import { Container } from 'pixi.js/lib/scene/container/Container';
import type { DestroyOptions } from 'pixi.js/lib/scene/container/destroyTypes';
import type { RendererDestroyOptions } from 'pixi.js/lib/rendering/renderers/shared/system/AbstractRenderer';
import { PixiRenderer } from './pixi_renderer';

export interface PixiAppOptions extends Partial<WebGLOptions> {
  /** The element whose client size the view takes. */
  resizeTo: HTMLElement;
}

export class PixiApp {
  readonly stage = new Container();
  readonly renderer = new PixiRenderer();
  private host: HTMLElement | null = null;
  private resizeId = 0;

  async init(options: PixiAppOptions): Promise<void> {
    const { resizeTo, ...rendererOptions } = options;
    await this.renderer.init(rendererOptions);
    this.host = resizeTo;
    globalThis.addEventListener('resize', this.queueResize);
    this.resize();
  }

  get canvas(): HTMLCanvasElement {
    return this.renderer.canvas;
  }

  get screen(): Rectangle {
    return this.renderer.screen;
  }

  render(): void {
    this.renderer.render({ container: this.stage });
  }

  /** Takes the host's size now and draws the stage. */
  resize(): void {
    if (!this.host) return;
    this.cancelResize();
    this.renderer.resize(this.host.clientWidth, this.host.clientHeight);
    this.render();
  }

  destroy(rendererOptions: RendererDestroyOptions, stageOptions: DestroyOptions): void {
    globalThis.removeEventListener('resize', this.queueResize);
    this.cancelResize();
    this.host = null;
    this.stage.destroy(stageOptions);
    this.renderer.destroy(rendererOptions);
  }

  private readonly queueResize = (): void => {
    if (!this.host) return;
    this.cancelResize();
    this.resizeId = requestAnimationFrame(() => this.resize());
  };

  private cancelResize(): void {
    if (this.resizeId) cancelAnimationFrame(this.resizeId);
    this.resizeId = 0;
  }
}
