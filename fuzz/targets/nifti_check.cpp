// NIfTI files (.nii, and .nii.gz when the input is gzip), through the header and
// payload check run before ITK reads them.
#include "TempInputFile.h"
#include "detail/PayloadChecks.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const bool gzip = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
  (void)osteon::io::checkNiftiFile(osteon::fuzz::writeTempInput(data, size, gzip ? ".nii.gz" : ".nii"));
  return 0;
}
