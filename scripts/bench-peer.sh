#!/usr/bin/env bash
# `npm run bench:peer`: the scaling benchmark against scipy (docs/benchmarks/scaling.md).
# Installs numpy and scipy into .venv-bench/ when missing, builds the release CLI and runs
# scripts/bench-peer.py; arguments go to it (default: `time`). Only this benchmark needs Python.
set -euo pipefail
cd "$(dirname "$0")/.."
venv=.venv-bench
if ! "$venv/bin/python" -c 'import numpy, scipy' 2>/dev/null; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet numpy scipy
fi
cargo build --quiet --release --manifest-path wasm/Cargo.toml --bin glide
if [ $# -eq 0 ]; then set -- time; fi
# Machine-specific OpenBLAS overrides would make numpy unrepresentative: use its defaults.
exec env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE "$venv/bin/python" scripts/bench-peer.py "$@" \
  --cli wasm/target/release/glide
