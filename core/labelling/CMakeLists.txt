# The label editing model: brush paint and erase, pieces, merge, split, new
# bones, and undo that stores only the voxels each step changed. No OSG, no ITK:
# the studio drives it.
osteon_module(labelling Brush.cpp BrushMasks.cpp LabelEditor.cpp VoxelChange.cpp)
target_link_libraries(osteon_labelling PUBLIC osteon_common)
