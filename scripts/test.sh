#!/usr/bin/env bash
# The tests: installs what is missing, builds, and runs the whole ctest suite.
# Render tests (later issues) run under a virtual X server.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
cd build
if command -v xvfb-run >/dev/null && [[ -z "${DISPLAY:-}" ]]; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure --parallel "$(nproc)" "$@"
fi
exec ctest --output-on-failure --parallel "$(nproc)" "$@"
