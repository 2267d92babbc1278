#!/usr/bin/env bash
# The stock osgconv loads the osgdb_bones plugin and converts a phantom label file;
# bad options and missing files give an OSG error, not a crash.
# Usage: osgconv-bones.sh OSTEON_EXECUTABLE PLUGIN_PARENT_DIR
set -u
osteon=$1
export OSG_LIBRARY_PATH=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$osteon" phantom -q --size 128,128,60 -o "$work" || fail "phantom"
labels="$work/knee-truth.seg.nrrd"

osgconv "$labels.bones" "$work/bones.osgt" > "$work/log" 2>&1 || { cat "$work/log"; fail "osgconv exited $?"; }
[ -s "$work/bones.osgt" ] || fail "no output"
for bone in femur tibia fibula patella; do
  grep -q "Name \"$bone\"" "$work/bones.osgt" || fail "no node named $bone"
done
grep -q "Mode TRIANGLES" "$work/bones.osgt" || fail "no triangles"

osgconv -O "smooth=none simplify=0.5 labels=tibia" "$labels.bones" "$work/tibia.osgb" > "$work/log" 2>&1 || fail "options"
[ -s "$work/tibia.osgb" ] || fail "no .osgb"

osgconv -O "smooth=wobbly" "$labels.bones" "$work/bad.osgt" > "$work/log" 2>&1
rc=$?
[ $rc -ne 0 ] && [ $rc -lt 128 ] || fail "bad option: exit $rc"
grep -q "option smooth: unknown method 'wobbly'" "$work/log" || { cat "$work/log"; fail "bad option message"; }
[ ! -e "$work/bad.osgt" ] || fail "output written despite the error"

osgconv -O "labels=ulna" "$labels.bones" "$work/bad.osgt" > "$work/log" 2>&1
grep -q "no bone named 'ulna'" "$work/log" || { cat "$work/log"; fail "unknown label message"; }

printf 'not a label volume' > "$work/junk.seg.nrrd"
osgconv "$work/junk.seg.nrrd.bones" "$work/bad.osgt" > "$work/log" 2>&1
rc=$?
[ $rc -ne 0 ] && [ $rc -lt 128 ] || fail "corrupt file: exit $rc"
grep -q "junk.seg.nrrd" "$work/log" || { cat "$work/log"; fail "corrupt file not named"; }

osgconv "$work/missing.seg.nrrd.bones" "$work/bad.osgt" > "$work/log" 2>&1
grep -q "no such label volume" "$work/log" || { cat "$work/log"; fail "missing file message"; }
echo "osgconv through osgdb_bones: all checks passed"
