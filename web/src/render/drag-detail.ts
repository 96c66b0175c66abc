// The coarser meshes a gesture's frames draw in software rendering. There the GPU process's
// time per frame grows with the triangles drawn (SwiftShader sets up every one on the CPU) and
// hardly with the pixels (docs/benchmarks/web.md): so while a gesture runs the fixed surface is
// drawn from its coarse tessellation (the one drags are raycast against) without its grid lines,
// and the bodies at the key poses from the faint copies' mesh. Each frame swaps them in just
// for its draw and back at once, so that nothing else (a still frame, a snapshot, an export, a
// ray cast) ever sees them.
import * as THREE from 'three';
import type { SceneContent } from './content';

/** The fine and coarse meshes of what a gesture's frame draws coarser. */
export interface DetailSource {
  /** The fixed surface's drawn mesh and its grid lines, or null (none, or a ground grid). */
  fixed: { mesh: THREE.Mesh; lines: THREE.Object3D[] } | null;
  /** The fixed surface's coarser tessellation, or null (none coarser). */
  fixedCoarse: THREE.BufferGeometry | null;
  /** What holds the bodies at the key poses. */
  keys: THREE.Object3D;
  /** The body's solid mesh (as drawn at the key poses) and its faint copies' mesh (may be the same). */
  body: THREE.BufferGeometry | null;
  bodyCoarse: THREE.BufferGeometry | null;
}

/** What one swap changed, to be put back. */
interface Swap {
  mesh: THREE.Mesh;
  geometry: THREE.BufferGeometry;
}

/**
 * Swaps the coarse meshes of `s` into the scene and hides the fixed surface's grid lines;
 * returns what puts everything back. Meshes without a coarser one stay as they are.
 */
export function coarsen(s: DetailSource): { triangles: number; restore: () => void } {
  const swaps: Swap[] = [];
  const hidden: THREE.Object3D[] = [];
  let triangles = 0;
  const swap = (mesh: THREE.Mesh, to: THREE.BufferGeometry) => {
    triangles += trianglesOf(mesh.geometry) - trianglesOf(to);
    swaps.push({ mesh, geometry: mesh.geometry });
    mesh.geometry = to;
  };
  if (s.fixed && s.fixedCoarse && s.fixedCoarse !== s.fixed.mesh.geometry) {
    swap(s.fixed.mesh, s.fixedCoarse);
    // The fine grid lines would cut through the coarser surface's chords.
    for (const l of s.fixed.lines) {
      if (!l.visible) continue;
      l.visible = false;
      hidden.push(l);
    }
  }
  const { body, bodyCoarse } = s;
  if (body && bodyCoarse && body !== bodyCoarse) {
    s.keys.traverse((o) => {
      if (o instanceof THREE.Mesh && o.geometry === body) swap(o, bodyCoarse);
    });
  }
  return {
    triangles,
    restore: () => {
      for (const { mesh, geometry } of swaps) mesh.geometry = geometry;
      for (const l of hidden) l.visible = true;
    },
  };
}

/** The triangles a geometry draws. */
function trianglesOf(g: THREE.BufferGeometry): number {
  return (g.index?.count ?? g.getAttribute('position')?.count ?? 0) / 3;
}

/** The meshes of `content` that a gesture's frame draws coarser. */
export function detailOf(content: SceneContent): DetailSource {
  const fixed = content.fixedGroup.getObjectByName('fixed');
  const pick = content.pickMesh;
  return {
    fixed:
      fixed instanceof THREE.Mesh
        ? { mesh: fixed, lines: content.fixedGroup.children.filter((c) => c instanceof THREE.LineSegments) }
        : null,
    fixedCoarse: pick && pick !== fixed ? pick.geometry : null,
    keys: content.keyGroup,
    body: content.bodyGeometry,
    bodyCoarse: content.bodyFaintGeometry,
  };
}

/** Runs `draw` with the coarse meshes of `content` swapped in (none where `content` is null), put back even if it throws; returns the triangles they saved. */
export function drawCoarser(content: SceneContent | null, draw: () => void): number {
  const coarse = content ? coarsen(detailOf(content)) : null;
  try {
    draw();
  } finally {
    coarse?.restore();
  }
  return coarse?.triangles ?? 0;
}
