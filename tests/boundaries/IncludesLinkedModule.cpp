// Compiles: the target links osteon_io, so its public headers are reachable.
#include "io/VolumeIO.h"
