# A four-wall CAVE: front, left and right walls and the floor, each a 3 m × 2.25 m
# image from a 1400 × 1050 projector, the four side by side on one X screen of
# 5600 × 1050 (NVIDIA Mosaic or xrandr): one fullscreen window, a viewport each.
# For a CAVE with one X screen per projector instead, give each wall a window of
# its own (`screen: 0` … `screen: 3`, `fullscreen: true`) and drop the viewports.
# Head and Flystick come from ART DTrack2; every wall's camera shares that one head.
#
#   osteon view knee.seg.nrrd --display config/displays/cave.yaml
#   osteon view knee.seg.nrrd --display config/displays/cave.yaml --size 1600x300 --tracker desktop   # try it on a desktop
#
# Display space: mm, the floor's centre at the origin, x to the right, y up, z
# towards the open back (you face the front wall, along −z).
osteon_display: 1
stereo: quad-buffer        # active stereo projectors; passive two-projector walls: side-by-side with two outputs each
interpupillary_mm: 64
head_mm: [0, 1650, 0]      # standing in the middle, until the glasses are seen
scene_distance_mm: 500     # the bones float 50 cm in front of you, within the Flystick's reach
tracker:
  type: dtrack
  port: 5000
  head_body_id: 0
  stylus_flystick_id: 0
  # DTrack's room calibration puts z up and y towards the front wall, with the
  # origin on the floor's centre: display x = x, display y = z, display z = −y.
  tracker_to_display:
    rotation: [[1, 0, 0], [0, 0, 1], [0, -1, 0]]
    translation_mm: [0, 0, 0]
windows:
  - name: cave
    screen: 0
    fullscreen: true
screens:
  # Each screen's corners as seen from inside the CAVE; the viewport is its part of
  # the window: x, y, width, height as fractions from the lower left.
  - name: front
    lower_left_mm: [-1500, 0, -1125]
    lower_right_mm: [1500, 0, -1125]
    upper_left_mm: [-1500, 2250, -1125]
    viewport: [0, 0, 0.25, 1]
  - name: left
    lower_left_mm: [-1500, 0, 1125]
    lower_right_mm: [-1500, 0, -1125]
    upper_left_mm: [-1500, 2250, 1125]
    viewport: [0.25, 0, 0.25, 1]
  - name: right
    lower_left_mm: [1500, 0, -1125]
    lower_right_mm: [1500, 0, 1125]
    upper_left_mm: [1500, 2250, -1125]
    viewport: [0.5, 0, 0.25, 1]
  - name: floor            # seen from above, the front wall at its top edge
    lower_left_mm: [-1500, 0, 1125]
    lower_right_mm: [1500, 0, 1125]
    upper_left_mm: [-1500, 0, -1125]
    viewport: [0.75, 0, 0.25, 1]
