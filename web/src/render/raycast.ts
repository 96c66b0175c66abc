// Fast ray casts against the drawn surfaces: a bounding-volume hierarchy (three-mesh-bvh) per
// geometry, so that picking on every pointer move and the labels' occlusion test each frame
// cost microseconds instead of a pass over every triangle.
import type * as THREE from 'three';
import { MeshBVH, acceleratedRaycast } from 'three-mesh-bvh';

/**
 * Makes `mesh`'s ray casts use a hierarchy over its geometry (built once per geometry, shared by
 * every mesh that draws it). `indirect` leaves the geometry's index as it is.
 */
export function accelerate<T extends THREE.Mesh>(mesh: T): T {
  const g = mesh.geometry as THREE.BufferGeometry & { boundsTree?: MeshBVH };
  if (!g.boundsTree) g.boundsTree = new MeshBVH(g, { indirect: true });
  mesh.raycast = acceleratedRaycast;
  return mesh;
}
