target_sources(aubs_widgets PRIVATE
  training_panel.cpp)
# Table 1's configurations, the file `aubs train --sweep` takes, as the panel's presets.
qt_add_resources(aubs_widgets train_presets PREFIX /train BASE "${PROJECT_SOURCE_DIR}/resources/train"
  FILES "${PROJECT_SOURCE_DIR}/resources/train/table1_sweep.json")
