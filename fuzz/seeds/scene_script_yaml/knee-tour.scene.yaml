# A guided tour of the knee: the bones by name, the knee turned, and the distance
# across each joint, with checks that the joints are open and nothing overlaps.
osteon_scene_script: 1
title: A tour of the knee
bones: {phantom: {}}
display: {size: 1280x800}
views:
  front: {from: anterior}
  side: {from: right}
  oblique: {from: anterior, turn_deg: 40}
steps:
  - view: front
  - names: on
  - ruler: on
  - caption: "The right knee: femur, tibia, fibula and patella."
  - check: {no_overlap: all}
  - screenshot: 1-bones.png
  - wait: 3
  - caption: "The tibiofemoral joint: the cartilage keeps femur and tibia apart."
  - highlight: [femur, tibia]
  - distance: [femur, tibia]
  - check: {distance: [femur, tibia], min_mm: 1, max_mm: 10}
  - screenshot: 2-tibiofemoral.png
  - wait: key
  - caption: "The patellofemoral joint: the patella glides in the femur's groove."
  - view: side
  - highlight: [femur, patella]
  - distance: [femur, patella]
  - check: {distance: [femur, patella], min_mm: 1, max_mm: 10}
  - screenshot: 3-patellofemoral.png
  - wait: key
  - caption: "The proximal tibiofibular joint."
  - view: oblique
  - highlight: [tibia, fibula]
  - distance: [tibia, fibula]
  - check: {no_overlap: [tibia, fibula]}
  - screenshot: 4-tibiofibular.png
  - wait: key
  - caption: "The whole knee turned about its centre: a rigid turn keeps every joint as it was."
  - highlight: none
  - distance: [femur, tibia]
  - rotate: {bones: all, axis: [0, 0, 1], degrees: 90, about_mm: [0, 0, 0], seconds: 4}
  - check: {distance: [femur, tibia], min_mm: 1, max_mm: 10}
  - screenshot: 5-turned.png
  - rotate: {bones: all, axis: [0, 0, 1], degrees: -90, about_mm: [0, 0, 0], seconds: 4}
