// Must not compile: the target links osteon_segmentation, not osteon_io.
#include "io/VolumeIO.h"
