target_sources(aubs_widgets PRIVATE
  dataset_job.cpp
  dataset_model.cpp
  dataset_filter.cpp
  label_metrics_model.cpp
  dataset_panel.cpp)
