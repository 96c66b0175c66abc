// Pictures of the view at an exact pixel size (3840 x 2160 for slides, say), drawn off screen by
// a renderer of their own over the same scene and camera: the canvas on screen never changes
// size, so nothing flickers and the interaction goes on undisturbed.
import * as THREE from 'three';
import type { LineMaterial } from 'three/addons/lines/LineMaterial.js';

/** Largest side of a snapshot, in pixels (a 8K frame; WebGL implementations allow at least this). */
export const MAX_SNAPSHOT_SIDE = 8192;

export interface SnapshotSize {
  width: number;
  height: number;
}

/** The size asked for, or an error naming the field and the reason. */
export function checkSnapshotSize(size: unknown): SnapshotSize {
  if (typeof size !== 'object' || size === null) throw new Error('snapshot: expects {width, height} in pixels');
  const s = size as Record<string, unknown>;
  for (const k of ['width', 'height'] as const) {
    const v = s[k];
    if (typeof v !== 'number' || !Number.isInteger(v) || v < 1 || v > MAX_SNAPSHOT_SIDE) {
      throw new Error(`snapshot: ${k} must be a whole number of pixels from 1 to ${MAX_SNAPSHOT_SIDE}, got ${JSON.stringify(v)}`);
    }
  }
  return { width: s.width as number, height: s.height as number };
}

export interface SnapshotScene {
  scene: THREE.Scene;
  camera: THREE.PerspectiveCamera;
  /** The on-screen renderer, whose tone mapping the picture keeps. */
  renderer: THREE.WebGLRenderer;
  /** Fat lines, whose widths are in pixels: scaled with the picture's height. */
  lines: LineMaterial[];
  /** The on-screen drawing's height in pixels. */
  viewHeight: number;
}

/** A PNG of `view` at exactly `size`, seen from its camera (its principal point centred). */
export async function snapshot(view: SnapshotScene, size: SnapshotSize): Promise<Blob> {
  const { width, height } = size;
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  try {
    const gl = renderer.getContext();
    const max = Math.min(gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) as number, renderer.capabilities.maxTextureSize);
    if (width > max || height > max) throw new Error(`snapshot: this browser draws at most ${max} pixels a side`);
    renderer.setPixelRatio(1);
    renderer.setSize(width, height, false);
    renderer.toneMapping = view.renderer.toneMapping;
    renderer.toneMappingExposure = view.renderer.toneMappingExposure;
    const camera = view.camera.clone();
    camera.clearViewOffset();
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
    const scale = height / Math.max(1, view.viewHeight);
    const saved = view.lines.map((m) => ({ m, width: m.linewidth, resolution: m.resolution.clone() }));
    for (const { m } of saved) {
      m.linewidth *= scale;
      m.resolution.set(width, height);
    }
    try {
      renderer.render(view.scene, camera);
    } finally {
      for (const s of saved) {
        s.m.linewidth = s.width;
        s.m.resolution.copy(s.resolution);
      }
    }
    const blob = await new Promise<Blob | null>((resolve) => canvas.toBlob(resolve, 'image/png'));
    if (!blob) throw new Error('snapshot: the browser could not encode the picture');
    return blob;
  } finally {
    renderer.dispose();
    renderer.forceContextLoss();
  }
}
