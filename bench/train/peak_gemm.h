#pragma once
// The machine's floating-point peak as a well-tuned library reaches it: a big single-precision
// Eigen GEMM on each of `threads` threads at once, compiled for this CPU (AVX2 + FMA; see
// CMakeLists.txt), in FLOP per second for all threads together.

double measurePeakGemmFlops(int threads, double seconds);
