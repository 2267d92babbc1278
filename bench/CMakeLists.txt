# Benchmarks: built with the project, never run as tests. Figures are in the README.
find_package(benchmark REQUIRED)

add_executable(segmentation_bench SegmentationBench.cpp)
target_link_libraries(segmentation_bench PRIVATE osteon_segmentation osteon_phantom benchmark::benchmark osteon_warnings)
