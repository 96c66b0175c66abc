#!/usr/bin/env bash
# Runs every test: the Rust workspace, the TypeScript type check, the web unit tests and the
# Playwright end-to-end tests (dev server and production build) in headless Chromium.
set -euo pipefail
cd "$(dirname "$0")/.."
step() { printf '\n\033[1m[test] %s\033[0m\n' "$*"; }
step "cargo test (Rust workspace)"
cargo test --manifest-path wasm/Cargo.toml --workspace --release
step "TypeScript type check"
npx tsc --noEmit
step "web unit tests (vitest)"
npx vitest run
step "end-to-end tests (Playwright, headless Chromium)"
npx playwright test
