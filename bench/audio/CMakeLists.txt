aubs_add_bench(bench_waveform bench_waveform.cpp LIBS aubs_widgets)
aubs_add_bench(bench_av_sync bench_av_sync.cpp LIBS aubs_widgets)
target_include_directories(bench_av_sync PRIVATE "${PROJECT_SOURCE_DIR}/tests")
