aubs_add_bench(bench_train bench_train.cpp peak_gemm.cpp)
# The peak reference is Eigen at its best on this machine: compiled for the CPU it runs on
# (the library itself stays baseline x86-64 with AVX2 clones of its kernels).
set_source_files_properties(peak_gemm.cpp PROPERTIES COMPILE_OPTIONS "-march=native;-Wno-maybe-uninitialized")
