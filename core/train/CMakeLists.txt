target_sources(aubs_core PRIVATE
  gru_trainer.cpp
  adam.cpp
  schedule.cpp
  training_run.cpp)
