#!/usr/bin/env bash
# The main job: installs what is missing, builds, generates the built-in knee
# phantom and runs the pipeline on it (phantom → segment → mesh → report → view),
# writing into osteon-out/ (or the folder given as $1), then prints a summary.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh > /tmp/osteon-build.log 2>&1 || { tail -30 /tmp/osteon-build.log; exit 1; }
out="${1:-osteon-out}"
osteon=build/app/osteon
start=$EPOCHREALTIME
elapsed() { awk -v a="$1" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.2f", b - a }'; }

step() {
  local name=$1; shift
  local t0=$EPOCHREALTIME
  echo "== $name: osteon $*"
  "$osteon" "$@"
  echo "   ($name: $(elapsed "$t0") s)"
  echo
}

step phantom  phantom -o "$out"
step segment  segment "$out/knee.nrrd" --seeds "$out/knee-seeds.mrk.json" -o "$out/knee-bones.seg.nrrd"
step auto     segment "$out/knee.nrrd" --auto -o "$out/knee-auto.seg.nrrd"
# One seed per bone at its deepest point (marrow, trabecular bone), as a user clicks.
step interior segment "$out/knee.nrrd" --seeds "$out/knee-seeds-interior.mrk.json" -o "$out/knee-interior.seg.nrrd"
# A real CT, when ../shared is there: 3 mm, dim vertebral bodies, its own interior
# seeds (CC BY 4.0 data: see its LICENSE.txt and CITATION.txt).
reference=../shared/data/ct-abdomen-3mm-reference-labels
if [[ -d "$reference" ]]; then
  step real-3mm segment "$reference/ct.nii.gz" --seeds "$reference/seeds-interior.mrk.json" \
                        -o "$out/real-3mm-bones.seg.nrrd"
fi
# The 3D method (segmentation.method: watershed) on a real 4 mm head-and-neck CT, when
# ../shared is there: one click in the mandible, the skull and spine it touches left out
# (OpenKBP data, MIT: see its LICENSE.txt and CITATION.txt).
mandible=../shared/data/ct-head-neck-mandible-30/pt_1
if [[ -d "$mandible" ]]; then
  step mandible-3d --set segmentation.method=watershed segment "$mandible/ct.nii.gz" \
                   --seeds "$mandible/seeds-interior.mrk.json" -o "$out/mandible-3d.seg.nrrd"
fi
# The studio, scripted (`osteon studio knee.nrrd` opens its window): from no seeds, the
# candidates near one point on each bone accepted, segmented, a seed added in the fibula
# and segmented again (the fibula alone: only what the change needs), saved with every
# seed's state and the session's log (a studio script that replays it), the slice views
# and the window.
cat > "$out/knee.studio.json" <<JSON
{"osteon_studio_script": 1, "steps": [
  {"do": "find_seeds"},
  {"do": "accept_near", "at_lps_mm": [-7.4, -11.6, 20.8], "radius_mm": 20, "bone": "femur"},
  {"do": "accept_near", "at_lps_mm": [-2.5, -14.9, -25.8], "radius_mm": 30, "bone": "tibia"},
  {"do": "accept_near", "at_lps_mm": [-32.9, 24.3, -45], "radius_mm": 10, "bone": "fibula"},
  {"do": "accept_near", "at_lps_mm": [-2.8, -34.4, 19.3], "radius_mm": 15, "bone": "patella"},
  {"do": "segment"},
  {"do": "add_seed", "at_lps_mm": [-31.8, 31.8, -33.4], "bone": "fibula"},
  {"do": "segment"},
  {"do": "set_crosshair", "at_lps_mm": [-20, 10, -30]},
  {"do": "save_slices", "path": "$out/knee-studio"},
  {"do": "screenshot", "path": "$out/knee-studio.png"},
  {"do": "save_labels", "path": "$out/knee-studio.seg.nrrd"},
  {"do": "save_seeds", "path": "$out/knee-studio.mrk.json"},
  {"do": "save_log", "path": "$out/knee-studio-log.studio.json"}]}
JSON
if [[ -z "${DISPLAY:-}" ]]; then studio=(xvfb-run -a -s "-screen 0 1280x1024x24" "$osteon"); else studio=("$osteon"); fi
echo "== studio: osteon studio $out/knee.nrrd --script $out/knee.studio.json --session $out/knee-studio.session.json"
t0=$EPOCHREALTIME
rm -f "$out/knee-studio.session.json"  # a session there would be reopened, and the script run after it
"${studio[@]}" studio "$out/knee.nrrd" --script "$out/knee.studio.json" --session "$out/knee-studio.session.json"
echo "   (studio: $(elapsed "$t0") s)"
echo
# The studio's stereo seed view (V in the window), headless: the session reopened, the
# slice planes standing in 3D in anaglyph stereo, a simulated stylus whose big button
# places a seed in the fibula (the bone the session last seeded) on the axial plane,
# 3 mm under the tip, then the view written.
cat > "$out/knee-stylus.timeline.json" <<'JSON'
{"osteon_timeline": 1, "keys": [
  {"t": 0.0, "stylus": {"position_mm": [-12.5, -9.3, -50.1]}, "big_button": 0},
  {"t": 0.5, "stylus": {"position_mm": [-12.5, -9.3, -50.1]}, "big_button": 1},
  {"t": 0.8, "stylus": {"position_mm": [-12.5, -9.3, -50.1]}, "big_button": 0},
  {"t": 1.2, "stylus": {"position_mm": [40, -10, 60]}}]}
JSON
echo "== studio-stereo: osteon studio --session $out/knee-studio.session.json --tracker simulated:… --stereo anaglyph --replay 1.5 --screenshot …"
t0=$EPOCHREALTIME
"${studio[@]}" studio --session "$out/knee-studio.session.json" --tracker "simulated:$out/knee-stylus.timeline.json" \
               --stereo anaglyph --replay 1.5 --screenshot "$out/knee-studio-stereo.png"
echo "   (studio-stereo: $(elapsed "$t0") s)"
echo
step mesh     mesh "$out/knee-bones.seg.nrrd" -o "$out/meshes" --format stl
step osgb     mesh "$out/knee-bones.seg.nrrd" -o "$out/meshes" --format osgb
# glTF 2.0 binary, for web viewers and game engines (a separate folder: the viewer
# below reads meshes/ and would take the glTF files over the STLs).
step glb      mesh "$out/knee-bones.seg.nrrd" -o "$out/meshes-gltf" --format glb
step report   report "$out/knee.nrrd" "$out/knee-bones.seg.nrrd" --truth "$out/knee-truth.seg.nrrd" -o "$out/report.md" --json "$out/report.json"

# The viewer, headless: one screenshot as segmented, one with the patella pushed
# 1.5 mm into the femur (overlapping triangles red, distances table on screen), one
# of the CAVE's walls.
if [[ -z "${DISPLAY:-}" ]]; then osteon="xvfb-run -a -s '-screen 0 1280x1024x24' build/app/osteon"; fi
cat > "$out/knee-contact.scene.json" <<'JSON'
{"osteon_scene": 1, "frame": "LPS", "units": "mm",
 "bones": [{"name": "patella", "translation_mm": [0, 4.5, 0]}]}
JSON
view() { local name=$1; shift; echo "== $name: osteon $*"; local t0=$EPOCHREALTIME; eval "$osteon" '"$@"'; echo "   ($name: $(elapsed "$t0") s)"; echo; }
view view     view "$out/knee-bones.seg.nrrd" --select femur --screenshot "$out/knee-view.png"
view contact  view "$out/meshes" --scene "$out/knee-contact.scene.json" --select patella --view right --no-help \
                   --screenshot "$out/knee-contact.png"
# The shipped display configs: the stereo monitor in anaglyph (the knee life size on
# a 27" screen), and the four-wall CAVE, its walls side by side in one small window;
# the head at rest (no tracker).
view monitor  view "$out/meshes" --display config/displays/stereo-monitor.yaml --size 1600x900 --stereo anaglyph \
                   --tracker none --no-help --screenshot "$out/knee-stereo-monitor.png"
view cave     view "$out/meshes" --display config/displays/cave.yaml --size 2000x375 --stereo anaglyph --tracker none \
                   --no-help --screenshot "$out/knee-cave.png"
# Scenes and lessons (config/scenes/, osteon run): the fracture-reduction lesson
# headless (the fragments as the injury left them, the lateral one impacted and red
# where it overlaps; then reduced, its checks passing), the knee tour (names, a true-size
# ruler, the distance across each joint), and the CAVE demo (the knee magnified to fill
# the front wall, standing on the floor, the walls labelled).
view lesson    run --headless config/scenes/fracture-reduction.scene.yaml -o "$out/lesson"
view tour      run --headless config/scenes/knee-tour.scene.yaml -o "$out/tour"
view cave-demo run --headless config/scenes/cave-demo.scene.yaml -o "$out/cave-demo"

echo "== summary: files in $out"
(cd "$out" && find . -type f | sort | xargs ls -l) | awk '{printf "   %-32s %10d bytes\n", $9, $5}'
echo "   total $(elapsed "$start") s"
echo "   handle the bones: build/app/osteon view $out/knee-bones.seg.nrrd   (h: keys and mouse)"
