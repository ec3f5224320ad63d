#!/usr/bin/env bash
# Gradescope's setup.sh for a phongcheck autograder: the autograder zip holds
# this file, run_autograder, and phongcheck's source as phongcheck/. Gradescope
# runs it once, as root, when it builds the autograder image (Debian 12 or
# an Ubuntu with the same packages); .ci/setup installs what phongcheck
# needs and builds it.
set -euo pipefail
cd /autograder/source/phongcheck
bash .ci/setup
