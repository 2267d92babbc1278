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

# osteon_uninstrumented(SOURCES...): these sources of the current folder are built
# without the sanitizers (and outside unity batches, so the flag stays theirs).
# Only for translation units that do nothing but run a third-party library's code.
function(osteon_uninstrumented)
  set_source_files_properties(${ARGN} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  if(OSTEON_SANITIZE)
    set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS "-fno-sanitize=address,undefined")
  endif()
endfunction()
