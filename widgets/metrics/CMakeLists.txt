target_sources(aubs_widgets PRIVATE
  recording_evaluation.cpp
  metric_format.cpp
  shape_metrics_model.cpp
  metrics_panel.cpp)
