# Volume, label and seed I/O. ITK and GDCM are private to this module.
osteon_module(io DicomIntegrity.cpp DicomSeries.cpp LibraryMessages.cpp MetaImageIntegrity.cpp NiftiIntegrity.cpp ImageFiles.cpp LabelVolumeIO.cpp MarkupsJson.cpp SceneFile.cpp SlicerSegmentation.cpp TimelineFile.cpp VolumeIO.cpp)
target_link_libraries(osteon_io PUBLIC osteon_common PRIVATE osteon_itk osteon_gdcm nlohmann_json::nlohmann_json ZLIB::ZLIB)
