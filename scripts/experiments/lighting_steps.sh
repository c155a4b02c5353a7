#!/bin/bash
# The daemon under scheduled lighting steps (docs/daemon.md, "Relearning under a constant light"): a fresh store,
# `serve --speed 100`, each step posted to POST /api/v1/lighting once the robot's clock reaches it, the event log
# saved at the end. Needs curl and python3; summarise with relearning_summary.py DIR/events.json.
#   lighting_steps.sh BIN SEED PORT DIR UNTIL_S STEP...    STEP = ROBOT_S:CCT_K (1000 lux)
# The daylight run: lighting_steps.sh build/bin/autocolor 1 18090 /tmp/daylight 2700 320:6500
# The presets:      lighting_steps.sh build/bin/autocolor 1 18091 /tmp/presets 1000 300:2800 500:3500 700:6500 900:3500
set -euo pipefail
if [ $# -lt 5 ]; then sed -n 2,7p "$0"; exit 2; fi
bin=$1 seed=$2 port=$3 dir=$4 until_s=$5
shift 5
rm -rf "$dir" && mkdir -p "$dir"
"$bin" serve --speed 100 --seed "$seed" --db "$dir/store.sqlite" --http-port "$port" --ws-port 0 >"$dir/log" 2>&1 &
daemon=$!
trap 'kill $daemon 2>/dev/null || true' EXIT
robot_time() {
  curl -s "http://127.0.0.1:$port/api/v1/status" |
    python3 -c "import json, sys; print(int(json.load(sys.stdin)['robot_time_s']))" 2>/dev/null || echo 0
}
wait_until() { while [ "$(robot_time)" -lt "$1" ]; do sleep 1; done; }
for step in "$@"; do
  wait_until "${step%%:*}"
  curl -s -X POST -H 'Content-Type: application/json' -d "{\"lux\": 1000, \"cct\": ${step##*:}}" \
    "http://127.0.0.1:$port/api/v1/lighting"
  echo
done
wait_until "$until_s"
curl -s "http://127.0.0.1:$port/api/v1/events?limit=100000" >"$dir/events.json"
