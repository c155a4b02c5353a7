#!/usr/bin/env bash
# Installs what autocolor needs on Debian 12, and only what is missing. Safe to run again.
set -euo pipefail

debian_packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-ml-dev libopencv-videoio-dev
  libcpp-httplib-dev nlohmann-json3-dev libsqlite3-dev libsqlitecpp-dev sqlite3 libzstd-dev zlib1g-dev
  libcli11-dev libwebsocketpp-dev libasio-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  chromium
)

sudo_prefix=()
[[ $(id -u) -eq 0 ]] || sudo_prefix=(sudo)

missing=()
for package in "${debian_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  "${sudo_prefix[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_prefix[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# node and npm run the dashboard's tests; a machine may have its own node (not Debian's): keep it if present.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "install-deps: installing nodejs npm"
  "${sudo_prefix[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_prefix[@]}" apt-get install -y -qq --no-install-recommends nodejs npm
fi

# Browser-side packages for web/ (uPlot for the dashboard; test clients), from the npm registry.
if [[ -f "$(dirname "$0")/../web/package.json" ]]; then
  web_dir="$(cd "$(dirname "$0")/../web" && pwd)"
  if [[ ! -d "$web_dir/node_modules" || "$web_dir/package.json" -nt "$web_dir/node_modules" ]]; then
    echo "install-deps: npm packages for web/"
    (cd "$web_dir" && npm install --no-audit --no-fund --loglevel=error && touch node_modules)
  fi
fi
