// The wasm API on the solver's corpus: every bad input of the scene format gets its exact
// error (field path and reason) from `validate` and `solve`; the good seeds solve.
import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { loadWasm } from '../testing/load-wasm';

const dir = new URL('../../../wasm/crates/glide-solver/tests/corpus/', import.meta.url);
const read = (file: string) => readFileSync(new URL(file, dir), 'utf8');
const expected: { file: string; path: string; reason: string }[] = JSON.parse(read('expected-errors.json'));

describe('the wasm API on the corpus of the scene format', () => {
  const wasm = loadWasm();

  it('covers every bad corpus file', () => {
    const bad = readdirSync(dir)
      .filter((f) => f.startsWith('bad-'))
      .sort();
    expect(expected.map((e) => e.file).sort()).toEqual(bad);
  });

  it.each(expected)('$file: $path', ({ file, path, reason }) => {
    const text = read(file);
    expect(wasm.validate(text)).toBe(`${path}: ${reason}`);
    expect(() => wasm.solve(text)).toThrow(`${path}: ${reason}`);
  });

  it.each(readdirSync(dir).filter((f) => f.startsWith('good-')))('%s solves', (file) => {
    const text = read(file);
    expect(wasm.validate(text)).toBeUndefined();
    const result = JSON.parse(wasm.solve(text));
    expect(result.format).toBe('glide-result/1');
    expect(result.levels.length).toBe((JSON.parse(text).steps ?? 4) + 1);
  });
});
