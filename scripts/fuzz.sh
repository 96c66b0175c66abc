#!/usr/bin/env bash
# Runs every fuzz target for a bounded time (docs/testing.md, Fuzzing). The targets are the
# modules of wasm/crates/glide-fuzz (the same functions are the [[bin]]s of the cargo-fuzz crate
# wasm/fuzz), each started from its committed seeds (wasm/fuzz/seeds/NAME/ and the folders in
# seeds/NAME.dirs) with the dictionary NAME.dict where there is one. A crash, a panic or a hang
# fails the run and names (and saves) the input that did it.
#
# With --libfuzzer the same targets run under libFuzzer with coverage feedback: the cargo-fuzz
# crate built on the stable toolchain (no sanitizer, so no nightly and no cargo-fuzz needed; a C++
# compiler builds libFuzzer itself), two targets at a time. Without it the stable harness runs them
# (no C++ compiler needed). The test command uses libFuzzer where a C++ compiler exists.
#
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET]              (default 3, or GLIDE_FUZZ_SECONDS)
#        scripts/fuzz.sh --libfuzzer [SECONDS_PER_TARGET]  (default 3; builds first if needed)
#        scripts/fuzz.sh --libfuzzer-build                 (only the build, e.g. in the background)
#        scripts/fuzz.sh --libfuzzer-available             (exit 0 if --libfuzzer can build here)
set -euo pipefail
cd "$(dirname "$0")/.."

say() { printf '[fuzz] %s\n' "$*"; }

cxx() { command -v "${CXX:-c++}" >/dev/null 2>&1 || command -v g++ >/dev/null 2>&1 || command -v clang++ >/dev/null 2>&1; }

if [ "${1:-}" = "--libfuzzer-available" ]; then
  cxx
  exit $?
fi

if [ "${1:-}" != "--libfuzzer" ] && [ "${1:-}" != "--libfuzzer-build" ]; then
  seconds="${1:-${GLIDE_FUZZ_SECONDS:-3}}"
  say "the stable harness: every target's seeds, then random mutations for $seconds s each"
  # The workspace's build of the test command (`-p glide-fuzz` alone would unify features
  # differently and rebuild); only the targets' tests run, and only their lines are shown (the
  # test command's summary counts the workspace's tests once).
  if GLIDE_FUZZ_SECONDS=$seconds cargo test --manifest-path wasm/Cargo.toml --workspace \
    --profile ci --test it -- --nocapture targets:: >"${TMPDIR:-/tmp}/glide-fuzz.log" 2>&1; then
    grep -E '^\[fuzz\]' "${TMPDIR:-/tmp}/glide-fuzz.log"
    say "every target ok"
  else
    grep -vE '^ +[0-9]+: |^ +at ' "${TMPDIR:-/tmp}/glide-fuzz.log" | tail -40
    say "FAILED (the whole log: ${TMPDIR:-/tmp}/glide-fuzz.log)"
    exit 1
  fi
  exit 0
fi
seconds="${2:-${GLIDE_FUZZ_SECONDS:-3}}"

cxx || { say "FAILED: no C++ compiler to build libFuzzer (the stable harness needs none: scripts/fuzz.sh)"; exit 1; }
start=$(date +%s)
cd wasm/fuzz
# The targets are the [[bin]]s of the cargo-fuzz crate (a test checks they match glide-fuzz's modules).
mapfile -t targets < <(awk '/^\[\[bin\]\]/ {bin = 1; next} bin && /^name *=/ {gsub(/[" ]/, ""); sub(/^name=/, ""); print; bin = 0}' Cargo.toml)
[ "${#targets[@]}" -gt 0 ] || { say "FAILED: no fuzz targets in wasm/fuzz/Cargo.toml"; exit 1; }
host=$(rustc -vV | sed -n 's/^host: //p')
say "building ${#targets[@]} targets (${targets[*]}) with coverage instrumentation for $host, if changed"
# cargo-fuzz's instrumentation without a sanitizer (the code is safe Rust), which stable rustc
# accepts. The explicit --target keeps build scripts and proc macros uninstrumented.
export RUSTFLAGS="-Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4 \
-Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table \
-Cllvm-args=-sanitizer-coverage-trace-compares --cfg fuzzing"
cargo build --profile fuzz --target "$host" --bins --quiet
bin="target/$host/fuzz"
built=$(date +%s)
if [ "$1" = "--libfuzzer-build" ]; then
  say "built in $((built - start)) s: wasm/fuzz/$bin/"
  exit 0
fi

# Runs target $1 for $seconds from its corpus and seeds; prints one line; fails on a crash or hang.
run_target() {
  local t=$1 work="corpus/$1" log="artifacts/$1/last-run.log" seeds=() flags runs
  mkdir -p "$work" "artifacts/$t"
  [ -d "seeds/$t" ] && seeds+=("seeds/$t")
  if [ -f "seeds/$t.dirs" ]; then
    # A line's second word (a file-name suffix) filters only in the stable harness.
    while read -r d _; do [ -n "$d" ] && seeds+=("$d"); done <"seeds/$t.dirs"
  fi
  flags=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
    -artifact_prefix="artifacts/$t/")
  [ -f "$t.dict" ] && flags+=(-dict="$t.dict")
  if "$bin/$t" "${flags[@]}" "$work" "${seeds[@]}" >"$log" 2>&1; then
    runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo "?")
    say "$t: ok, $runs runs in $seconds s"
  else
    say "$t: FAILED; the end of its log (wasm/fuzz/$log):"
    grep -vE '^ +[0-9]+: |^ +at ' "$log" | tail -25
    say "reproduce: cd wasm/fuzz && $bin/$t artifacts/$t/<crash- or timeout- file>"
    return 1
  fi
}

# Two targets at a time (the machine's two cores); each job's line is printed as it ends.
failed=()
declare -A job
for t in "${targets[@]}"; do
  run_target "$t" &
  job[$!]=$t
  while [ "$(jobs -rp | wc -l)" -ge 2 ]; do
    wait -n -p done_pid || failed+=("${job[$done_pid]}")
  done
done
while [ "$(jobs -rp | wc -l)" -gt 0 ]; do
  wait -n -p done_pid || failed+=("${job[$done_pid]}")
done
end=$(date +%s)
say "${#targets[@]} targets in $((end - start)) s (building $((built - start)) s, running $((end - built)) s)"
if [ "${#failed[@]}" -gt 0 ]; then
  say "FAILED: ${failed[*]}"
  exit 1
fi
