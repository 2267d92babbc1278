// Must not compile: the editing model does no file I/O, so it links no file formats.
#include "formats/PlacementsFile.h"
