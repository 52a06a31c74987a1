#!/usr/bin/env bash
# The browser test of the HTML replay (docs/visualisation.md): installs playwright-core from the
# committed lockfile into WORK_DIR (once, again when the lockfile changes), then drives Debian's
# headless Chromium through tests/browser/replay.test.mjs. Missing tools fail the test, loudly.
# Usage: run.sh SWARMBUILD_BINARY WORK_DIR [SCRIPT.mjs ARGS...]  (a script instead of the tests,
# e.g. still.mjs for the README's picture: scripts/render-readme-images.sh)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
bin="$1"
work="$2"
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
command -v node >/dev/null || fail "node is not installed: run scripts/install-deps.sh (Debian package nodejs)"
command -v npm >/dev/null || fail "npm is not installed: install Debian's npm (apt-get install npm) or a Node.js that ships it"
[ -x /usr/bin/chromium ] || fail "/usr/bin/chromium is not installed: run scripts/install-deps.sh (Debian package chromium)"
major="$(node -p 'process.versions.node.split(".")[0]')"
((major >= 18)) || fail "node $(node --version) is too old: the browser test needs Node.js 18 or later"
[ -x "$bin" ] || fail "no swarmbuild binary at $bin"

mkdir -p "$work"
cp "$here/package.json" "$here/package-lock.json" "$here"/*.mjs "$work/"
if ! cmp -s "$here/package-lock.json" "$work/node_modules/.swarmbuild-lockfile"; then
  echo "installing playwright-core from tests/browser/package-lock.json into $work"
  (cd "$work" && npm ci --no-audit --no-fund --loglevel=error) || fail "npm ci failed in $work (the npm registry must be reachable once)"
  cp "$here/package-lock.json" "$work/node_modules/.swarmbuild-lockfile"
fi
export SWARMBUILD_BINARY="$bin"
export SWARMBUILD_ARTIFACTS="$work/artifacts"
mkdir -p "$SWARMBUILD_ARTIFACTS"
cd "$work"
if (($# > 2)); then
  script="$3"
  shift 3
  exec node "$script" "$@"
fi
exec node --test --test-reporter=spec replay.test.mjs
