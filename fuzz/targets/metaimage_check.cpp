// MetaImage files (.mha, data LOCAL or compressed), through the header and
// payload check run before ITK reads them.
#include "TempInputFile.h"
#include "detail/PayloadChecks.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)osteon::io::checkMetaImageFile(osteon::fuzz::writeTempInput(data, size, ".mha"));
  return 0;
}
