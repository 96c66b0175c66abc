// The scene and result documents of the scene format, version 1 (`glide-scene/1`,
// `glide-result/1`), as TypeScript types. The solver validates; these only describe.

export const PRESET_NAMES = ['plane', 'wave', 'hypar', 'ellipsoid', 'sphere', 'cylinder', 'torus', 'cutter', 'moebius'] as const;
export type PresetName = (typeof PRESET_NAMES)[number];

export const MODES = ['glide', 'motion', 'curve'] as const;
export type Mode = (typeof MODES)[number];

export type Vec2 = [number, number];
export type Vec3 = [number, number, number];
export type Quat = [number, number, number, number];

export interface PresetSurfaceJson {
  preset: PresetName;
  params?: Record<string, number>;
}

/** A formula surface (surfaces.md, "Formula"): x, y, z in u, v and the named parameters. */
export interface FormulaSurfaceJson {
  formula: { x: string; y: string; z: string };
  params?: Record<string, number>;
  u: Vec2;
  v: Vec2;
  periodic?: [boolean, boolean];
  /** Absent: so that `surface.preset` reads as undefined on a surface of one's own. */
  preset?: undefined;
}

/** A B-spline / NURBS patch (surfaces.md, "B-spline / NURBS patch"). */
export interface BSplineSurfaceJson {
  bspline: {
    degree: [number, number];
    knots_u: number[];
    knots_v: number[];
    control: Vec3[][];
    weights?: number[][];
  };
  preset?: undefined;
}

export type SurfaceJson = PresetSurfaceJson | FormulaSurfaceJson | BSplineSurfaceJson;

/** `x -> R(q) x + t`, q = [w, x, y, z]. */
export interface PoseJson {
  q: Quat;
  t: Vec3;
}

export interface ContactPoseJson {
  fixed_uv: Vec2;
  moving_uv: Vec2;
  angle: number;
}

export interface SceneJson {
  format: 'glide-scene/1';
  mode: Mode;
  closed: boolean;
  steps: number;
  max_iterations: number;
  tolerance: number;
  /** The curve's surface, the glide's Psi; a rigid-body motion needs none. */
  fixed?: SurfaceJson;
  moving?: SurfaceJson;
  points?: Vec2[];
  poses?: PoseJson[];
  features?: Vec3[];
  contacts?: ContactPoseJson[];
  name?: string;
  /** Extensions of this solver (README, "Extensions"). */
  method?: 'tangential' | 'parameter_domain';
  feature_points?: 'given' | 'inertia';
  constrained_from_step?: number;
  time_budget_ms?: number;
}

export interface LevelJson {
  points?: Vec3[];
  uv?: Vec2[];
  poses?: PoseJson[];
  contacts?: { fixed_uv: Vec2; moving_uv: Vec2 }[];
  iterations: number[];
  converged?: boolean;
  energy?: number;
  /** Solver time from the start of the solve to the end of this level. */
  time_ms?: number;
}

export interface ResultJson {
  format: 'glide-result/1';
  mode: Mode;
  closed: boolean;
  levels: LevelJson[];
  stats: {
    time_ms: number;
    max_contact_gap?: number;
    max_normal_angle?: number;
    converged?: boolean;
    energy?: number;
    budget_exceeded?: boolean;
    notes?: string[];
  };
}

/** One parameter's range, as the wasm `surface_domain` reports it. */
export type ParamRangeJson = { kind: 'bounded'; min: number; max: number; open: boolean } | { kind: 'periodic'; period: number };

export interface DomainJson {
  u: ParamRangeJson;
  v: ParamRangeJson;
  seam: 'none' | 'moebius_flip' | 'pole_reflection';
}
