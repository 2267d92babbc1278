# Module boundaries. A module's public headers are reachable only by the targets
# that link it: each module gets an include root of its own in the build tree,
# holding `NAME/Header.h` links to the headers at the top of its folder and
# nothing else. Its `detail/` folder stays off every other target's include
# path; the module's own sources include those as "detail/Header.h".

# osteon_public_headers(TARGET NAME FOLDER): TARGET's public include root, with
# FOLDER's top-level headers included as "NAME/Header.h".
function(osteon_public_headers target name folder)
  set(root "${PROJECT_BINARY_DIR}/include-roots/${name}")
  file(GLOB headers CONFIGURE_DEPENDS "${folder}/*.h")
  file(REMOVE_RECURSE "${root}")
  file(MAKE_DIRECTORY "${root}/${name}")
  foreach(header IN LISTS headers)
    get_filename_component(file_name "${header}" NAME)
    file(CREATE_LINK "${header}" "${root}/${name}/${file_name}" SYMBOLIC)
  endforeach()
  target_include_directories(${target} PUBLIC "${root}" PRIVATE "${folder}")
endfunction()

# osteon_module(NAME SOURCES...): the core library `osteon_NAME`, its headers
# included as "NAME/Header.h" by the targets that link it.
function(osteon_module name)
  add_library(osteon_${name} STATIC ${ARGN})
  osteon_public_headers(osteon_${name} ${name} "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(osteon_${name} PRIVATE osteon_warnings)
  set_target_properties(osteon_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# osteon_module_internals(NAME): an interface target that puts NAME's own folder
# on the include path, so a module's tests can reach its "detail/…" headers.
function(osteon_module_internals name)
  add_library(osteon_${name}_internals INTERFACE)
  target_include_directories(osteon_${name}_internals INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(osteon_${name}_internals INTERFACE osteon_${name})
endfunction()
