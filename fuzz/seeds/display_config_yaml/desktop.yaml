# A desktop monitor, no tracker: the mouse is the stylus (G held grabs, N selects
# the next bone, Alt+wheel moves the stylus in depth) and the head stays where
# head_mm says. Measure your monitor's image and where you sit; put both below.
#
#   osteon view knee.seg.nrrd --display config/displays/desktop.yaml
#
# Display space: mm, the screen's centre at the origin, x right, y up, z towards you.
osteon_display: 1
stereo: mono               # anaglyph works on any monitor with red-cyan glasses
interpupillary_mm: 64
head_mm: [0, 0, 600]       # your eyes' midpoint: centred, 60 cm from the screen
tracker:
  type: desktop
  # stylus_depth_mm: 150    # the mouse stylus moves on a plane this far in front of the
                           # screen; default 150 mm nearer than the scene's centre
windows:
  - name: desktop
    width: 1600
    height: 900
    decoration: true
screens:
  - name: monitor          # a 24" 16:9 monitor: 531 × 299 mm of image
    lower_left_mm: [-265.5, -149.5, 0]
    lower_right_mm: [265.5, -149.5, 0]
    upper_left_mm: [-265.5, 149.5, 0]
