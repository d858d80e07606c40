# The generated files of the I/O benchmark, shared with bench_dataset. They write .npy files
# through tests/npy_fixture.h, the layout the reader tests use.
add_library(aubs_bench_generated STATIC generated_files.cpp)
target_link_libraries(aubs_bench_generated PUBLIC aubs_core)
target_include_directories(aubs_bench_generated PRIVATE ${PROJECT_SOURCE_DIR}/tests)

aubs_add_bench(bench_io bench_io.cpp LIBS aubs_bench_generated)
