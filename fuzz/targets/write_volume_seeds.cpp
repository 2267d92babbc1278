// Writes the volume targets' seeds under the folder given (scripts/fuzz.sh).
#include <iostream>

#include "VolumeSeeds.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: write_volume_seeds FOLDER\n";
    return 2;
  }
  osteon::fuzz::writeVolumeSeeds(argv[1]);
  return 0;
}
