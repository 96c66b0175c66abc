// Loads the built wasm package (web/pkg, made by `scripts/bootstrap.sh`) in Node for unit tests.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import * as wasm from '../../pkg/glide_wasm.js';

let loaded = false;

export function loadWasm(): typeof wasm {
  if (!loaded) {
    const path = fileURLToPath(new URL('../../pkg/glide_wasm_bg.wasm', import.meta.url));
    wasm.initSync({ module: readFileSync(path) });
    loaded = true;
  }
  return wasm;
}
