# Scene scripts' runs over the editing model (steps, animations, checks). No
# OpenSceneGraph: app/scene shows a run in a window or renders it headless.
osteon_module(scene SceneRun.cpp)
target_link_libraries(osteon_scene PUBLIC osteon_common osteon_formats osteon_editing osteon_collision)
