target_sources(aubs_core PRIVATE
  gru_trainer.cpp
  adam.cpp
  schedule.cpp
  training_run.cpp
  split.cpp
  torch_checkpoint_writer.cpp
  training_data.cpp
  model_manifest_writer.cpp
  model_training.cpp
  sweep_table.cpp
  json_file.cpp)
# The checkpoint writer's CRC-32 (zlib1g-dev, in scripts/install-deps.sh).
target_link_libraries(aubs_core PRIVATE ZLIB::ZLIB)
