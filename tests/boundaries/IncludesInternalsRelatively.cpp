// Must not compile: another module's detail/ is on no include path but its own.
#include "detail/DicomSeries.h"
