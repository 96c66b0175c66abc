import { describe, expect, it } from 'vitest';
import { baseName, resultCsv } from './export';
import { defaultScene, toScene } from './state';
import type { ResultJson } from './types';

const half = Math.SQRT1_2;
const result = {
  format: 'glide-result/1',
  mode: 'glide',
  closed: false,
  levels: [
    {
      poses: [
        { q: [1, 0, 0, 0], t: [0, 0, 1] },
        { q: [half, half, 0, 0], t: [1, 2, 3] },
      ],
      contacts: [
        { fixed_uv: [0, 0], moving_uv: [0, -1.1] },
        { fixed_uv: [0.1, 0.2], moving_uv: [0.3, -1] },
      ],
      iterations: [],
    },
  ],
  stats: { time_ms: 1 },
} as unknown as ResultJson;

describe('CSV of the poses', () => {
  it('has the quaternion, translation, contact parameters, and the cutter’s centre and axis', () => {
    const csv = resultCsv(toScene(defaultScene()), result).trim().split('\n');
    expect(csv[0]).toBe('index,s,qw,qx,qy,qz,tx,ty,tz,fixed_u,fixed_v,moving_u,moving_v,centre_x,centre_y,centre_z,axis_x,axis_y,axis_z');
    expect(csv[1]).toBe('0,0,1,0,0,0,0,0,1,0,0,0,-1.1,0,0,1,0,0,1');
    const row = csv[2].split(',').map(Number);
    expect(row.slice(0, 2)).toEqual([1, 1]);
    expect(row.slice(13, 16)).toEqual([1, 2, 3]);
    // A quarter turn about x takes the tool axis z to -y.
    expect(row[16]).toBeCloseTo(0, 15);
    expect(row[17]).toBeCloseTo(-1, 15);
    expect(row[18]).toBeCloseTo(0, 15);
  });

  it('a sphere has no tool axis; a curve lists its points', () => {
    const scene = { ...toScene(defaultScene()), moving: { preset: 'sphere' as const } };
    expect(resultCsv(scene, result).split('\n')[0]).toBe('index,s,qw,qx,qy,qz,tx,ty,tz,fixed_u,fixed_v,moving_u,moving_v');
    const curve = {
      ...result,
      mode: 'curve',
      levels: [
        {
          points: [
            [0, 0, 0],
            [1, 1, 1],
          ],
          uv: [
            [0, 0],
            [0.5, 0.5],
          ],
          iterations: [],
        },
      ],
    } as unknown as ResultJson;
    expect(resultCsv(scene, curve)).toBe('index,s,u,v,x,y,z\n0,0,0,0,0,0,0\n1,1,0.5,0.5,1,1,1\n');
  });

  it('file names from the scene', () => {
    expect(baseName(toScene(defaultScene()))).toBe('glide-cutter-wave');
    expect(baseName({ ...toScene(defaultScene()), name: 'Course 3: the / cutter' })).toBe('Course-3-the-cutter');
  });
});
