#!/usr/bin/env bash
# Installs what is missing, builds everything and runs every test (ctest: unit, scenario, protocol, browser).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
ctest --preset release "$@"
