# The synthetic knee CT phantom and its ground truth. Standard library only.
osteon_module(phantom GaussianBlur.cpp KneeAnatomy.cpp KneePhantom.cpp PlateauFracture.cpp ValueNoise.cpp)
target_link_libraries(osteon_phantom PUBLIC osteon_common)
