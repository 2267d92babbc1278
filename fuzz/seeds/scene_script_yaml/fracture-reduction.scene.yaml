# Lesson: reduce a tibial plateau fracture. The built-in knee with a bicondylar
# plateau fracture (osteon phantom --fracture): the lateral wedge and the medial
# condyle split off, displaced and tilted as the injury left them, the lateral one
# impacted into the metaphysis. In a window the student moves each fragment back
# (Ctrl+drag moves, Shift+drag turns; Ctrl+Z undoes) and presses Enter; the checks
# then judge it. Headless (osteon run --headless) the script reduces them itself.
osteon_scene_script: 1
title: "Lesson: reduce a tibial plateau fracture"
bones: {phantom: {fracture: true}}
display: {size: 1280x800}
start: injury
views:
  front: {from: anterior}
  oblique: {from: anterior, turn_deg: -30}
steps:
  - view: oblique
  - hide: [femur, patella]
  - lock: [tibia, fibula]
  - names: on
  - move: {bone: tibia-lateral-fragment, by_mm: [2.4, 0, -0.6]}   # impacted into the metaphysis
  - caption: "The lateral fragment is impacted into the metaphysis: red shows where it overlaps the tibia."
  - highlight: [tibia-lateral-fragment, tibia-medial-fragment]
  - distance: [tibia, tibia-medial-fragment]
  - check: {overlap: [tibia, tibia-lateral-fragment]}
  - screenshot: 1-displaced.png
  - caption: "Move each fragment back into place (Ctrl+drag, Shift+drag), then press Enter."
  - wait: key
  - pose: {bone: tibia-lateral-fragment, to: truth, seconds: 2, headless_only: true}
  - pose: {bone: tibia-medial-fragment, to: truth, seconds: 2, headless_only: true}
  - highlight: none
  - check: {pose: all, target: truth, within_mm: 0.5, within_deg: 1}
  - check: {no_overlap: all}
  - caption: "Reduced: each fragment within 0.5 mm and 1 degree of its place, and nothing overlaps."
  - screenshot: 2-reduced.png
