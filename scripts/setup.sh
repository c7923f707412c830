#!/usr/bin/env bash
# One command for a new machine: installs the Debian packages indigologd needs,
# builds it in build/, and runs the example elevator agent with the embedded
# default device.  Usage: scripts/setup.sh [--no-example]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  swi-prolog-nox swi-prolog-core-packages   # the embedded engine, SWI-cpp2.h
  libboost-dev nlohmann-json3-dev libcli11-dev
  cmake g++ make libgtest-dev libbenchmark-dev
  netcat-openbsd clang python3 python3-jsonschema   # nc and python3 for end-to-end tests (trace schema), clang for the fuzzer
  mosquitto mosquitto-clients libmosquitto-dev      # --mqtt: the client library; the broker and its clients for the tests
  chromium   # the inspector's browser test (headless, DevTools protocol; tests/e2e/inspector/browser.sh)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j"$jobs"

if [ "${1:-}" != "--no-example" ]; then
  echo "setup: running the example elevator agent (embedded default device)"
  build/indigologd domains/elevator/elevator.pl --trace build/elevator-trace.jsonl
  echo "setup: done; trace in build/elevator-trace.jsonl"
fi
