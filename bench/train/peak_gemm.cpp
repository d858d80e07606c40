#include "peak_gemm.h"

#include <Eigen/Core>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

double measurePeakGemmFlops(int threads, double seconds)
{
    constexpr int n = 1024;
    std::atomic<long> products{0};
    auto work = [&] {
        const Eigen::MatrixXf a = Eigen::MatrixXf::Random(n, n), b = Eigen::MatrixXf::Random(n, n);
        Eigen::MatrixXf c(n, n);
        c.noalias() = a * b;  // warm-up
        const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (std::chrono::steady_clock::now() < end) {
            c.noalias() = a * b;
            ++products;
        }
    };
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back(work);
    work();
    for (auto &t : pool)
        t.join();
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return double(products) * 2.0 * n * n * n / elapsed;
}
