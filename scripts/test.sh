#!/usr/bin/env bash
# The tests: installs what is missing, builds, checks the code's layout
# (scripts/check-format.sh), runs the whole ctest suite (render tests under a
# virtual X server), then the sanitized suite (scripts/test-sanitized.sh:
# AddressSanitizer + UBSan) and every fuzz target for a few seconds (scripts/fuzz.sh).
# Arguments go to the first ctest run (e.g. -R Segmentation).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
./scripts/check-format.sh
(
  cd build
  if command -v xvfb-run >/dev/null && [[ -z "${DISPLAY:-}" ]]; then
    xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure --parallel "$(( $(nproc) + 1 ))" "$@"
  else
    ctest --output-on-failure --parallel "$(( $(nproc) + 1 ))" "$@"
  fi
)
if [[ $# -eq 0 ]]; then
  ./scripts/test-sanitized.sh
  ./scripts/fuzz.sh
fi
