// What the solver owns and the app must not copy: the scene format's defaults (S, M, T), its
// limits (steps, fewest key entries open and closed), the margin computed parameters keep off
// a pole, the gripper example motion mode starts from, and the example scenes' names and
// descriptions (the example menu). Generated from the WebAssembly's
// `facts()` and `example()` by scripts/solver-facts.mjs (run by the bootstrap after each wasm
// build); the type is generated from the Rust struct.
import generated from '../../pkg/solver-facts.json';
import type { SolverFacts } from '../../pkg/glide_wasm.js';
import type { SceneJson } from './types';

export const SOLVER: SolverFacts = generated.facts;

/** The solver's example `gripper-open` (the paper's Fig. 7): its feature points and key poses. */
export const GRIPPER = generated.gripper as unknown as Required<Pick<SceneJson, 'features' | 'poses'>> & SceneJson;

/** One of the solver's example scenes: its id (`#example=ID`) and the name and description it carries. */
export interface ExampleEntry {
  id: string;
  name: string;
  description: string;
}

/** The solver's example scenes, in its order. */
export const EXAMPLES: readonly ExampleEntry[] = generated.examples;
