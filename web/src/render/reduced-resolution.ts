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
    const size = renderer.getDrawingBufferSize(new THREE.Vector2());
    const w = Math.max(1, Math.round(size.x * scale));
    const h = Math.max(1, Math.round(size.y * scale));
    if (this.target.width !== w || this.target.height !== h) this.target.setSize(w, h);
    const before = renderer.getRenderTarget();
    renderer.setRenderTarget(this.target);
    renderer.render(scene, camera);
    this.output.render(renderer, null as never, this.target, 0, false);
    renderer.setRenderTarget(before);
  }

  dispose(): void {
    this.target.dispose();
    this.output.dispose();
  }
}
