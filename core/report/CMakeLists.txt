target_sources(aubs_core PRIVATE
  svg_plot.cpp
  report_document.cpp
  provenance.cpp
  metrics_report.cpp
  report_files.cpp)
# The PDF needs Qt Gui, which core does not link: its own library, built with the GUI.
if(TARGET Qt6::Gui AND TARGET Qt6::Svg)
  add_subdirectory(pdf)
endif()
