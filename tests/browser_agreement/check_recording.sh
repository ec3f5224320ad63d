#!/usr/bin/env bash
# CTest `browser-recording`: compiles every case in Chromium again
# (record.mjs) and fails when what the browser says differs from
# chromium_answers.json, the recording browser-agreement compares with.
# Where Chromium or playwright-core is missing it is skipped (exit 77),
# except under CI, where .ci/setup installs both.
#   check_recording.sh OUT_DIR
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=$(realpath -m "$1")
source "$here/../browser/require_browser.sh" && require_browser "browser recording"
mkdir -p "$out"
node "$here/record.mjs" "$out/chromium_answers.json" || exit 1
node "$here/compare_recordings.mjs" "$here/chromium_answers.json" "$out/chromium_answers.json"
