# aubs_core: everything that runs headless. Qt Core, Eigen and OpenCV only: no Qt GUI or Widgets.
# Each area below adds its own sources (one folder, one purpose):
#   model/      tracks, recordings, vocabularies, name normalisation
#   io/         readers and writers of every file format, format detection, the atomic writer
#   video/      frame-accurate video decoding and probing
#   align/      signal processing and lag estimation
#   metrics/    the paper's metrics and better ones beside them
#   infer/      GRU inference and checkpoint reading
#   train/      training: BPTT, Adam, schedules, the split, the data, checkpoint and manifest writers
#   avatar/     glTF loading and morph-target evaluation
#   render/     offscreen VTK rendering: its own library (aubs_render), not in the headless build
#   report/     comparison reports
#   project/    project files (.aubs) and crash recovery
#   audio/      audio decoding (FFmpeg), speech measures, the waveform peak cache
#   live/       Live Link Face network stream, raw captures, recorded takes
#   annotation/ tiers, FACS vocabularies, ELAN .eaf, agreement
#   i18n/       the translators and compiled catalogues: its own library (aubs_i18n); .ts in translations/
add_library(aubs_core STATIC)
target_include_directories(aubs_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(aubs_core PUBLIC Qt6::Core Qt6::Concurrent Eigen3::Eigen ${OpenCV_LIBS})
target_compile_definitions(aubs_core PUBLIC AUBS_VERSION="${PROJECT_VERSION}")
set_target_properties(aubs_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

aubs_add_areas(model io video audio align metrics infer train avatar report project annotation live i18n)
# render/ draws with VTK through X11: the headless build (AUBS_BUILD_GUI=OFF) has neither.
if(AUBS_BUILD_GUI)
  aubs_add_areas(render)
endif()
