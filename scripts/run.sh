#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the daemon on the simulated field
# (embedded SQLite file, dashboard on http://127.0.0.1:8080, live stream on ws://127.0.0.1:8765).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
exec build/bin/autocolor serve "$@"
