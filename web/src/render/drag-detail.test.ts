// The coarser meshes of a gesture's frame in software rendering (drag-detail.ts): swapped in for
// the frame's draw, everything as it was once restored.
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { coarsen, type DetailSource } from './drag-detail';

const grid = (n: number) => new THREE.PlaneGeometry(1, 1, n, n);

function source(): DetailSource & { keyMeshes: THREE.Mesh[]; tool: THREE.Mesh } {
  const fine = grid(20);
  const coarse = grid(10);
  const lines = new THREE.LineSegments(new THREE.BufferGeometry());
  const body = grid(8);
  const bodyCoarse = grid(2);
  const keys = new THREE.Group();
  const keyMeshes = [0, 1].map(() => new THREE.Mesh(body));
  // A key pose's tool body has no coarser mesh: it stays.
  const tool = new THREE.Mesh(grid(3));
  for (const m of keyMeshes) {
    const g = new THREE.Group();
    g.add(m);
    keys.add(g);
  }
  keys.children[0].add(tool);
  return { fixed: { mesh: new THREE.Mesh(fine), lines: [lines] }, fixedCoarse: coarse, keys, body, bodyCoarse, keyMeshes, tool };
}

describe('coarsen', () => {
  it('draws the fixed surface and the key bodies from their coarse meshes, without grid lines, and restores them', () => {
    const s = source();
    const fine = s.fixed!.mesh.geometry;
    const toolGeometry = s.tool.geometry;
    const c = coarsen(s);
    expect(s.fixed!.mesh.geometry).toBe(s.fixedCoarse);
    expect(s.fixed!.lines[0].visible).toBe(false);
    for (const m of s.keyMeshes) expect(m.geometry).toBe(s.bodyCoarse);
    expect(s.tool.geometry).toBe(toolGeometry);
    // 20x20 -> 10x10 quads (800 -> 200 triangles), two bodies 8x8 -> 2x2 (128 -> 8 each).
    expect(c.triangles).toBe(600 + 2 * 120);
    c.restore();
    expect(s.fixed!.mesh.geometry).toBe(fine);
    expect(s.fixed!.lines[0].visible).toBe(true);
    for (const m of s.keyMeshes) expect(m.geometry).toBe(s.body);
  });

  it('leaves alone what has no coarser mesh, and grid lines hidden already', () => {
    const s = source();
    const fine = s.fixed!.mesh.geometry;
    s.fixed!.lines[0].visible = false;
    const c = coarsen({ ...s, fixedCoarse: fine, bodyCoarse: s.body });
    expect(c.triangles).toBe(0);
    expect(s.fixed!.mesh.geometry).toBe(fine);
    for (const m of s.keyMeshes) expect(m.geometry).toBe(s.body);
    c.restore();
    expect(s.fixed!.lines[0].visible).toBe(false);
    expect(coarsen({ ...s, fixed: null, body: null }).triangles).toBe(0);
  });
});
