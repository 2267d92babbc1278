# Osteon's default parameters. Every key can be overridden on the command line
# with --set key=value (or a subcommand's own option); `osteon --list-keys`
# prints them all with their help. Units are in the key names or comments.

io:
  max_voxels: 400000000        # refuse volumes claiming more voxels than this (before allocating)
  slice_gap_tolerance: 0.05    # DICOM: allowed deviation of a slice gap from the median, fraction

phantom:
  size: [512, 512, 156]                # voxels x, y, z (the paper's knee CT)
  field_of_view_mm: [180, 180, 105.3]  # extent when spacing_mm is 0
  spacing_mm: [0, 0, 0]                # 0 = field_of_view_mm / size on that axis
  seed: 1                              # same seed, same phantom
  noise_sigma_hu: 30                   # Gaussian noise, HU
  blur_sigma_mm: 0.5                   # partial-volume blur (scanner point-spread), mm
  seeds_per_bone: 3
  speck_count: 8                       # bright noise specks in the muscle
  legs: 1                              # 2: both knees side by side (x size and field of view per leg)
  cortex_thickness_scale: 1.0          # variants (osteon phantom --variant): thin cortex
  cortex_hu_scale: 1.0                 # dim cortex (low dose)
  cortex_gap_fraction: 0.0             # broken cortex: 0.15 opens about 2 % of the shell in 1-2 mm gaps
  contrast_vessel: false               # a contrast-filled artery against the femur
  fracture: false                      # osteon phantom --fracture: a tibial plateau fracture, two fragments
  fracture_gap_mm: 0.3                 # the bone a fracture line takes, mm (the displacement opens it 1.5 mm more)
  femur_tibia_gap_mm: 3.0              # narrowest cartilage space, condyles to plateau
  femur_patella_gap_mm: 3.5            # narrowest space behind the patella
  tibia_fibula_gap_mm: 1.0             # proximal tibiofibular joint: a plain threshold bridges it

segmentation:
  method: paper                  # paper (slice by slice, as published) or watershed (3D; README: the 3D method)
  structure_merge_ratio: 0.6     # watershed: parts of bone meeting at a contact this fraction as deep are one bone
  working_spacing_mm: 2.0        # watershed: coarse voxels split into parts at least this wide to find thin contacts
  smoothing:
    mode: slice                  # slice (as in the paper), volume (3D) or none
    filter: curvature_flow       # or min_max_curvature_flow
    iterations: 3
    time_step: 0.1               # mm2; capped at half the stable step of the grid (0.125 h2 per slice, 0.0625 h2 in 3D); at most 0.25 per slice, 0.125 in 3D
    min_max_radius: 1            # min-max variant only, voxels
  bone_lower_hu: 500             # bone: smoothed HU from here up; also the contour level
  bone_upper_hu: 3071
  cortical_lower_hu: 700         # automatic seeds start on cortical bone
  cortical_upper_hu: 3071
  seed_min_area_mm2: 6.0         # seeds (automatic or placed): bone regions smaller than this in a slice are noise
  propagation_window: 3          # n x n window searched in the next slice, pixels (odd)
  contour_method: marching_squares   # or edge_tracking
  fill_close_gaps_mm: 3.0        # broken cortex: gaps up to twice this closed before filling (not the canal)
  dim_edge_reach_mm: 3.0         # dim cortex: voxels brighter than half the local maximum within this join their bone
  scan_bone_reach_mm: 15.0       # at the scan's own thresholds, bone only this near the scan's bright bone (not cartilage)
  auto_min_bone_volume_ml: 1.0   # automatic seeds: smaller groups are not bones
  auto_split_step_hu: 100        # touching bones: raise the cortical threshold in these steps...
  auto_split_max_hu: 1000        # ...up to here, until a group falls apart into bones
  touching_core_depth_mm: 2.5    # ...or, failing that, at contacts thinner than twice this, mm; seeds: cores keep their bone
  thresholds: auto               # fixed: the bounds above; scan: from the histogram; auto: fixed unless they find no bone
  restrict_to_body: true         # never label the table or anything outside the patient
  body_threshold_hu: -300        # the body: every sizeable area above this per slice, holes filled
  body_min_area_mm2: 300         # smaller areas are not body (cables, tubes)
  body_min_thickness_mm: 10      # areas that hold no disc this wide are not body (the table's shell)
  seed_snap_mm: 2.0              # a seed off bone moves to the brightest bone voxel this near
  seed_enclosure_mm: 40.0        # a seed inside a bone grows from the cortex rays meet within this

mesh:
  smoothing: taubin         # taubin (keeps the volume), laplacian (the paper's; shrinks) or none
  iterations: 20            # Taubin: lambda|mu pairs
  lambda: 0.5
  mu: -0.53
  simplify_ratio: 0.2       # keep this fraction of the triangles; 1 = no simplification
  simplify_error_mm: 0.0    # 0 = no limit
  contact_gap_voxels: 0.25  # meshes of touching bones keep this far apart (finest voxel spacings); 0 = may cross
  keep_voxel_volume: true   # each finished mesh moved out along its normals until it holds its voxels' volume

report:
  direct_iso_hu: 500        # the raw CT isosurfaced directly at this HU, for Table 1
