# Segmentation against reference labels: the shared labelled cases read as one
# kind of thing, and the figures they are judged by (Dice, non-bone share).
osteon_module(evaluation ReferenceCase.cpp Perturbations.cpp)
target_link_libraries(osteon_evaluation PUBLIC osteon_common osteon_io osteon_formats)
