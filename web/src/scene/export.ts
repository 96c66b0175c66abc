// Exports: the scene document, the result document, and the final poses as CSV (quaternion,
// translation, contact parameters, and for a toroidal moving surface the tool's centre and axis).
import { entryParameter, rotate } from '../motion/poses';
import type { ResultJson, SceneJson } from './types';
import { presetName, surfaceKind } from './user-surface';

/** Moving surfaces that are a solid of revolution about their own z axis through the origin. */
const TOOL_AXIS: ReadonlySet<string> = new Set(['cutter', 'torus', 'cylinder']);

// Shortest text that reads back as the same double; empty where there is no value.
const num = (x: number) => (Number.isFinite(x) ? String(x) : '');

/** The final level of a result as CSV, one row per pose (curve: per point). */
export function resultCsv(scene: SceneJson, result: ResultJson): string {
  const level = result.levels[result.levels.length - 1];
  const rows: string[] = [];
  if (result.mode === 'curve') {
    rows.push('index,s,u,v,x,y,z');
    const pts = level?.points ?? [];
    pts.forEach((p, i) => {
      const uv = level.uv?.[i] ?? [NaN, NaN];
      rows.push([i, entryParameter(i, pts.length, result.closed), ...uv, ...p].map(num).join(','));
    });
    return `${rows.join('\n')}\n`;
  }
  const poses = level?.poses ?? [];
  const glide = result.mode === 'glide';
  const tool = glide && scene.moving !== undefined && TOOL_AXIS.has(presetName(scene.moving) ?? '');
  const head = ['index', 's', 'qw', 'qx', 'qy', 'qz', 'tx', 'ty', 'tz'];
  if (glide) head.push('fixed_u', 'fixed_v', 'moving_u', 'moving_v');
  if (tool) head.push('centre_x', 'centre_y', 'centre_z', 'axis_x', 'axis_y', 'axis_z');
  rows.push(head.join(','));
  poses.forEach((p, i) => {
    const row: number[] = [i, entryParameter(i, poses.length, result.closed), ...p.q, ...p.t];
    if (glide) {
      const c = level.contacts?.[i];
      row.push(...(c ? [...c.fixed_uv, ...c.moving_uv] : [NaN, NaN, NaN, NaN]));
    }
    // The tool's centre is its frame's origin (R 0 + t = t), its axis the frame's z axis.
    if (tool) row.push(...p.t, ...rotate(p.q, [0, 0, 1]));
    rows.push(row.map(num).join(','));
  });
  return `${rows.join('\n')}\n`;
}

/** A pretty JSON document ending in a newline. */
export function jsonText(doc: unknown): string {
  return `${JSON.stringify(doc, null, 2)}\n`;
}

/** A file name from the scene's name or its mode and surfaces. */
export function baseName(scene: SceneJson): string {
  const name =
    scene.name ?? [scene.mode, ...[scene.moving, scene.fixed].map((x) => x && (presetName(x) ?? surfaceKind(x)))].filter(Boolean).join('-');
  return name.replace(/[^A-Za-z0-9._-]+/g, '-').replace(/^-+|-+$/g, '') || 'scene';
}

/** Offers text or binary data as a download (browser only). */
export function download(fileName: string, data: string | Blob | ArrayBuffer, type: string): void {
  const url = URL.createObjectURL(data instanceof Blob ? data : new Blob([data], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = fileName;
  a.style.display = 'none';
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
