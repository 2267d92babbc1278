// Must not compile: the target links osteon_io, whose detail/ is its own.
#include "io/detail/DicomSeries.h"
