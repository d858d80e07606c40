target_sources(aubs_core PRIVATE
  scores.cpp
  alignment.cpp
  recording_metrics.cpp
  aggregate.cpp
  pairing.cpp
  evaluation_run.cpp
  metrics_result.cpp
  metrics_run.cpp
  dataset_sources.cpp
  video_similarity.cpp
  video_comparison_io.cpp)
