// Must not compile: the text formats link without the ITK volume I/O.
#include "io/LabelVolumeIO.h"
