# Third-party packages, all from Debian 12 (scripts/install-deps.sh installs them).
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(ITK 5.2 REQUIRED COMPONENTS
  ITKCommon ITKIOImageBase ITKIOGDCM ITKIONRRD ITKIONIFTI ITKIOMeta ITKCurvatureFlow
  ITKWatersheds ITKMathematicalMorphology ITKConnectedComponents)
find_package(GDCM REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

# ITK's targets come without usage requirements in Debian's package; wrap them once.
add_library(osteon_itk INTERFACE)
target_include_directories(osteon_itk SYSTEM INTERFACE ${ITK_INCLUDE_DIRS})
target_link_libraries(osteon_itk INTERFACE ${ITK_LIBRARIES})

add_library(osteon_gdcm INTERFACE)
target_include_directories(osteon_gdcm SYSTEM INTERFACE ${GDCM_INCLUDE_DIRS})
target_link_libraries(osteon_gdcm INTERFACE gdcmMSFF gdcmDSED gdcmCommon)
