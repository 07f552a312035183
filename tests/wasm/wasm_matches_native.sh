#!/usr/bin/env bash
# The WebAssembly module against the native program: wasm_corpus writes 10,000+
# requests (checks of every section and level, readings, steps, practice) with the
# native responses, and compare_with_native.js replays them through the module,
# byte for byte; then compare_with_cli.js holds the module's check and steps to
# what the qtutor binary prints for a sheet's key.
#   wasm_matches_native.sh WASM_CORPUS QTUTOR_BINARY MODULE.js
# Exit status 77 (skipped) when the module was not built for want of em++, except
# in CI (CI set), where that fails.
set -euo pipefail
corpus_program=$1 qtutor=$2 module=$3
here=$(cd "$(dirname "$0")" && pwd)
if [[ ! -f $module ]]; then
  if [[ -n ${CI:-} ]]; then echo "FAIL: $module is missing in CI (scripts/build-wasm)" >&2; exit 1; fi
  if ! command -v em++ >/dev/null 2>&1; then echo "SKIP: em++ is not installed, no WebAssembly module"; exit 77; fi
  echo "FAIL: $module is missing (scripts/build-wasm builds it)" >&2
  exit 1
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$corpus_program" "$work/corpus.jsonl"
node "$here/compare_with_native.js" "$module" "$work/corpus.jsonl"
"$qtutor" sheet -q --count 1 --seed 5 --difficulty medium --formats json --out "$work/sheet"
node "$here/compare_with_cli.js" "$module" "$qtutor" "$work/sheet/answer-key.json"
