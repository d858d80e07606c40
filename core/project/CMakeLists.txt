target_sources(aubs_core PRIVATE
  project.cpp
  recovery.cpp
  dataset_recording.cpp)
