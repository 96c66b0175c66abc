// Frames drawn at a reduced resolution and scaled up to the canvas, for software WebGL during a
// gesture: there a frame costs in proportion to its pixels. The canvas keeps its size (resizing
// it stalls the page until the GPU process has caught up); the scene goes into a smaller
// target, and an output pass (tone mapping, sRGB) stretches it over the canvas.
import * as THREE from 'three';
import { OutputPass } from 'three/addons/postprocessing/OutputPass.js';

export class ReducedResolution {
  private readonly target = new THREE.WebGLRenderTarget(1, 1, { type: THREE.HalfFloatType, depthBuffer: true });
  private readonly output = new OutputPass();

  constructor() {
    this.output.renderToScreen = true;
  }

  /**
   * Draws `scene` over the whole canvas from a target `scale` times its drawing-buffer size.
   * The renderer's viewport is left as the canvas.
   */
  render(renderer: THREE.WebGLRenderer, scene: THREE.Scene, camera: THREE.Camera, scale: number): void {
    this.fit(renderer, scale);
    const before = renderer.getRenderTarget();
    renderer.setRenderTarget(this.target);
    renderer.render(scene, camera);
    this.output.render(renderer, null as never, this.target, 0, false);
    renderer.setRenderTarget(before);
  }

  /** Sizes the target for the canvas as it is now; false if it already fits. */
  private fit(renderer: THREE.WebGLRenderer, scale: number): boolean {
    const size = renderer.getDrawingBufferSize(new THREE.Vector2());
    const w = Math.max(1, Math.round(size.x * scale));
    const h = Math.max(1, Math.round(size.y * scale));
    if (this.target.width === w && this.target.height === h) return false;
    this.target.setSize(w, h);
    return true;
  }

  /**
   * Allocates the target for the canvas' size now (after a resize, say) rather than in the first
   * frame of a gesture: the first use of a new framebuffer waits for the GPU process to catch up
   * (a synchronous completeness check), which in software rendering can take 100 ms.
   */
  prepare(renderer: THREE.WebGLRenderer, scale: number): void {
    if (!this.fit(renderer, scale)) return;
    const before = renderer.getRenderTarget();
    renderer.setRenderTarget(this.target);
    renderer.clear();
    renderer.setRenderTarget(before);
  }

  /**
   * Compiles the scene's shader programs for this path (rendered into a target, three.js builds
   * them without tone mapping and sRGB output: other programs than the canvas'), so that the
   * first reduced frame does not stall the page for it (over 100 ms in software rendering).
   */
  compile(renderer: THREE.WebGLRenderer, scene: THREE.Scene, camera: THREE.Camera, scale: number): Promise<void> {
    this.prepare(renderer, scale);
    const before = renderer.getRenderTarget();
    renderer.setRenderTarget(this.target);
    // compileAsync takes the programs' parameters (this target among them) before it returns.
    const done = renderer.compileAsync(scene, camera);
    renderer.setRenderTarget(before);
    return done.then(() => {});
  }

  dispose(): void {
    this.target.dispose();
    this.output.dispose();
  }
}
