#include "core/infer/gru_kernel.h"

#include <algorithm>
#include <cstring>

// This file is compiled with -ffp-contract=fast (see CMakeLists.txt) so that a * b + c in the
// vector code below becomes one fused multiply-add in the AVX2 clone.

namespace aubs::infer {

namespace {

using v8sf = float __attribute__((vector_size(32)));
using v8si = int __attribute__((vector_size(32)));

inline __attribute__((always_inline)) v8sf load(const float *p)
{
    v8sf v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

inline __attribute__((always_inline)) void store(float *p, v8sf v)
{
    std::memcpy(p, &v, sizeof v);
}

inline __attribute__((always_inline)) v8sf splat(float s)
{
    return v8sf{} + s;
}

// exp(x) for x in [-87.3, 88.7] (clamped outside), Cephes' expf polynomial: relative error
// about 2e-7, well inside the 1e-5 parity with PyTorch's libm-based sigmoid and tanh.
inline __attribute__((always_inline)) v8sf vexp(v8sf x)
{
    x = x < splat(88.3762626647949f) ? x : splat(88.3762626647949f);
    x = x > splat(-87.3365447504f) ? x : splat(-87.3365447504f);
    // n = round(x / ln 2) by the 1.5 * 2^23 trick, exact for |n| < 2^22.
    const v8sf magic = splat(12582912.0f);
    const v8sf n = (x * splat(1.44269504088896341f) + magic) - magic;
    x = x - n * splat(0.693359375f);
    x = x - n * splat(-2.12194440e-4f);
    v8sf p = splat(1.9875691500e-4f);
    p = p * x + splat(1.3981999507e-3f);
    p = p * x + splat(8.3334519073e-3f);
    p = p * x + splat(4.1665795894e-2f);
    p = p * x + splat(1.6666665459e-1f);
    p = p * x + splat(5.0000001201e-1f);
    p = p * (x * x) + x + splat(1.0f);
    const v8si bits = (__builtin_convertvector(n, v8si) + 127) << 23;
    v8sf scale;
    std::memcpy(&scale, &bits, sizeof scale);
    return p * scale;
}

inline __attribute__((always_inline)) v8sf vsigmoid(v8sf x)
{
    return splat(1.0f) / (splat(1.0f) + vexp(-x));
}

// tanh(x) = 1 - 2 / (1 + e^{2x}); absolute error ~1e-7 near 0, exact limits at +-1.
inline __attribute__((always_inline)) v8sf vtanh(v8sf x)
{
    return splat(1.0f) - splat(2.0f) / (splat(1.0f) + vexp(x + x));
}

template <int B>
inline __attribute__((always_inline)) void stepTile(const PackedRecurrentWeights &w, const GruStepColumn *col)
{
    const int P = w.paddedHidden;
    const float *packed = w.weights.data.data();
    for (int q = 0; q < P / kGruLanes; ++q) {
        v8sf accR[B], accZ[B], accN[B];
        for (int c = 0; c < B; ++c)
            accR[c] = accZ[c] = accN[c] = v8sf{};
        const float *wp = packed + size_t(q) * size_t(P) * 3 * kGruLanes;
        for (int k = 0; k < P; ++k, wp += 3 * kGruLanes) {
            const v8sf wr = load(wp), wz = load(wp + kGruLanes), wn = load(wp + 2 * kGruLanes);
#pragma GCC unroll 4
            for (int c = 0; c < B; ++c) {
                const float h = col[c].previous[k];
                accR[c] += wr * h;
                accZ[c] += wz * h;
                accN[c] += wn * h;
            }
        }
        const int o = q * kGruLanes;
        const v8sf bn = load(w.hiddenBiasN.data.data() + o);
        for (int c = 0; c < B; ++c) {
            const float *in = col[c].inputGates;
            const v8sf r = vsigmoid(accR[c] + load(in + o));
            const v8sf z = vsigmoid(accZ[c] + load(in + P + o));
            const v8sf n = vtanh(load(in + 2 * P + o) + r * (accN[c] + bn));
            const v8sf h = load(col[c].previous + o);
            store(col[c].next + o, (splat(1.0f) - z) * n + z * h);
            if (float *g = col[c].gates) {
                store(g + o, r);
                store(g + P + o, z);
                store(g + 2 * P + o, n);
                store(g + 3 * P + o, accN[c] + bn);
            }
        }
    }
}

// dh = outputGrad + carry through the gate equations of stepTile, then
// carryOut = z * dh + W_hh^T [da_r, da_z, dhn], two blocks of units per pass for enough
// independent FMA chains.
template <int B>
inline __attribute__((always_inline)) void backwardTile(const PackedTransposedRecurrentWeights &w,
                                                        const GruBackwardColumn *col)
{
    const int P = w.paddedHidden;
    for (int c = 0; c < B; ++c) {
        const float *g = col[c].gates;
        float *d = col[c].gateGrad;
        for (int o = 0; o < P; o += kGruLanes) {
            const v8sf r = load(g + o), z = load(g + P + o), n = load(g + 2 * P + o), hn = load(g + 3 * P + o);
            const v8sf dh = load(col[c].outputGrad + o) + load(col[c].carry + o);
            const v8sf one = splat(1.0f);
            const v8sf dan = dh * (one - z) * (one - n * n);
            const v8sf daz = dh * (load(col[c].previous + o) - n) * z * (one - z);
            const v8sf dar = dan * hn * r * (one - r);
            store(d + o, dar);
            store(d + P + o, daz);
            store(d + 2 * P + o, dan * r);
            store(d + 3 * P + o, dan);
            store(col[c].carryOut + o, dh * z);
        }
    }
    const float *packed = w.weights.data.data();
    const int rows = 3 * P;
    const int blocks = P / kGruLanes;
    int q = 0;
    for (; q + 1 < blocks; q += 2) {
        v8sf acc0[B], acc1[B];
        for (int c = 0; c < B; ++c) {
            acc0[c] = load(col[c].carryOut + q * kGruLanes);
            acc1[c] = load(col[c].carryOut + (q + 1) * kGruLanes);
        }
        const float *wp0 = packed + size_t(q) * size_t(rows) * kGruLanes;
        const float *wp1 = wp0 + size_t(rows) * kGruLanes;
        for (int j = 0; j < rows; ++j) {
            const v8sf w0 = load(wp0 + size_t(j) * kGruLanes), w1 = load(wp1 + size_t(j) * kGruLanes);
#pragma GCC unroll 4
            for (int c = 0; c < B; ++c) {
                const float dg = col[c].gateGrad[j];
                acc0[c] += w0 * dg;
                acc1[c] += w1 * dg;
            }
        }
        for (int c = 0; c < B; ++c) {
            store(col[c].carryOut + q * kGruLanes, acc0[c]);
            store(col[c].carryOut + (q + 1) * kGruLanes, acc1[c]);
        }
    }
    for (; q < blocks; ++q) {
        v8sf acc[B];
        for (int c = 0; c < B; ++c)
            acc[c] = load(col[c].carryOut + q * kGruLanes);
        const float *wp = packed + size_t(q) * size_t(rows) * kGruLanes;
        for (int j = 0; j < rows; ++j) {
            const v8sf wv = load(wp + size_t(j) * kGruLanes);
            for (int c = 0; c < B; ++c)
                acc[c] += wv * col[c].gateGrad[j];
        }
        for (int c = 0; c < B; ++c)
            store(col[c].carryOut + q * kGruLanes, acc[c]);
    }
}

// A (rows x K slab) times B^T (K x Cols) into C, rows = 8 * R, Cols <= 6 broadcast columns.
template <int R, int Cols>
inline __attribute__((always_inline)) void outerProductTile(float *c, int ldc, const float *a, int lda, const float *b,
                                                            int ldb, int k)
{
    v8sf acc[R][Cols];
    for (int r = 0; r < R; ++r)
        for (int j = 0; j < Cols; ++j)
            acc[r][j] = v8sf{};
    for (int t = 0; t < k; ++t) {
        v8sf av[R];
        for (int r = 0; r < R; ++r)
            av[r] = load(a + size_t(t) * size_t(lda) + r * kGruLanes);
        const float *bt = b + size_t(t) * size_t(ldb);
        for (int j = 0; j < Cols; ++j) {
            const v8sf bv = splat(bt[j]);
            for (int r = 0; r < R; ++r)
                acc[r][j] += av[r] * bv;
        }
    }
    for (int j = 0; j < Cols; ++j)
        for (int r = 0; r < R; ++r) {
            float *cp = c + size_t(j) * size_t(ldc) + r * kGruLanes;
            store(cp, load(cp) + acc[r][j]);
        }
}

template <int R>
inline __attribute__((always_inline)) void outerProductRows(float *c, int ldc, const float *a, int lda, const float *b,
                                                            int ldb, int n, int k)
{
    int j = 0;
    for (; j + 6 <= n; j += 6)
        outerProductTile<R, 6>(c + size_t(j) * size_t(ldc), ldc, a, lda, b + j, ldb, k);
    switch (n - j) {
    case 5: outerProductTile<R, 5>(c + size_t(j) * size_t(ldc), ldc, a, lda, b + j, ldb, k); break;
    case 4: outerProductTile<R, 4>(c + size_t(j) * size_t(ldc), ldc, a, lda, b + j, ldb, k); break;
    case 3: outerProductTile<R, 3>(c + size_t(j) * size_t(ldc), ldc, a, lda, b + j, ldb, k); break;
    case 2: outerProductTile<R, 2>(c + size_t(j) * size_t(ldc), ldc, a, lda, b + j, ldb, k); break;
    case 1: outerProductTile<R, 1>(c + size_t(j) * size_t(ldc), ldc, a, lda, b + j, ldb, k); break;
    default: break;
    }
}

}  // namespace

PackedRecurrentWeights packRecurrentWeights(const Eigen::MatrixXf &weightHh, const Eigen::VectorXf &biasHh)
{
    const int H = int(weightHh.cols());
    PackedRecurrentWeights w;
    w.hidden = H;
    w.paddedHidden = (H + kGruLanes - 1) / kGruLanes * kGruLanes;
    const int P = w.paddedHidden;
    w.weights.data.assign(size_t(P) * size_t(P) * 3, 0.0f);
    w.hiddenBiasN.data.assign(size_t(P), 0.0f);
    for (int q = 0; q < P / kGruLanes; ++q)
        for (int k = 0; k < H; ++k)
            for (int g = 0; g < 3; ++g)
                for (int l = 0; l < kGruLanes; ++l) {
                    const int unit = q * kGruLanes + l;
                    if (unit < H)
                        w.weights.data[((size_t(q) * P + k) * 3 + g) * kGruLanes + l] = weightHh(g * H + unit, k);
                }
    for (int j = 0; j < H; ++j)
        w.hiddenBiasN.data[size_t(j)] = biasHh(2 * H + j);
    return w;
}

PackedTransposedRecurrentWeights packRecurrentWeightsTransposed(const Eigen::MatrixXf &weightHh)
{
    const int H = int(weightHh.cols());
    PackedTransposedRecurrentWeights w;
    w.hidden = H;
    w.paddedHidden = (H + kGruLanes - 1) / kGruLanes * kGruLanes;
    const int P = w.paddedHidden;
    w.weights.data.assign(size_t(P) * size_t(P) * 3, 0.0f);
    for (int q = 0; q < P / kGruLanes; ++q)
        for (int g = 0; g < 3; ++g)
            for (int j = 0; j < H; ++j)
                for (int l = 0; l < kGruLanes; ++l) {
                    const int unit = q * kGruLanes + l;
                    if (unit < H)
                        w.weights.data[(size_t(q) * 3 * P + size_t(g * P + j)) * kGruLanes + l] = weightHh(g * H + j, unit);
                }
    return w;
}

__attribute__((target_clones("arch=x86-64-v3", "default")))
void gruStepBackward(const PackedTransposedRecurrentWeights &w, const GruBackwardColumn *columns, int count)
{
    switch (count) {
    case 1: backwardTile<1>(w, columns); break;
    case 2: backwardTile<2>(w, columns); break;
    case 3: backwardTile<3>(w, columns); break;
    default: backwardTile<4>(w, columns); break;
    }
}

__attribute__((target_clones("arch=x86-64-v3", "default")))
void accumulateOuterProducts(float *c, int ldc, const float *a, int lda, const float *b, int ldb, int m, int n, int k)
{
    // Frames in chunks so that the A slab of a row block stays in L1 while it meets every column.
    constexpr int kChunk = 256;
    for (int t0 = 0; t0 < k; t0 += kChunk) {
        const int kc = std::min(kChunk, k - t0);
        const float *at = a + size_t(t0) * size_t(lda);
        const float *bt = b + size_t(t0) * size_t(ldb);
        int i = 0;
        for (; i + 2 * kGruLanes <= m; i += 2 * kGruLanes)
            outerProductRows<2>(c + i, ldc, at + i, lda, bt, ldb, n, kc);
        if (i < m)
            outerProductRows<1>(c + i, ldc, at + i, lda, bt, ldb, n, kc);
    }
}

__attribute__((target_clones("arch=x86-64-v3", "default")))
void gruStep(const PackedRecurrentWeights &w, const GruStepColumn *columns, int count)
{
    switch (count) {
    case 1: stepTile<1>(w, columns); break;
    case 2: stepTile<2>(w, columns); break;
    case 3: stepTile<3>(w, columns); break;
    default: stepTile<4>(w, columns); break;
    }
}

}  // namespace aubs::infer
