target_sources(aubs_core PRIVATE
  open_video.cpp
  frame_decoder.cpp
  keyframe_index.cpp)
