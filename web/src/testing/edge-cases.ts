// The solver's shared edge cases (wasm/crates/glide-solver/tests/corpus/edge-cases.json), read
// once for the unit tests (the wasm API) and the end-to-end tests (the app): each case is a
// scene with its documented answer, an error or a result with a convergence and notes.
import { readFileSync } from 'node:fs';

export interface EdgeCase {
  name: string;
  scene: unknown;
  /** The start of the solver's message for a refused scene. */
  error?: string;
  converged?: boolean;
  notes_contain?: string[];
}

const FILE = new URL('../../../wasm/crates/glide-solver/tests/corpus/edge-cases.json', import.meta.url);

export function loadEdgeCases(): EdgeCase[] {
  return JSON.parse(readFileSync(FILE, 'utf8')) as EdgeCase[];
}
