target_sources(aubs_widgets PRIVATE
  display_frame_cache.cpp
  video_worker.cpp
  video_widget.cpp)
