# One stereo monitor with tracked glasses and a tracked stylus: the Leonar3Do
# set-up. Here the tracker is an ART DTrack2 system sending its UDP ASCII output
# to this machine (body 0 on the glasses, Flystick 0 as the stylus: its trigger is
# the big button, its button 1 the small one). For an opentrack head tracker
# instead, set type: opentrack and its port (opentrack's "UDP over network" output),
# and leave out tracker_to_display: opentrack's centred zero is then head_mm.
#
#   osteon view knee.seg.nrrd --display config/displays/stereo-monitor.yaml
#
# Display space: mm, the screen's centre at the origin, x right, y up, z towards you.
osteon_display: 1
stereo: quad-buffer        # active shutter glasses; a passive (polarised) 3D monitor: row-interleaved
interpupillary_mm: 64
head_mm: [0, 0, 650]       # used until the glasses are seen, and while the tracker is lost
scene_distance_mm: 650     # the bones start on the screen's plane
tracker:
  type: dtrack
  port: 5000
  head_body_id: 0
  stylus_flystick_id: 0
  lost_after_s: 0.5
  # Calibration, measured at set-up: tracker coordinates → display space. Here the
  # tracker's room origin lies on the monitor's lower edge, centre, with its axes
  # as the display's (x right, y up, z towards the viewer): a pure shift of half
  # the image height. Measure it by holding the stylus tip on the screen's corners.
  tracker_to_display:
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    translation_mm: [0, -168, 0]
windows:
  - name: monitor
    screen: 0              # the X screen of the 3D monitor (DISPLAY=:0.N)
    fullscreen: true
screens:
  - name: monitor          # a 27" 16:9 monitor: 598 × 336 mm of image
    lower_left_mm: [-299, -168, 0]
    lower_right_mm: [299, -168, 0]
    upper_left_mm: [-299, 168, 0]
