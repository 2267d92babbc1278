// Must not compile: shows that FclStaysPrivate.h catches FCL wherever it was reached from.
#include <fcl/geometry/bvh/BVH_model.h>

#include "FclStaysPrivate.h"
