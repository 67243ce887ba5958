#!/usr/bin/env bash
# Re-resolves the committed locks from pyproject.toml's ranges (run after changing a dependency there).
# lock/test.txt is resolved first, with every extra; the others are resolved inside it (-c), so a package has
# the same version in every lock and what the tests pass is what a user installs.
set -euo pipefail
cd "$(dirname "$0")/.."
tools=$(mktemp -d)
trap 'rm -rf "$tools"' EXIT
python3 -m venv "$tools" && "$tools/bin/pip" install -q 'pip-tools>=7.4,<8'
compile=("$tools/bin/pip-compile" -q --generate-hashes --allow-unsafe --no-emit-find-links --no-emit-index-url
         --strip-extras)
"${compile[@]}" --extra test --extra lm --extra scale --extra docs -o lock/test.txt pyproject.toml lock/build.in
"${compile[@]}" -c lock/test.txt -o lock/run.txt pyproject.toml lock/build.in
"${compile[@]}" --extra scale --extra lm -c lock/test.txt -o lock/scale.txt pyproject.toml lock/build.in
