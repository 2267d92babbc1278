// Must not compile: the editing model links no OpenSceneGraph kit.
#include "osgkit/InteractiveBoneGraph.h"
