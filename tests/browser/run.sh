#!/usr/bin/env bash
# The browser test (CTest `browser`): makes the HTML pages of a passing run,
# a failing check, a check whose shader comment holds a script, a
# versions run and a class graded, then
# opens them in Debian's Chromium (check_pages.mjs). Screenshots go to OUT.
#   run.sh PHONGCHECK SHADERS_DIR OUT
# Where Chromium or playwright-core is missing it is skipped (exit 77),
# except under CI, where .ci/setup installs both and missing is a failure.
# Generous --timeout: under ASan (.ci/sanitize) a step takes many times longer.
set -uo pipefail
phongcheck=$(realpath "$1") shaders=$(realpath "$2") out=$(realpath -m "$3")
here=$(cd "$(dirname "$0")" && pwd)
source "$here/require_browser.sh" && require_browser "browser test"
rm -rf "$out" && mkdir -p "$out"
"$phongcheck" run --timeout 120 --html "$out/passing.html" >/dev/null
[ $? -eq 0 ] || { echo "the bundled run did not pass"; exit 1; }
# A highlight reflected the wrong way: fails, with findings and images.
sed 's|reflect(-lightDirection, normal);|reflect(lightDirection, normal);|' "$shaders/4-phong-specular.frag" >"$out/wrong.frag"
"$phongcheck" check --timeout 120 --step 4-phong-specular "$shaders/phong.vert" "$out/wrong.frag" --html "$out/failing.html" >/dev/null
[ $? -eq 1 ] || { echo "the wrong shader did not fail"; exit 1; }
# The same, with a comment that would run script if it were not escaped.
sed 's|reflect(-lightDirection, normal);|reflect(lightDirection, normal); // </script><script>window.pwned=1;alert(1)</script><img src=x onerror="window.pwned=2">|' \
  "$shaders/4-phong-specular.frag" >"$out/hostile.frag"
"$phongcheck" check --timeout 120 --step 4-phong-specular "$shaders/phong.vert" "$out/hostile.frag" --html "$out/hostile.html" >/dev/null
[ $? -eq 1 ] || { echo "the hostile shader did not fail"; exit 1; }
# Three saved versions, the middle one bad (an e2e case's folders).
(cd "$here/../e2e/cases/versions-say-which-version-broke-a-step" && "$phongcheck" versions --timeout 120 ver1 ver2BAD ver10 --html "$out/versions.html" >/dev/null) ||
  { echo "versions did not run"; exit 1; }
# The class of five, less dan (his endless loop would hold the test for the whole timeout).
cp -r "$here/../grade/class" "$out/class" && rm -rf "$out/class/dan" "$out/class/README.md"
"$phongcheck" grade "$out/class" --out "$out/graded" --suite "$here/../e2e/suites/two-steps.toml" --timeout 120 >/dev/null ||
  { echo "grade did not run"; exit 1; }
cd "$here" && node check_pages.mjs "$out" "$out/passing.html:passing" "$out/failing.html:failing" "$out/hostile.html:hostile" \
  "$out/versions.html:versions" "$out/graded/class.html:class"
