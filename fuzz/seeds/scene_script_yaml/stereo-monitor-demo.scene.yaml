# The knee on a stereo monitor (config/displays/stereo-monitor.yaml), side by side
# as passive 3D monitors and projectors take it, magnified to fill the screen and
# standing half out of it.
osteon_scene_script: 1
title: The knee on a stereo monitor
bones: {phantom: {}}
display: {config: ../displays/stereo-monitor.yaml, size: 1280x720, stereo: side-by-side, tracker: none}
scale: {fill: 0.8}
steps:
  - names: on
  - caption: "The knee in stereo"
  - screenshot: stereo.png
  - rotate: {bones: all, axis: [0, 0, 1], degrees: 30, about_mm: [0, 0, 0], seconds: 5}
  - wait: 2
  - rotate: {bones: all, axis: [0, 0, 1], degrees: -30, about_mm: [0, 0, 0], seconds: 5}
