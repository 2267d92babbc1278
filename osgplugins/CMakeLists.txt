# The ReaderWriters: the osgdb_bones plugin for osgviewer and osgconv (the bone
# graph comes from the OSG kit; `osteon view` meshes label volumes itself).
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgDB)

# osgDB looks plugins up as osgPlugins-<version>/osgdb_<ext>.so under each folder
# of OSG_LIBRARY_PATH; the tests and the README point it at build/osgplugins.
set(OSTEON_OSG_PLUGIN_DIR "${CMAKE_CURRENT_BINARY_DIR}/osgPlugins-${OPENSCENEGRAPH_VERSION}" CACHE INTERNAL "")
# The plugin's option parsing, its own (a library only so the tests link it too).
add_library(osteon_bones_options STATIC bones/BoneOptions.cpp)
target_include_directories(osteon_bones_options PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/bones")
target_link_libraries(osteon_bones_options PUBLIC osteon_common osteon_mesh PRIVATE osteon_warnings)
add_library(osgdb_bones MODULE bones/ReaderWriterBones.cpp)
set_target_properties(osgdb_bones PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY "${OSTEON_OSG_PLUGIN_DIR}")
target_link_libraries(osgdb_bones PRIVATE osteon_bones_options osteon_osgkit osteon_io osteon_warnings)
