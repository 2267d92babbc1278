# Osteon's parameters, written by `osteon --print-config` from the one place each key,
# its range, default and meaning are written (app/Parameters.cpp); with no --config and
# no $OSTEON_CONFIG this file is read. Every key can be overridden on the command line with
# --set key=value (or a subcommand's own option); `osteon --list-keys` prints one per line.
# After changing a key in app/Parameters.cpp: build/app/osteon --print-config > config/osteon.yaml

io:
  # refuse volumes whose header claims more voxels than this, before allocating
  max_voxels: 400000000
  # largest deviation of a DICOM slice gap from the median gap, as a fraction of it
  slice_gap_tolerance: 0.05

phantom:
  # voxels along x, y, z
  size: [512, 512, 156]
  # extent covered along x, y, z when spacing_mm is 0, mm
  field_of_view_mm: [180, 180, 105.3]
  # voxel spacing along x, y, z, mm; 0 = field of view / size
  spacing_mm: [0, 0, 0]
  # random seed; the same seed gives the same phantom
  seed: 1
  # sigma of the Gaussian image noise, HU
  noise_sigma_hu: 30
  # sigma of the partial-volume blur, mm
  blur_sigma_mm: 0.5
  # seeds written per bone
  seeds_per_bone: 3
  # bright noise specks placed in the muscle
  speck_count: 8
  # variant: the cortical shell's thickness times this (thin cortex)
  cortex_thickness_scale: 1
  # variant: the cortex's excess over muscle (50 HU) times this (dim cortex, low dose)
  cortex_hu_scale: 1
  # variant: where 2 mm value noise is below this, the cortical shell is trabecular bone (broken
  # cortex; 0.15 opens about 2 % of it in 1-2 mm patches)
  cortex_gap_fraction: 0
  # variant: a 350 HU popliteal artery against the femur's back
  contrast_vessel: false
  # a tibial plateau fracture: the anterolateral and medial plateau split off and displaced (one
  # knee only)
  fracture: false
  # the bone a fracture line takes, mm; the fragments' displacement opens each line 1.5 mm more
  fracture_gap_mm: 0.3
  # 1: a right knee; 2: both knees side by side on one table (size and field of view in x are per
  # leg)
  legs: 1
  # narrowest joint space between femoral condyles and tibial plateau, mm
  femur_tibia_gap_mm: 3
  # narrowest joint space behind the patella, mm
  femur_patella_gap_mm: 3.5
  # narrowest gap of the proximal tibiofibular joint, mm
  tibia_fibula_gap_mm: 1

segmentation:
  # seeds to bones: watershed (3D: the filled bone mask cut at its thin contacts, seeds competing
  # where bones touch) or paper (slice by slice: growing, propagation, contour filling)
  method: paper
  # watershed method: two parts of the filled bone are one bone when the contact between them is at
  # least this fraction as deep as the thinner part; 0 = every connected piece is one bone
  structure_merge_ratio: 0.6
  # watershed method: contacts are looked for on the CT interpolated onto voxels split into as many
  # whole parts as stay at least this wide (a 4 mm voxel into two), mm; 0 = the CT's own grid
  working_spacing_mm: 2
  smoothing:
    # curvature-flow smoothing per slice (as in the paper), in 3D, or none
    mode: slice
    # ITK's curvature flow or its min-max variant
    filter: curvature_flow
    # smoothing steps
    iterations: 3
    # time step per smoothing step, mm2 (ITK's physical units), capped at half the grid's stable
    # step (0.125 h2 per slice, 0.0625 h2 in 3D, h the finest spacing); at most 0.25 per slice,
    # 0.125 in 3D
    time_step: 0.1
    # stencil radius of the min-max variant, voxels
    min_max_radius: 1
  # bone: smoothed HU from here (inclusive) up; also the contour level
  bone_lower_hu: 500
  # bone: smoothed HU up to here, inclusive
  bone_upper_hu: 3071
  # automatic seeds: cortical bone from this HU (inclusive) up
  cortical_lower_hu: 700
  # automatic seeds: cortical bone up to this HU, inclusive
  cortical_upper_hu: 3071
  # automatic seeds: drop those whose region in its slice is smaller, mm2
  seed_min_area_mm2: 6
  # seed propagation looks at an n x n window in the next slice; odd, pixels
  propagation_window: 3
  # broken cortex: gaps up to twice this are closed before filling, and the holes so enclosed filled
  # when their median HU is above halfway between soft tissue and bone, mm; 0 = off
  fill_close_gaps_mm: 3
  # dim cortex: a voxel below the bone threshold next to a bone joins it when brighter than halfway
  # between soft tissue and the brightest voxel within this reach, mm; 0 = off
  dim_edge_reach_mm: 3
  # partial volume: a bone's outer voxels below their local half-maximum leave it up to this deep,
  # mm; 0 = never
  edge_trim_depth_mm: 1
  # method watershed: warn of a bone left with under this fraction of the bone its seeds lie in
  # (shared equally with the other bones seeded there); 0 = never
  small_bone_fraction: 0.2
  # method watershed, bones that touch: a front's step costs (the bones' median thickness / the
  # thickness there)^this more, so they meet where the bone between their seeds is thinnest; 0 =
  # halfway between seeds
  split_thickness_weight: 1
  # bones that touch: dark valleys (a joint space, a disc) up to twice this wide slow the competing
  # fronts, mm
  split_valley_radius_mm: 1.5
  # bones that touch: a step into a valley as deep as the bones' median HU above the threshold costs
  # this many times its length more; 0 = valleys do not count
  split_barrier_factor: 20
  # summary flag leak-suspected: a slice with this many times the bone's area in the slice before...
  leak_area_ratio: 2.5
  # ...and at least this much more area, mm2
  leak_min_step_mm2: 150
  # summary flag wide-contact: bones sharing more than this surface may be one bone cut in two, mm2
  wide_contact_mm2: 400
  # at the scan's own thresholds, bones grow only this near the scan's bright bone (cartilage and
  # organs with contrast stay out), mm; 0 = anywhere
  scan_bone_reach_mm: 15
  # how closed contours are extracted
  contour_method: marching_squares
  # automatic seeds: drop groups (bones) whose regions are smaller, mL
  auto_min_bone_volume_ml: 1
  # automatic seeds, touching bones: steps in which the cortical threshold is raised, HU
  auto_split_step_hu: 100
  # automatic seeds, touching bones: highest threshold tried; at or below cortical_lower_hu = never
  # split
  auto_split_max_hu: 1000
  # touching bones: the parts of a group deeper than this are cores; with --auto a group with two or
  # more is split at its thin contacts, with seeds a core holding one bone's seeds is that bone's
  # from the start, mm; 0 = never
  touching_core_depth_mm: 2.5
  # bone and cortical lower bounds: fixed (the values above), scan (estimated from the scan's
  # histogram), or auto (fixed unless they find no bone at the seeds, or none with --auto)
  thresholds: auto
  # look for bone only inside the patient's body (excludes the table)
  restrict_to_body: true
  # the body: every sizeable area above this HU per slice, holes filled
  body_threshold_hu: -300
  # an area above the body threshold smaller than this in its slice is not body, mm2
  body_min_area_mm2: 300
  # an area above the body threshold that holds no disc this wide is not body (the table's shell),
  # mm
  body_min_thickness_mm: 10
  # a seed off bone moves to the brightest bone voxel within this distance, mm
  seed_snap_mm: 2
  # a seed inside a bone grows from the cortex that rays from it meet within this distance, mm
  seed_enclosure_mm: 40
  # --confidence: the bone threshold moves down and up by this share of its height above soft tissue
  confidence_delta_fraction: 0.1
  # --confidence: runs with every seed moved, the n-th by n x confidence_seed_move_mm; 0 = none
  confidence_seed_moves: 2
  # --confidence: how far the first seed move goes (to the nearest point of its bone that far and 2
  # mm inside), mm
  confidence_seed_move_mm: 5
  # a seed inside a bone: rays cast in its slice
  seed_rays: 16
  # a seed inside a bone: rays that may escape through gaps in a broken cortex; fewer than seed_rays
  seed_rays_may_miss: 3

mesh:
  # mesh smoothing: Taubin (keeps the volume), Laplacian (as in the paper, shrinks) or none
  smoothing: taubin
  # smoothing iterations (Taubin: lambda|mu pairs)
  iterations: 20
  # smoothing step towards the neighbours' mean
  lambda: 0.5
  # Taubin's inflating step; negative, |mu| > lambda
  mu: -0.53
  # keep this fraction of the triangles; 1 = no simplification
  simplify_ratio: 0.2
  # simplification stops before a deviation larger than this, mm; 0 = no limit
  simplify_error_mm: 0
  # meshes of touching bones keep this far apart (finest voxel spacings), so they never cross at
  # rest; 0 = each bone smoothed on its own
  contact_gap_voxels: 0.25
  # move each finished mesh out along its normals until it holds its voxels' volume
  keep_voxel_volume: true

report:
  # HU at which the raw CT is isosurfaced directly, for the comparison in the report
  direct_iso_hu: 500
