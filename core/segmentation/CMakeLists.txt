# CT → labelled bones: smoothing, seeds, region growing, contours, filling,
# labelling. ITK is private to this module and used in detail/ItkCurvatureFlow.cpp only.
osteon_module(segmentation BodyMask.cpp ContourFilling.cpp Contours.cpp DimBoneEdges.cpp EscapedRays.cpp NearBrightBone.cpp LabelCleanup.cpp RegionGrowing.cpp SeedGrouping.cpp SeedPropagation.cpp
              BoneChecks.cpp BoneStructures.cpp FilledBoneMask.cpp GreyMorphology.cpp ScanThresholds.cpp SeedPlacement.cpp SeedSearch.cpp ThinContacts.cpp SeedSession.cpp WorkingGrid.cpp Segmenter.cpp SegmentationParams.cpp Smoothing.cpp TouchingBones.cpp BoundaryConfidence.cpp
              detail/ItkCurvatureFlow.cpp detail/ItkDistanceWatershed.cpp)
target_link_libraries(osteon_segmentation PUBLIC osteon_common PRIVATE osteon_itk)
# ITK's filter loops are ITK's code, as its libraries are: the sanitized build
# leaves them uninstrumented (instrumented, they made the smoothing 7× slower and
# half of the sanitized suite's time). Everything around them stays checked.
osteon_uninstrumented(detail/ItkCurvatureFlow.cpp detail/ItkDistanceWatershed.cpp)
