# OpenSceneGraph side: the bridge (core types ↔ osg) and the osgdb_bones plugin.
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgDB)

add_library(osteon_osgbridge STATIC bridge/BoneScene.cpp bridge/SceneMeshes.cpp)
target_include_directories(osteon_osgbridge PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/bridge")
target_include_directories(osteon_osgbridge SYSTEM PUBLIC ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(osteon_osgbridge PUBLIC osteon_common osteon_mesh ${OPENSCENEGRAPH_LIBRARIES} PRIVATE osteon_warnings)

# osgDB looks plugins up as osgPlugins-<version>/osgdb_<ext>.so under each folder
# of OSG_LIBRARY_PATH; the tests and the README point it at build/osgplugins.
set(OSTEON_OSG_PLUGIN_DIR "${CMAKE_CURRENT_BINARY_DIR}/osgPlugins-${OPENSCENEGRAPH_VERSION}" CACHE INTERNAL "")
add_library(osgdb_bones MODULE bones/ReaderWriterBones.cpp)
set_target_properties(osgdb_bones PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY "${OSTEON_OSG_PLUGIN_DIR}")
target_link_libraries(osgdb_bones PRIVATE osteon_osgbridge osteon_io osteon_warnings)
