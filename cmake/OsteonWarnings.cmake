# Warning and sanitizer flags shared by every Osteon target.
add_library(osteon_warnings INTERFACE)
target_compile_options(osteon_warnings INTERFACE -Wall -Wextra -Wshadow)
if(OSTEON_SANITIZE)
  target_compile_options(osteon_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(osteon_warnings INTERFACE -fsanitize=address,undefined)
endif()

# osteon_module(NAME SOURCES...) declares a core library target `osteon_NAME`
# whose headers are included as "NAME/Header.h" from core/.
function(osteon_module name)
  add_library(osteon_${name} STATIC ${ARGN})
  target_include_directories(osteon_${name} PUBLIC "${PROJECT_SOURCE_DIR}/core")
  target_link_libraries(osteon_${name} PRIVATE osteon_warnings)
  set_target_properties(osteon_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
