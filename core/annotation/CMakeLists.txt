target_sources(aubs_core PRIVATE
  annotation.cpp
  annotation_document.cpp
  annotation_json.cpp
  edit.cpp
  facs.cpp
  eaf_reader.cpp
  eaf_scanner.cpp
  eaf_writer.cpp
  tab_export.cpp
  intervals.cpp
  metrics_windows.cpp
  recording_windows.cpp
  agreement.cpp
  auto_annotate.cpp)
