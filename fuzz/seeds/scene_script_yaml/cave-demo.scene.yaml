# The knee in a CAVE (config/displays/cave.yaml): magnified to fill the front wall
# and standing on the floor, for a demo that runs by itself. The window here is
# the four walls side by side, each in its wall's 4:3 aspect (2400 × 450 px); on
# the CAVE itself leave out size (each wall fullscreen) and tracker (the config's).
osteon_scene_script: 1
title: The knee in a CAVE
bones: {phantom: {}}
display: {config: ../displays/cave.yaml, size: 2400x450, stereo: mono, tracker: none}
scale: {fill: 0.9, centre_mm: [0, 950, -700]}   # standing on the floor, 70 cm before the front wall
step_list: false
views:
  three-quarter: {from: anterior, turn_deg: 35}
steps:
  - view: three-quarter
  - names: on
  - ruler: on
  - caption: "The knee, 9 times its size."
  - check: {no_overlap: all}
  - screenshot: cave.png
  - rotate: {bones: all, axis: [0, 0, 1], degrees: 45, about_mm: [0, 0, 0], seconds: 6}
  - screenshot: cave-turned.png
  - wait: 2
  - rotate: {bones: all, axis: [0, 0, 1], degrees: -45, about_mm: [0, 0, 0], seconds: 6}
