// Writes web/pkg/solver-facts.json from the built WebAssembly: what the app takes from the
// solver instead of keeping copies (the scene format's defaults and limits, the pole margin,
// and the gripper example that motion mode starts from). Run by scripts/bootstrap.sh after
// each wasm build; the app imports the file at build time.
import { readFileSync, writeFileSync } from 'node:fs';
import * as wasm from '../web/pkg/glide_wasm.js';

const pkg = new URL('../web/pkg/', import.meta.url);
wasm.initSync({ module: readFileSync(new URL('glide_wasm_bg.wasm', pkg)) });
const out = { facts: wasm.facts(), gripper: JSON.parse(wasm.example('gripper-open')) };
writeFileSync(new URL('solver-facts.json', pkg), `${JSON.stringify(out, null, 2)}\n`);
