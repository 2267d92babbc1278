# Volume and label I/O: DICOM series, NIfTI, NRRD, MetaImage, and 3D Slicer
# segmentations. ITK and GDCM are private to this module; its readers' and
# checks' headers are in detail/.
osteon_module(io LabelVolumeIO.cpp VolumeIO.cpp detail/DicomIntegrity.cpp detail/DicomSeries.cpp
              detail/ImageFiles.cpp detail/LibraryMessages.cpp detail/MetaImageIntegrity.cpp
              detail/NiftiIntegrity.cpp detail/SlicerSegmentation.cpp)
target_link_libraries(osteon_io PUBLIC osteon_common PRIVATE osteon_itk osteon_gdcm ZLIB::ZLIB)
osteon_module_internals(io)
