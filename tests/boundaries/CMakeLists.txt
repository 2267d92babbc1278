# Include probes: each compiles one #include in a target that links some
# modules; only what a target links may be reachable (cmake/OsteonModules.cmake).
# Left out of `all`; the test below builds them one by one.
function(osteon_include_probe name source)
  add_library(${name} OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()
osteon_include_probe(boundary_linked_module IncludesLinkedModule.cpp osteon_io)
osteon_include_probe(boundary_unlinked_module IncludesUnlinkedModule.cpp osteon_segmentation)
osteon_include_probe(boundary_module_internals IncludesModuleInternals.cpp osteon_io)
osteon_include_probe(boundary_internals_relatively IncludesInternalsRelatively.cpp osteon_io osteon_formats)
osteon_include_probe(boundary_kit_from_core IncludesKitFromCore.cpp osteon_editing)
osteon_include_probe(boundary_volume_io_from_formats IncludesVolumeIoFromFormats.cpp osteon_formats)

# Runs cmake --build inside the build tree: alone, so no other build runs beside it.
add_test(NAME Boundaries.ModulesReachOnlyTheHeadersOfWhatTheyLink
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/check-include-boundaries.sh" "${CMAKE_BINARY_DIR}")
set_tests_properties(Boundaries.ModulesReachOnlyTheHeadersOfWhatTheyLink PROPERTIES RUN_SERIAL TRUE)
# The small text formats link without ITK or GDCM, the editing model without
# OpenSceneGraph.
add_test(NAME Boundaries.FormatsAndEditingLinkNoItkNorOsg
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/check-linked-libraries.sh" "$<TARGET_FILE:formats_tests>"
                 "$<TARGET_FILE:editing_tests>" "$<TARGET_FILE:io_tests>" "$<TARGET_FILE:osgkit_tests>"
                 "$<TARGET_FILE:scene_tests>")
