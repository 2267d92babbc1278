// DICOM Part 10 files, through the bounded structure walk run before GDCM parses them.
#include "TempInputFile.h"
#include "detail/DicomIntegrity.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)osteon::io::probeDicomFile(osteon::fuzz::writeTempInput(data, size, ".dcm"));
  return 0;
}
