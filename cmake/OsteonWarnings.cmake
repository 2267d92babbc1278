# Warning and sanitizer flags shared by every Osteon target.
add_library(osteon_warnings INTERFACE)
target_compile_options(osteon_warnings INTERFACE -Wall -Wextra -Wshadow)
if(OSTEON_SANITIZE)
  # Every UBSan finding stops the test that hit it, as ASan's do. GCC's
  # -Wmaybe-uninitialized is unreliable under the instrumentation (false positives
  # inside libstdc++'s <regex>); the plain build keeps it.
  target_compile_options(osteon_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=undefined
                                                   -fno-omit-frame-pointer -Wno-maybe-uninitialized)
  target_link_options(osteon_warnings INTERFACE -fsanitize=address,undefined)
endif()
