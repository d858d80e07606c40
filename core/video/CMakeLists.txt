target_sources(aubs_core PRIVATE
  frame_decoder.cpp
  keyframe_index.cpp)
