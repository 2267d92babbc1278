# The editing model: poses, selection, undo as pose commands, placements and
# measurements; no file I/O (app/viewer/PlacementsSaving saves them). No
# OpenSceneGraph: the viewer, the stylus and scene scripts drive it.
osteon_module(editing BoneEditor.cpp CommandHistory.cpp PoseCommand.cpp)
target_link_libraries(osteon_editing PUBLIC osteon_common)
