# libFuzzer targets for every reader of outside bytes that builds without ITK or
# OSG: tracker datagrams, mesh files, the small text formats, and the checks the
# volume I/O runs on DICOM, NIfTI and MetaImage files before ITK and GDCM see them. A project of its
# own, built with clang (the only compiler with libFuzzer), AddressSanitizer and
# UBSan: scripts/fuzz.sh configures, builds and runs it.
cmake_minimum_required(VERSION 3.25)
project(OsteonFuzz LANGUAGES C CXX)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang's libFuzzer: CC=clang CXX=clang++ cmake -S fuzz -B build-fuzz")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

set(osteon_root "${CMAKE_CURRENT_SOURCE_DIR}/..")
set(OSTEON_SANITIZE OFF)  # the flags below cover every target
include(${osteon_root}/cmake/OsteonWarnings.cmake)
include(${osteon_root}/cmake/OsteonModules.cmake)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(ZLIB REQUIRED)

# Coverage for the fuzzer, and crashes for every memory or undefined-behaviour error.
add_compile_options(-g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined
                    -fno-sanitize-recover=undefined)
add_link_options(-fsanitize=address,undefined)

add_subdirectory(${osteon_root}/core/common common)
add_subdirectory(${osteon_root}/core/device device)
add_subdirectory(${osteon_root}/core/labelling labelling)
add_subdirectory(${osteon_root}/core/formats formats)
add_subdirectory(${osteon_root}/core/mesh mesh)
# The volume I/O's own checks, without the ITK and GDCM readers they guard.
set(io "${osteon_root}/core/io")
add_library(osteon_io_checks STATIC ${io}/detail/DicomIntegrity.cpp ${io}/detail/NiftiIntegrity.cpp
                                    ${io}/detail/MetaImageIntegrity.cpp ${io}/detail/SlicerSegmentation.cpp)
target_include_directories(osteon_io_checks PUBLIC ${io})
target_link_libraries(osteon_io_checks PUBLIC osteon_common ZLIB::ZLIB)

# fuzz_NAME from targets/NAME.cpp, linking LIBS; its seeds are seeds/NAME/.
function(osteon_fuzz_target name)
  add_executable(fuzz_${name} targets/${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

# Every tracker protocol's packet parser: fuzz_NAME_packet from targets/NAME_packet.cpp.
file(GLOB packet_targets CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/targets/*_packet.cpp")
foreach(source IN LISTS packet_targets)
  get_filename_component(target "${source}" NAME_WE)
  osteon_fuzz_target(${target} osteon_device)
endforeach()
# fuzz_mesh_NAME for each mesh format with seeds in seeds/mesh_NAME/ (mesh/MeshFormats.h's names).
file(GLOB mesh_seed_folders LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/seeds/mesh_*")
foreach(folder IN LISTS mesh_seed_folders)
  get_filename_component(target "${folder}" NAME)
  string(REPLACE "mesh_" "" format "${target}")
  add_executable(fuzz_${target} targets/mesh_file.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE OSTEON_MESH_FORMAT="${format}")
  target_link_libraries(fuzz_${target} PRIVATE osteon_mesh)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
osteon_fuzz_target(markups_json osteon_formats)
osteon_fuzz_target(placements_json osteon_formats)
osteon_fuzz_target(timeline_json osteon_formats)
osteon_fuzz_target(display_config_yaml osteon_formats)
osteon_fuzz_target(studio_script_json osteon_formats)
osteon_fuzz_target(scene_script_yaml osteon_formats)
# The volume targets' seeds are made, not committed (VolumeSeeds.h).
add_executable(write_volume_seeds targets/write_volume_seeds.cpp)
target_include_directories(write_volume_seeds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
osteon_fuzz_target(dicom_probe osteon_io_checks)
osteon_fuzz_target(nifti_check osteon_io_checks)
osteon_fuzz_target(metaimage_check osteon_io_checks)
osteon_fuzz_target(seg_nrrd_header osteon_io_checks)
