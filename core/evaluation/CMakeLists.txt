# Segmentation against reference labels: the shared labelled cases read as one
# kind of thing, the figures they are judged by (Dice, non-bone share), the
# perturbations they are judged under and the click budget (a simulated user).
osteon_module(evaluation ReferenceCase.cpp Perturbations.cpp ClickBudget.cpp)
target_link_libraries(osteon_evaluation PUBLIC osteon_common osteon_io osteon_formats osteon_segmentation osteon_studio)
