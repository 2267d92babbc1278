#!/usr/bin/env bash
# The whole suite again, built with AddressSanitizer and UndefinedBehaviorSanitizer
# (GCC, -O1, a unity build) into build-sanitize/. Any finding fails the test that
# hit it: ASan aborts, UBSan does not recover (cmake/OsteonWarnings.cmake),
# LeakSanitizer reports leaks at exit except inside system and ITK libraries
# (scripts/sanitizer-suppressions.txt). Arguments go to ctest (e.g. -R Studio).
# Processes that open an OpenGL window run without leak detection: osgDB and Mesa
# unload their plugins and drivers before exit, so their allocations cannot be
# told from ours.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [[ ! -f build-sanitize/CMakeCache.txt ]]; then
  cmake -S . -B build-sanitize "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_UNITY_BUILD=ON -DOSTEON_SANITIZE=ON \
        -DOSTEON_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" \
        >/dev/null
fi
cmake --build build-sanitize --parallel "$(nproc)"
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitizer-suppressions.txt:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd build-sanitize
x=()
command -v xvfb-run >/dev/null && [[ -z "${DISPLAY:-}" ]] && x=(xvfb-run -a -s "-screen 0 1280x1024x24")
windowed='Render|StylusReplay|StudioCli|StudioWindow|StereoSeedView|SceneWindow|LessonFraming'
# Not for a sanitized build: the stock osgconv is not built with ASan, and an
# ASan-built plugin cannot be loaded into it; and the sanitizer runtime keeps
# every library the link names loaded, so the test that formats and editing load
# no ITK, GDCM or OSG holds only for the plain build.
unloadable='OsgPlugin.OsgconvConvertsBonesAndReportsErrors|Boundaries.FormatsAndEditingLinkNoItkNorOsg'
# Three full-resolution segmentation suites (and the 30 mandibles of the 3D method, whose
# code WatershedSegmentation.* takes, and of the paper's path, whose seed invariant the
# 3 mm CT's suites take too) whose code the sanitized run already takes
# through SegmentedPhantomMeshes, PhantomVariants, the fractured knee at 0.7 mm and the
# real CT's suites: under ASan the first two cost 7 minutes of the CI's 30, and none finds anything new.
# The README's commands too: each is a subcommand the CLI and window tests take sanitized.
repeated='ReadmeCommands.RunInOrderOnASmallPhantom|PhantomSegmentation.InOneProcess|BothLegsSegmentation.InOneProcess|FracturedKneeSegmentation.AtFullResolution|SegmentationPopulation.ThirtyMandibles|SegmentationPopulation.ThePapersPath'
# One test more than cores: the command-line and window tests wait on processes
# and the X server, and a core would idle at the tail.
ctest_args=(--output-on-failure --parallel "$(( $(nproc) + 1 ))")
"${x[@]}" ctest "${ctest_args[@]}" -E "$windowed|$unloadable|$repeated" "$@"
ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" "${x[@]}" ctest "${ctest_args[@]}" -R "$windowed" "$@"
