#!/usr/bin/env bash
# Runs every test: the Rust workspace, the TypeScript lint gate and type check, the web unit tests and the
# Playwright end-to-end tests (production build; a subset also on the dev server) in headless Chromium, then
# prints one summary line with the counts of all suites.
set -euo pipefail
cd "$(dirname "$0")/.."
log=$(mktemp)
trap 'rm -f "$log"' EXIT
step() { printf '\n\033[1m[test] %s\033[0m\n' "$*"; }
run() { "$@" 2>&1 | tee -a "$log"; }
# --- Rust lint gates: rustfmt and clippy (warnings are errors) over the whole workspace ---
step "cargo fmt --check (Rust formatting)"
run cargo fmt --manifest-path wasm/Cargo.toml --all --check
run cargo fmt --manifest-path wasm/fuzz/Cargo.toml --check
step "cargo clippy (Rust lints, warnings are errors)"
run cargo clippy --manifest-path wasm/Cargo.toml --workspace --all-targets --release -- -D warnings
# --- end of the Rust lint gates ---
step "cargo test (Rust workspace)"
# The `ci` profile: release speed without LTO and one codegen unit (a quarter of the compile time).
run cargo test --manifest-path wasm/Cargo.toml --workspace --profile ci
# libFuzzer's instrumented build (its own target folder) runs in the background, at low priority,
# beside the TypeScript checks below, which leave a core free much of the time (docs/testing.md).
fuzz_build_log=$(mktemp)
trap 'rm -f "$log" "$fuzz_build_log"' EXIT
libfuzzer=0
if bash scripts/fuzz.sh --libfuzzer-available; then
  libfuzzer=1
  nice -n 19 bash scripts/fuzz.sh --libfuzzer-build >"$fuzz_build_log" 2>&1 &
  fuzz_build=$!
fi
# ---- lint gate (TypeScript): Biome's linter and formatter check over web/ and tests/ (biome.json) ----
step "TypeScript lint and format check (Biome)"
run npx biome ci --reporter=summary
step "TypeScript type check"
run npx tsc --noEmit
step "web unit tests (vitest)"
run npx vitest run
if [ "$libfuzzer" = 1 ]; then
  step "fuzzing (every fuzz target under libFuzzer, its seeds and 3 s of mutations each; docs/testing.md)"
  if ! wait "$fuzz_build"; then
    cat "$fuzz_build_log"
    echo "[fuzz] FAILED: libFuzzer's build of the fuzz targets"
    exit 1
  fi
  run cat "$fuzz_build_log"
  run bash scripts/fuzz.sh --libfuzzer 3
else
  step "fuzzing (every fuzz target, its seeds and 3 s of mutations each, stable harness: no C++ compiler for libFuzzer; docs/testing.md)"
  run bash scripts/fuzz.sh
fi
step "end-to-end tests (Playwright, headless Chromium)"
run npx playwright test
# Counts: cargo's "test result: ok. N passed; M failed", vitest's "Tests  N passed",
# Playwright's "N passed (..)".
plain=$(sed 's/\x1b\[[0-9;]*m//g' "$log")
rust=$(grep -oE 'test result: [a-zA-Z]+\. [0-9]+ passed; [0-9]+ failed' <<<"$plain" \
  | awk '{p += $4; f += $6} END {print p + 0, f + 0}')
vitest=$(grep -E '^ +Tests +[0-9]+ passed' <<<"$plain" | grep -oE '[0-9]+ passed' | head -1 | cut -d' ' -f1)
e2e=$(grep -E '^ +[0-9]+ passed \(' <<<"$plain" | tail -1 | grep -oE '[0-9]+' | head -1)
read -r rust_passed rust_failed <<<"$rust"
passed=$((rust_passed + ${vitest:-0} + ${e2e:-0}))
printf '\nsummary: %d passed, %d failed\n' "$passed" "$rust_failed"
