# Lag estimation and alignment: the paper's method exactly, and better ones beside it.
target_sources(aubs_core PRIVATE
  smoothing.cpp
  cross_correlation.cpp
  channel_pairs.cpp
  lag_estimator.cpp
  paper_correction.cpp
  lag_table.cpp)
