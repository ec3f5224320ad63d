# Sourced by the tests that drive Chromium (browser/run.sh,
# browser_agreement/check_recording.sh): `require_browser NAME` returns when
# node, Chromium and playwright-core are there; otherwise it says what is
# missing and exits 77 (CTest's "skipped"), or 1 under CI, where .ci/setup
# installs all three.
require_browser() {
  local modules missing=""
  modules="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/node_modules"
  command -v node >/dev/null || missing="node"
  [ -x "${PHONGCHECK_CHROMIUM:-/usr/bin/chromium}" ] || missing="$missing chromium"
  [ -d "$modules/playwright-core" ] || missing="$missing playwright-core (npm ci --prefix tests/browser)"
  [ -z "$missing" ] && return 0
  echo "$1: missing $missing"
  [ "${CI:-}" = "true" ] && exit 1
  exit 77
}
