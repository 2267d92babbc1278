# Value types shared by every module. Standard library only.
osteon_module(common AtomicFile.cpp DistanceTransform.cpp LabelTable.cpp PoseBlend.cpp Statistics.cpp Text.cpp TextFile.cpp Volume.cpp
              WorkFolder.cpp
              WorkerPool.cpp)
target_link_libraries(osteon_common PUBLIC Threads::Threads)
