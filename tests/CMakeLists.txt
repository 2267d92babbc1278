find_package(GTest REQUIRED)
include(GoogleTest)

# Test helpers: synthetic DICOM and image files, temporary folders, volume checks.
add_library(osteon_test_support STATIC support/SyntheticDicom.cpp support/TempDir.cpp support/VolumeChecks.cpp
                                       support/SharedData.cpp)
target_include_directories(osteon_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(osteon_test_support PRIVATE OSTEON_SHARED_DATA_DIR="${OSTEON_SHARED_DATA_DIR}")
target_link_libraries(osteon_test_support PUBLIC osteon_common GTest::gtest PRIVATE osteon_gdcm osteon_warnings)
# One object per source, never a unity batch: a test that uses only TempDir must
# not pull in SyntheticDicom's GDCM (Boundaries.FormatsAndEditingLinkNoItkNorOsg).
set_target_properties(osteon_test_support PROPERTIES UNITY_BUILD OFF)

# osteon_test(NAME SOURCES... LIBS libs... [ONE_PROCESS suites...] [COST n]): one gtest
# executable, each test case registered with ctest and labelled NAME, except the suites listed in
# ONE_PROCESS: each of those runs as one ctest test, in one process, so that the
# fixture its tests share (a full-size phantom, made in seconds) is made once.
# ctest starts the costliest tests first (on a fresh clone it has no timings of
# its own yet): the ONE_PROCESS suites, then the executables given a COST (those
# that segment a full-size phantom or a real CT), so that no long test starts last.
function(osteon_test name)
  cmake_parse_arguments(T "" "COST" "SOURCES;LIBS;ONE_PROCESS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} osteon_test_support GTest::gtest_main osteon_warnings)
  set(environment "OSTEON_CONFIG=${OSTEON_CONFIG_DIR}/osteon.yaml")
  set(excluded "")
  foreach(suite IN LISTS T_ONE_PROCESS)
    add_test(NAME ${suite}.InOneProcess COMMAND ${name} --gtest_filter=${suite}.*)
    set_tests_properties(${suite}.InOneProcess PROPERTIES ENVIRONMENT "${environment}" LABELS ${name} COST 1000)
    list(APPEND excluded "${suite}.*")
  endforeach()
  set(filter "")
  if(excluded)
    list(JOIN excluded ":" patterns)
    set(filter TEST_FILTER "-${patterns}")
  endif()
  # Labelled by executable: `ctest -L formats_tests` runs one (scripts/test-sanitized.sh).
  if(NOT T_COST)
    set(T_COST 0)
  endif()
  gtest_discover_tests(${name} ${filter} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "${environment}" LABELS ${name} COST ${T_COST})
endfunction()

osteon_test(common_tests SOURCES common/VolumeTest.cpp common/ParallelTest.cpp common/WorkerPoolTest.cpp common/TextTest.cpp common/DistanceTransformTest.cpp common/AtomicFileTest.cpp common/PoseTest.cpp
            LIBS osteon_common)
osteon_test(config_tests SOURCES config/ParameterRegistryTest.cpp LIBS osteon_config)
osteon_test(io_tests SOURCES io/DicomIntegrityTest.cpp io/DicomSeriesTest.cpp io/ImageFilesTest.cpp io/LabelVolumeIOTest.cpp
            io/RealCtTest.cpp LIBS osteon_io_internals osteon_formats)
osteon_test(formats_tests SOURCES formats/MarkupsJsonTest.cpp formats/PlacementsFileTest.cpp formats/TimelineFileTest.cpp
            formats/DisplayConfigFileTest.cpp formats/SceneScriptTest.cpp LIBS osteon_formats)
target_compile_definitions(formats_tests PRIVATE OSTEON_CONFIG_DIR="${OSTEON_CONFIG_DIR}")
osteon_test(phantom_tests SOURCES phantom/KneePhantomTest.cpp phantom/GaussianBlurTest.cpp phantom/PlateauFractureTest.cpp LIBS osteon_phantom osteon_io osteon_formats
            ONE_PROCESS KneePhantom PlateauFracture)
osteon_test(app_tests SOURCES app/CliTest.cpp app/ParametersTest.cpp app/SegmentCliTest.cpp app/MeshCliTest.cpp
            app/ViewRenderTest.cpp app/StereoRenderTest.cpp app/CaveRenderTest.cpp app/StudioCliTest.cpp app/StudioWindowXEventsTest.cpp
            app/StereoSeedViewTest.cpp app/SceneRenderTest.cpp app/SceneWindowXEventsTest.cpp app/LessonFramingTest.cpp app/ViewerWorkFolderXEventsTest.cpp LIBS osteon_cli
            ONE_PROCESS SceneRender)
target_compile_definitions(app_tests PRIVATE OSTEON_EXECUTABLE="$<TARGET_FILE:osteon>"
                                             OSTEON_CONFIG_FILE="${OSTEON_CONFIG_DIR}/osteon.yaml"
                                             OSTEON_CONFIG_DIR="${OSTEON_CONFIG_DIR}")
add_dependencies(app_tests osteon)
osteon_test(segmentation_tests SOURCES segmentation/RegionGrowingTest.cpp segmentation/SeedSearchTest.cpp
            segmentation/SeedPropagationTest.cpp segmentation/ContoursTest.cpp segmentation/ContourFillingTest.cpp segmentation/DimBoneEdgesTest.cpp segmentation/EscapedRaysTest.cpp segmentation/NearBrightBoneTest.cpp
            segmentation/TouchingBonesTest.cpp segmentation/ThinContactsTest.cpp segmentation/ScanThresholdsTest.cpp segmentation/BoneChecksTest.cpp segmentation/LabelCleanupTest.cpp segmentation/BodyMaskTest.cpp
            segmentation/SegmenterTest.cpp segmentation/SmoothingTest.cpp segmentation/PhantomSegmentationTest.cpp
            segmentation/ReferenceCtSegmentationTest.cpp segmentation/RealCtVertebralBodiesTest.cpp segmentation/WatershedSegmentationTest.cpp segmentation/SegmentationPopulationTest.cpp segmentation/FracturedKneeSegmentationTest.cpp segmentation/PerturbationsTest.cpp segmentation/BoundaryConfidenceTest.cpp segmentation/ClickBudgetTest.cpp LIBS osteon_segmentation osteon_evaluation osteon_phantom osteon_io osteon_formats
            osteon_mesh osteon_collision ONE_PROCESS PhantomSegmentation BothLegsSegmentation RealCtAutomaticBones COST 100)
osteon_test(mesh_tests SOURCES mesh/GlbFileTest.cpp mesh/KeepVolumeTest.cpp mesh/MarchingCubesTest.cpp mesh/MeshFileCheckTest.cpp mesh/MeshProcessingTest.cpp
            mesh/ReconstructionReportTest.cpp mesh/SegmentedPhantomMeshesTest.cpp
            LIBS osteon_mesh osteon_phantom osteon_segmentation osteon_collision nlohmann_json::nlohmann_json ONE_PROCESS SegmentedPhantomMeshes COST 100)

# `osteon view` loads no plugin: the binary names no plugin folder of this build.
add_test(NAME Binary.NamesNoPluginFolderOfTheBuild
         COMMAND sh -c "! grep -aqF '${CMAKE_BINARY_DIR}/osgplugins' '$<TARGET_FILE:osteon>'")
# The stock osgconv converting a phantom label file through the osgdb_bones plugin.
add_test(NAME OsgPlugin.OsgconvConvertsBonesAndReportsErrors
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/osgplugins/osgconv-bones.sh" "$<TARGET_FILE:osteon>"
                 "${CMAKE_BINARY_DIR}/osgplugins")
set_tests_properties(OsgPlugin.OsgconvConvertsBonesAndReportsErrors PROPERTIES
                     ENVIRONMENT "OSTEON_CONFIG=${OSTEON_CONFIG_DIR}/osteon.yaml")
# The plugin's options, and the same meshes through it as without it.
osteon_test(osgplugin_tests SOURCES osgplugins/BonesPluginTest.cpp LIBS osteon_bones_options osteon_viewer osteon_io osteon_phantom)
target_compile_definitions(osgplugin_tests PRIVATE OSTEON_OSG_PLUGIN_PARENT="${CMAKE_BINARY_DIR}/osgplugins")
add_dependencies(osgplugin_tests osgdb_bones)
find_package(fcl 0.7 REQUIRED)  # the differential test calls the public fcl::distance
osteon_test(collision_tests SOURCES collision/ProximityEngineTest.cpp collision/PenetrationTest.cpp collision/WarmStartedDistanceTest.cpp
            LIBS osteon_collision osteon_mesh osteon_phantom fcl)
osteon_test(editing_tests SOURCES editing/CommandHistoryTest.cpp editing/BoneEditorTest.cpp LIBS osteon_editing)
osteon_test(scene_tests SOURCES scene/SceneRunTest.cpp LIBS osteon_scene)
osteon_test(labelling_tests SOURCES labelling/LabelEditorTest.cpp LIBS osteon_labelling)
osteon_test(studio_tests SOURCES studio/StudioScriptTest.cpp studio/StudioSessionTest.cpp LIBS osteon_studio osteon_phantom
            ONE_PROCESS StudioSession COST 100)
osteon_test(studio_app_tests SOURCES studio_app/BackgroundMesherTest.cpp studio_app/ImGuiInputTest.cpp studio_app/StudioColoursTest.cpp studio_app/StudioInputTest.cpp studio_app/StylusSeedsTest.cpp studio_app/WorkPlaceTest.cpp LIBS osteon_studio_app osteon_phantom)
osteon_test(osgkit_tests SOURCES osgkit/BonePickingTest.cpp osgkit/HeadTrackedDisplayTest.cpp osgkit/HudTest.cpp osgkit/DesktopTrackerInputTest.cpp osgkit/NodeMeshesTest.cpp osgkit/SliceImagesTest.cpp
            LIBS osteon_osgkit osteon_formats)
target_compile_definitions(osgkit_tests PRIVATE OSTEON_CONFIG_DIR="${OSTEON_CONFIG_DIR}")
osteon_test(viewer_tests SOURCES viewer/BoneDragTest.cpp viewer/BoneInteractionTest.cpp viewer/ViewerInputTest.cpp
            viewer/StylusInteractionTest.cpp viewer/PlacementsSavingTest.cpp LIBS osteon_viewer osteon_io)
osteon_test(device_tests SOURCES device/DesktopTrackerTest.cpp device/HeadFollowerTest.cpp device/TrackerFactoryTest.cpp device/OffAxisProjectionTest.cpp device/TrackerPacketsTest.cpp device/SimulatedTrackerTest.cpp device/NetworkTrackerTest.cpp device/SpaceMouseTrackerTest.cpp LIBS osteon_device osteon_formats)
add_subdirectory(boundaries)
# The fuzzers' seed files are valid files (fuzz/; scripts/fuzz.sh runs the fuzzers).
osteon_test(fuzz_seed_tests SOURCES fuzz/FuzzSeedsTest.cpp
            LIBS osteon_io_internals osteon_formats osteon_mesh osteon_device)
target_compile_definitions(fuzz_seed_tests PRIVATE OSTEON_FUZZ_SEEDS="${CMAKE_SOURCE_DIR}/fuzz/seeds")
target_include_directories(fuzz_seed_tests PRIVATE "${CMAKE_SOURCE_DIR}/fuzz")
# The README's commands, run in order as a user runs them on a small phantom, each window
# shown and closed on its own X server; the README's length and every docs link checked.
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME ReadmeCommands.RunInOrderOnASmallPhantom
         COMMAND "${XVFB_RUN}" -a -s "-screen 0 1600x1000x24" python3 "${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_commands.py"
                 "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}")
set_tests_properties(ReadmeCommands.RunInOrderOnASmallPhantom PROPERTIES COST 100)
