# The small text formats: seed point lists (3D Slicer Markups JSON), studio scripts, bone
# placements, tracker timelines and display configs. No ITK: this links without
# the volume I/O. yaml-cpp and nlohmann-json are private (detail/).
osteon_module(formats DisplayConfigFile.cpp MarkupsJson.cpp PlacementsFile.cpp SceneScript.cpp StudioScript.cpp
              TimelineFile.cpp)
target_link_libraries(osteon_formats PUBLIC osteon_common osteon_device osteon_labelling PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
