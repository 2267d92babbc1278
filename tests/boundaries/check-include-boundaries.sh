#!/usr/bin/env bash
# Builds each include probe (targets left out of `all`) and checks that only the
# one including what its target links compiles, and that each other fails
# because the header is not found (not for some other reason).
# Usage: check-include-boundaries.sh BUILD_DIR
set -uo pipefail
build=$1
status=0
probe() {  # probe TARGET expect(pass|missing|error) HEADER-OR-MESSAGE
  local target=$1 expect=$2 header=$3 log
  log=$(cmake --build "$build" --target "$target" 2>&1)
  local rc=$?
  if [[ $expect == pass ]]; then
    if [[ $rc -ne 0 ]]; then echo "FAIL $target: should compile"; echo "$log" | tail -5; status=1; return; fi
  elif [[ $rc -eq 0 ]]; then
    echo "FAIL $target: compiled, but $header must be out of its reach"; status=1; return
  elif [[ $expect == error ]]; then
    if ! grep -qF "$header" <<<"$log"; then
      echo "FAIL $target: failed, but without \"$header\""; echo "$log" | tail -5; status=1; return
    fi
  elif ! grep -qF "$header: No such file or directory" <<<"$log"; then
    echo "FAIL $target: failed, but not for the missing $header"; echo "$log" | tail -5; status=1; return
  fi
  echo "ok   $target ($expect${header:+: $header})"
}
probe boundary_linked_module pass ""
probe boundary_unlinked_module missing io/VolumeIO.h
probe boundary_module_internals missing io/detail/DicomSeries.h
probe boundary_internals_relatively missing detail/DicomSeries.h
probe boundary_kit_from_core missing osgkit/InteractiveBoneGraph.h
probe boundary_volume_io_from_formats missing io/LabelVolumeIO.h
probe boundary_formats_from_editing missing formats/PlacementsFile.h
probe boundary_public_headers_without_fcl pass ""
probe boundary_fcl_directly error "a public header includes FCL"
exit $status
