target_sources(aubs_core PRIVATE
  file_error.cpp
  file_bytes.cpp
  csv_reader.cpp
  decimal.cpp
  track_builder.cpp
  timecode.cpp
  blendshape_columns.cpp
  openface_reader.cpp
  livelinkface_reader.cpp
  blendshape_table_reader.cpp
  emotalk_npy_reader.cpp
  json_blendshape_readers.cpp
  timecode_table.cpp
  format.cpp
  blendshape_writer.cpp
  video_probe.cpp
  batch_loader.cpp)
