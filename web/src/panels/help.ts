// What every control and every diagnostics column means, one line each with the paper's symbol
// or equation (Hofer, Pottmann & Ravani: Alg. 1 curves, Alg. 2 motions, Alg. 3 gliding
// motions); shown as a tooltip and read out as the control's `aria-description`.

/** Help of the panel's controls, by their `data-testid`. */
export const CONTROL_HELP: Readonly<Record<string, string>> = {
  mode: 'What is designed: a curve on a surface (Alg. 1), a rigid-body motion (Alg. 2) or a gliding motion of Φ on Ψ (Alg. 3)',
  example: "One of the solver's example scenes, after the paper's figures and tables; its caption says what to look at",
  'fixed-preset': 'The fixed surface Ψ(u, v) that the moving surface glides on (for a curve: the surface it lies on)',
  'moving-preset': 'The moving surface Φ(u′, v′), kept in point contact with Ψ along the whole motion',
  steps: 'S: subdivision steps; each doubles the entries, N = 2^S (N₀ − 1) + 1 open, 2^S N₀ closed',
  'max-iterations': 'M: the most optimisation steps per subdivision level (each step solves the linearised problem once)',
  tolerance: 'T: the threshold that ends a level’s optimisation (the change of F₂ for a curve, the squared feature-point moves, eq. 28)',
  closed: 'Closed: the last entry joins the first (second differences taken cyclically)',
  'key-u': 'u: the parameter u of the contact point on the fixed surface Ψ(u, v)',
  'key-v': 'v: the parameter v of the contact point on the fixed surface Ψ(u, v)',
  'key-angle': 'θ: the key pose’s turn about the common normal n at the contact point',
  'key-moving-u': 'u′: where Φ touches, its parameter u′ on Φ(u′, v′) (a cutter: the angle round its axis)',
  'key-moving-v': 'v′: where Φ touches, its parameter v′ on Φ(u′, v′) (a cutter: the latitude on its corner, −π/2 at the tip)',
  'key-tx': 't_x: the x component of the key pose’s translation t in x ↦ R(q) x + t',
  'key-ty': 't_y: the y component of the key pose’s translation t in x ↦ R(q) x + t',
  'key-tz': 't_z: the z component of the key pose’s translation t in x ↦ R(q) x + t',
  'key-rx': 'R(q): the key pose’s rotation, its turn about x (Euler angles x, y, z, in degrees)',
  'key-ry': 'R(q): the key pose’s rotation, its turn about y (Euler angles x, y, z, in degrees)',
  'key-rz': 'R(q): the key pose’s rotation, its turn about z (Euler angles x, y, z, in degrees)',
  level: 'l: the subdivision level (0 … S) whose computed poses are drawn faint, as in Fig. 10 a–d',
  'show-faint': 'Draw the computed poses (or points) of the level shown',
  'show-curve': 'Draw the contact curve on Ψ (and on Φ in the inset, Fig. 11), or the curve itself',
  'show-paths': 'Draw the path of the tool centre (glide) or of the feature points (motion)',
  'show-inset': 'Show the moving surface Φ in its own frame with the contact curve it traces (Fig. 11)',
  'frame-all': 'Point the camera at the whole scene (key F)',
  timing:
    'The key times t_i: uniform (t_i = i), chord (steps as long as the distance between the keys), centripetal (the square root of it), or custom (as typed or dragged on the timeline)',
  'key-time-value':
    't_i: the selected key’s time; the motion reaches that key then (custom timing; it must lie between its neighbours’ times)',
  'key-time': 'The key’s time on the timeline: drag it to change it (never past a neighbour), click to select the key',
  'period-end-value':
    't_N₀: a closed motion’s period end, when it is back at key 1 (the period is t_N₀ − t₀; custom timing; it must come after the last key’s time)',
  approximate:
    'λ: approximate the keys with this stiffness instead of interpolating them (logarithmic; at the right end: interpolate); small λ smooths more, large λ holds the keys',
  pin: 'Pin: this key is interpolated exactly while the others are approximated',
  'tool-units':
    'The unit of every coordinate of the scene, written into the APT and CL exports (UNITS/MM or UNITS/INCHES); another unit asks whether to convert the scene or keep the numbers',
  'tool-part-size':
    'The fixed surface’s size, its largest side, in the scene’s units: the part scaled about the origin (its `scale`), the key contacts where they were',
  'tool-diameter': 'D = 2 (R + r): the cutter’s diameter; the moving torus gets R = D / 2 − r',
  'tool-corner-radius': 'r: the corner radius, the torus’s tube radius; it must not exceed D / 2',
  'tool-stickout': 'L: the tool’s length out of the holder, from the tip (CL point) up; the shank ends at z = L − r',
  'tool-shank-diameter': 'd_s: the shank’s diameter, a cylinder above the torus checked for collision with Ψ',
  'tool-holder-diameter': 'd_h: the holder’s diameter, a cylinder above the shank (0 with length 0: no holder)',
  'tool-holder-length': 'L_h: the holder’s length above the stickout (0 with diameter 0: no holder)',
  avoid:
    'Avoid collisions: the inserted poses tilt and turn (their contact slides, Alg. 3) so that the shank and holder keep the clearance from Ψ and the whole tool from the obstacles; the key poses are kept unless they may tilt',
  'avoid-keys':
    'Key poses may tilt: a key pose that collides changes its contact on the tool and its angle (never its contact point on Ψ) to the nearest pose that keeps the clearance; clear keys stay as given',
  clearance: 'c ≥ 0: the distance the tool’s parts above the cutting end keep from Ψ, and the whole tool from every obstacle (scene units)',
  'obstacle-add-sphere':
    'Add a ball obstacle in the middle of the key poses (drag it in the view to move it); the motion keeps clear of it',
  'obstacle-add-box': 'Add an axis-aligned box obstacle in the middle of the key poses (drag it in the view to move it)',
  'obstacle-edit': 'The obstacle whose size the fields below edit (a new obstacle is chosen when added)',
  'obstacle-radius': 'r > 0: the sphere’s radius about its centre (scene units); the motion keeps the clearance c outside it',
  ...Object.fromEntries(
    (['min', 'max'] as const).flatMap((corner) =>
      (['x', 'y', 'z'] as const).map((axis) => [
        `obstacle-${corner}-${axis}`,
        `${corner}_${axis}: the box’s ${corner === 'min' ? 'lowest' : 'highest'} ${axis} (scene units; min ≤ max on each axis); the box is axis-aligned in the fixed frame`,
      ]),
    ),
  ),
};

/** Help of a surface editor's controls, by their test id without the `fixed-` / `moving-` prefix. */
const SURFACE_HELP: Readonly<Record<string, string>> = {
  'formula-x': 'x(u, v): the first coordinate of the surface point, an expression in u, v and the parameters',
  'formula-y': 'y(u, v): the second coordinate of the surface point, an expression in u, v and the parameters',
  'formula-z': 'z(u, v): the third coordinate of the surface point, an expression in u, v and the parameters',
  'formula-add-param': 'Type a new parameter’s name and press Enter: it starts at 1 and gets a slider',
  'formula-remove-param': 'Choose a parameter to remove it; refused, with the solver’s message, while an expression still uses it',
  'formula-u0': 'The start of the range of u',
  'formula-u1': 'The end of the range of u',
  'formula-v0': 'The start of the range of v',
  'formula-v1': 'The end of the range of v',
  'formula-periodic-u': 'Periodic in u: the surface closes up across the ends of u’s range (a seam, not an edge)',
  'formula-periodic-v': 'Periodic in v: the surface closes up across the ends of v’s range (a seam, not an edge)',
};

/** The help of a surface editor's control (`fixed-…` or `moving-…`), named parameters included. */
function surfaceHelp(id: string): string | undefined {
  const m = /^(fixed|moving)-(.+)$/.exec(id);
  if (!m) return undefined;
  const surface = m[1] === 'fixed' ? 'the fixed surface Ψ(u, v)' : 'the moving surface Φ(u′, v′)';
  const rest = m[2];
  if (rest.startsWith('formula-param-')) return `${rest.slice('formula-param-'.length)}: a named parameter of ${surface}’s formula`;
  if (rest.startsWith('param-')) return `${rest.slice('param-'.length)}: a size parameter of ${surface} (solved again as it moves)`;
  const text = SURFACE_HELP[rest];
  return text && `${text} (${surface})`;
}

/** Help of the diagnostics' level columns, by their heading. */
export const COLUMN_HELP: Readonly<Record<string, string>> = {
  level: 'l: the subdivision level (0: the input entries)',
  poses: 'N_l: the poses at this level',
  points: 'N_l: the points at this level',
  'rot.': 'Optimisation steps of the rotation phase: the angles θ only, eq. (37)',
  'constr.': 'Optimisation steps of the constrained phase: the Lagrange system (46)–(50), contact kept exact',
  steps: 'Optimisation steps at this level (Alg. 1 for a curve, Alg. 2 for a motion)',
  ms: 'The solver’s time from the start to the end of this level, in milliseconds',
  energy: 'F₂: the fairness energy, the sum of squared second differences of the points or feature-point paths',
};

/** Help of the diagnostics' summary rows, by their `data-testid`. */
export const STAT_HELP: Readonly<Record<string, string>> = {
  'stat-time': 'The solver’s time for the whole solve, in the worker',
  'stat-roundtrip': 'From sending the scene to the worker to having its answer back, in milliseconds',
  'stat-gap': 'max |Φ − Ψ|: the largest distance between the surfaces at the contact over the final poses (near 1e-16: exact)',
  'stat-angle': 'The largest angle between the normals of Φ and Ψ at the contact, in radians (near 1e-16: exact)',
  'stat-energy': 'F₂ of the final level: the sum of squared second differences',
  'stat-converged': 'Whether every level stopped below the tolerance T within M steps',
  'stat-budget': 'The scene’s time budget ran out, so the last levels were cut short',
  'stat-key-deviation':
    'Approximating: how far the motion passes from each key, the RMS distance of the feature points (a curve: of the point); 0 at a pinned key',
  'stat-energy-ratio': 'F₂ with avoid over F₂ of the same scene without it: the price of keeping clear (1: nothing to avoid)',
  'stat-clearance':
    'The smallest distance at a final pose of what keeps the clearance (shank and holder from Ψ, the tool from the obstacles)',
  'stat-moved': 'Final poses at which a clearance constraint was active: the poses the avoidance moved, drawn in their own shade',
};

/** Sets `text` as the tooltip of `el` and as the `aria-description` of what in it takes focus. */
export function describe(el: HTMLElement, text: string): void {
  el.title = text;
  const targets = el.matches('input, select, button, textarea, [tabindex]')
    ? [el]
    : [...el.querySelectorAll('input, select, button, textarea')];
  for (const t of targets.length > 0 ? targets : [el]) t.setAttribute('aria-description', text);
}

/** The help of the control with this test id, if it has one. */
export function describeControl(el: HTMLElement, id: string): void {
  const text = CONTROL_HELP[id] ?? surfaceHelp(id);
  if (text) describe(el, text);
}
