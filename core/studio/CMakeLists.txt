# The studio's session without a window: a prepared CT, its seeds and labels
# with one undo history, and the log of actions (a studio script) that replays it.
osteon_module(studio StudioSession.cpp detail/SessionActions.cpp)
target_link_libraries(osteon_studio PUBLIC osteon_common osteon_formats osteon_labelling osteon_segmentation
                      PRIVATE osteon_io)
