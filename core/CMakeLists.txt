# aubs_core: everything that runs headless. Qt Core, Eigen and OpenCV only: no Qt GUI or Widgets.
# Each area below adds its own sources (one folder, one purpose):
#   model/   tracks, recordings, vocabularies, name normalisation
#   io/      readers and writers of every file format, format detection
#   align/   signal processing and lag estimation
#   metrics/ the paper's metrics and better ones beside them
#   infer/   GRU inference and checkpoint reading
#   avatar/  glTF loading and morph-target evaluation
#   report/  comparison reports
#   project/ project files (.aubs)
#   audio/   audio decoding (FFmpeg), speech measures, the waveform peak cache
add_library(aubs_core STATIC)
target_include_directories(aubs_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(aubs_core PUBLIC Qt6::Core Qt6::Concurrent Eigen3::Eigen ${OpenCV_LIBS})
target_compile_definitions(aubs_core PUBLIC AUBS_VERSION="${PROJECT_VERSION}")
set_target_properties(aubs_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

foreach(area model io video audio align metrics infer avatar render report project annotation)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  endif()
endforeach()
