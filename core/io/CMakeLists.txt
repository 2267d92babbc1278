# Volume, label and seed I/O, scene, timeline and display config files. ITK and GDCM
# are private to this module.
osteon_module(io DicomIntegrity.cpp DisplayConfigFile.cpp DicomSeries.cpp LibraryMessages.cpp MetaImageIntegrity.cpp NiftiIntegrity.cpp ImageFiles.cpp LabelVolumeIO.cpp MarkupsJson.cpp SceneFile.cpp SlicerSegmentation.cpp TimelineFile.cpp VolumeIO.cpp)
target_link_libraries(osteon_io PUBLIC osteon_common osteon_device PRIVATE yaml-cpp osteon_itk osteon_gdcm nlohmann_json::nlohmann_json ZLIB::ZLIB)
