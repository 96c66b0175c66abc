// Where a surface of one's own starts from when it is chosen in a surface menu: the surface
// of one of the solver's example scenes (the app keeps no definitions of its own).
import type { SurfaceKind } from './user-surface';

export interface Starter {
  /** The solver's example scene... */
  example: string;
  /** ...and which of its surfaces. */
  field: 'fixed' | 'moving';
}

export const STARTERS: Record<Exclude<SurfaceKind, 'preset'>, Record<'fixed' | 'moving', Starter>> = {
  formula: { fixed: { example: 'cutter-saddle-bump', field: 'fixed' }, moving: { example: 'formula-body-on-plane', field: 'moving' } },
  bspline: { fixed: { example: 'cutter-blade-flank', field: 'fixed' }, moving: { example: 'cutter-blade-flank', field: 'fixed' } },
};
