#!/usr/bin/env bash
# The text formats link without ITK or GDCM, and the editing model and scene runs
# without OpenSceneGraph. Checked on the test executables' loaded libraries, against two
# that must load them (so that the pattern is known to match).
# Usage: check-linked-libraries.sh FORMATS_TESTS EDITING_TESTS IO_TESTS OSGKIT_TESTS [MORE_LIGHT_TESTS...]
set -euo pipefail
heavy='libITK|gdcm|libosg'
for light in "$1" "$2" "${@:5}"; do
  libraries=$(ldd "$light")
  if grep -iE "$heavy" <<<"$libraries"; then echo "FAIL $light loads the above"; exit 1; fi
  echo "ok   $(basename "$light") loads no ITK, GDCM or OpenSceneGraph"
done
grep -q libITK <<<"$(ldd "$3")" || { echo "FAIL control: $3 should load ITK"; exit 1; }
grep -q libosg <<<"$(ldd "$4")" || { echo "FAIL control: $4 should load OpenSceneGraph"; exit 1; }
echo "ok   controls: $(basename "$3") loads ITK, $(basename "$4") OpenSceneGraph"
