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
  femur_tibia_gap_mm: 3.0              # narrowest cartilage space, condyles to plateau
  femur_patella_gap_mm: 3.5            # narrowest space behind the patella
  tibia_fibula_gap_mm: 1.0             # proximal tibiofibular joint: a plain threshold bridges it
