#!/usr/bin/env bash
# The test-time npm tools (ajv-cli, tests/schema/package-lock.json) into DIR:
#   tests/schema/npm_ci.sh DIR        (DIR holds copies of package.json and package-lock.json)
# `npm ci` runs only when DIR/node_modules is missing or older than the lock file.
# Without npm: skipped (exit 77) on a developer's machine, a failure in CI.
set -euo pipefail
dir=$1
stamp=$dir/node_modules/.package-lock.json
[[ -f $stamp && ! $stamp -ot $dir/package-lock.json ]] && exit 0
if ! command -v npm >/dev/null; then
  [[ -n ${CI:-} ]] && { echo "npm_ci: npm is missing in CI (scripts/install-deps --tests installs it)" >&2; exit 1; }
  echo "npm_ci: npm is not installed: skipped" >&2
  exit 77
fi
cd "$dir"
npm ci --no-audit --no-fund --loglevel=error
