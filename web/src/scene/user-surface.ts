// User-defined surfaces (a formula or a B-spline / NURBS patch instead of a preset): what the
// app needs to draw one that arrives in a scene (an example, a link, an import). The solver
// validates, evaluates and tessellates them; nothing of their geometry is computed here.
import type { PresetInfo } from './presets';
import type { SurfaceJson } from './types';

/** Drawing resolution and grid lines of a user-defined surface (the wave's, the finest preset's). */
export const USER_SURFACE: PresetInfo = { label: 'your own surface', grid: [120, 120], lines: [10, 10], movingContact: [0, 0] };

/** Whether `s` is a formula or a B-spline patch rather than a preset. */
export function isUserSurface(s: SurfaceJson): boolean {
  return typeof (s as { preset?: unknown }).preset !== 'string';
}

/** A stable key of a user-defined surface for caches: its whole definition. */
export function userSurfaceKey(s: SurfaceJson): string {
  return JSON.stringify(s);
}
