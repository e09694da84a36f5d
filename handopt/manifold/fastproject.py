"""Fast projection through the back constraint, with a proven bound on what it leaves out.

``x(y) = sum_n a_n exp(-gamma/2 |y - y_n|^2)`` is a sum of RBF bumps over the N training poses.

Skipping (rigorous)
    The training poses are grouped into k-means clusters (centre ``c_k``, radius ``r_k``, mass
    ``m_k = max_j sum_{n in k} |a_nj|``).  For a query at distance ``D_k`` from ``c_k`` the
    triangle inequality gives ``|y - y_n| >= max(0, D_k - r_k)`` for every member, so the whole
    cluster contributes at most ``m_k exp(-gamma/2 max(0, D_k - r_k)^2)`` per latent coordinate.
    ``tol`` is shared between the clusters (``tol_k``, proportional to ``sqrt(m_k)``); cluster k
    is skipped when its bound is below ``tol_k``, i.e. when ``D_k >= r_k + L_k``, so whatever
    is skipped adds up to at most ``tol``.  Queries whose bounds summed over all clusters (or
    over coarse groups of clusters) stay below ``tol`` skip everything and project to 0: the
    poses of random hands, far from every human pose, cost little more than the bound.
    Distances for these decisions come from float32 GEMMs, made conservative by a rounding bound.

Evaluation (float32 distances, float64 accumulation)
    The needed (query, cluster) pairs are evaluated exactly.  Queries are grouped by a reference
    point ``c`` near them (a coarse k-means of the centres) and shifted by it: ``u = y - c``,
    ``v_n = y_n - c``, so that
    ``exp(-gamma/2 |y - y_n|^2) = exp(-gamma/2 |u|^2) * exp(gamma u.v_n - gamma/2 |v_n|^2)``.
    The second factor's exponent comes out of one float32 GEMM on small numbers
    (``[gamma u, 1] @ [v_n; -gamma/2 |v_n|^2]``); the first is a float64 per-query factor.
    Per reference the clusters are stored ordered by distance from it, so the clusters a query
    needs form (nearly) a prefix and a block of queries needs one GEMM over a contiguous slice.
    ``sum_n a_n exp(.)`` must be accumulated in float64: ``sum_n |a_n|`` is ~2400 per latent
    coordinate while ``|x| <= 2`` (massive cancellation), and float32 products and partial sums
    lose ~5e-5 latent units.  A small C kernel (compiled on first use with the system C
    compiler, AVX-512 where available; ``HANDOPT_NATIVE=0`` disables it) fuses the whole block:
    float32 dot products of 4 queries against a tile of 16 centres held in registers, exp, and
    the float64 multiply-accumulate, so the exponent matrix never goes to memory (the GEMM's
    inner dimension is only 64, so a library GEMM mostly streams its output: measured 53-61
    GFLOP/s of a 90 GFLOP/s core); blocks run in worker threads (the kernel releases the GIL).
    Prefixes are rounded up to whole tiles (the extra centres are evaluated exactly).  Without
    the compiled kernel a torch GEMM + exp-accumulate does the same (slower, same result to
    rounding).

AMX path (Intel CPUs with AMX-BF16 on Linux; ``HANDOPT_AMX=0`` disables it)
    The dot products go to the tile unit.  It multiplies bfloat16 (8 significant bits) with
    float32 accumulation, so each float32 operand is split into three bfloat16 parts
    ``x = h + m + l`` and the six products down to 2^-16 (hh, hm, mh, hl, lh, mm) are summed:
    the exponents come out as accurate as a float32 GEMM's (measured closer to float64).  Per
    step the kernel multiplies 32 queries by 32 centres in four accumulator tiles while the
    vector units exponentiate and accumulate (float64) the previous step.  Each group of 32
    queries runs to its own prefix of centres.  The plan's per-row pass (nearest cluster, needed
    clusters, prefix end, the few-cluster bound) and the split of the query rows are compiled
    too and run in the worker threads, so little is left to Python per chunk.

Limits: the back-constraint kernel is wide compared with the spread of the human poses
(``gamma_bc`` = 2: a human-like pose still needs ~60-90 % of the centres at ``tol`` = 5e-5),
so for human-like poses skipping saves little and the speed is that of the kernel; the large
gains from skipping are for poses far from the human data.  Measured by ``handopt bench``.

Cell certification
    The AI only needs each point's grid cell.  :meth:`FastProjector.cells` returns the cell of
    every point, recomputing with the dense float64 projection the few points whose fast
    projection lies within ``margin`` (+ ``tol``) of a cell boundary, so the occupied cells are
    those of the dense projection whenever the fast projection's error is below ``margin``.
"""
from __future__ import annotations

import ctypes
import hashlib
import math
import os
import platform
import shutil
import subprocess
import tempfile
import threading
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import torch

__all__ = ["FastProjector", "native_kernel_available", "amx_kernel_available", "kernel_name", "dense_project"]

DEFAULT_TOL = 5e-5          # skipped mass per latent coordinate (rigorous part of the error)
DEFAULT_MARGIN = 1e-4       # cell certification margin (the accuracy target)

# ---------------------------------------------------------------------------------------------
# fused exp + float64 accumulate kernel
# ---------------------------------------------------------------------------------------------
_C_EXP = r"""
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#if defined(__AVX512F__)
#include <immintrin.h>
/* exp(x) = p * 2^k: k = round(x / ln 2) (returned in *k) and p = exp(x - k ln 2) by polynomial. */
static inline __m512 vexp16_poly(__m512 x, __m512* k_out) {
    const __m512 k = _mm512_roundscale_ps(_mm512_mul_ps(x, _mm512_set1_ps(1.44269504088896341f)),
                                          _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    __m512 r = _mm512_fnmadd_ps(k, _mm512_set1_ps(0.693359375f), x);
    r = _mm512_fnmadd_ps(k, _mm512_set1_ps(-2.12194440e-4f), r);
    __m512 p = _mm512_set1_ps(1.9875691500E-4f);
    p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(1.3981999507E-3f));
    p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(8.3334519073E-3f));
    p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(4.1665795894E-2f));
    p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(1.6666665459E-1f));
    p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(5.0000001201E-1f));
    *k_out = k;
    return _mm512_fmadd_ps(p, _mm512_mul_ps(r, r), _mm512_add_ps(r, _mm512_set1_ps(1.0f)));
}
/* exp clamped to [-87, 88], the power of two built in the exponent bits. */
static inline __m512 vexp16(__m512 x) {
    x = _mm512_max_ps(x, _mm512_set1_ps(-87.0f));
    x = _mm512_min_ps(x, _mm512_set1_ps(88.0f));
    __m512 k;
    const __m512 p = vexp16_poly(x, &k);
    __m512i e = _mm512_slli_epi32(_mm512_add_epi32(_mm512_cvtps_epi32(k), _mm512_set1_epi32(127)), 23);
    return _mm512_mul_ps(p, _mm512_castsi512_ps(e));
}
#endif
static inline float sexp(float x) {
    if (x < -87.0f) x = -87.0f;
    if (x > 88.0f) x = 88.0f;
    const float magic = 12582912.0f; /* 1.5 * 2^23: round to nearest */
    float t = x * 1.44269504088896341f + magic;
    float k = t - magic;
    float r = x - k * 0.693359375f;
    r = r - k * -2.12194440e-4f;
    float p = 1.9875691500E-4f;
    p = p * r + 1.3981999507E-3f;
    p = p * r + 8.3334519073E-3f;
    p = p * r + 4.1665795894E-2f;
    p = p * r + 1.6666665459E-1f;
    p = p * r + 5.0000001201E-1f;
    p = p * (r * r) + (r + 1.0f);
    int32_t ki = (int32_t)k;
    int32_t bits = (ki + 127) << 23;
    float s; memcpy(&s, &bits, 4);
    return p * s;
}
"""

_C_SOURCE = _C_EXP + r"""
/* out[i, 0..2] = sum_n exp(E[i, n]) * W[0..2, n]   (float32 exp, float64 products and sums) */
void handopt_expacc(const float* E, int64_t ld, int64_t B, int64_t N, const double* W, int64_t ldw, double* out) {
    const double* w0 = W; const double* w1 = W + ldw; const double* w2 = W + 2 * ldw;
    for (int64_t i = 0; i < B; ++i) {
        const float* e = E + i * ld;
        double s0 = 0.0, s1 = 0.0, s2 = 0.0;
        int64_t n = 0;
#if defined(__AVX512F__)
        __m512d a0 = _mm512_setzero_pd(), b0 = _mm512_setzero_pd(), a1 = _mm512_setzero_pd();
        __m512d b1 = _mm512_setzero_pd(), a2 = _mm512_setzero_pd(), b2 = _mm512_setzero_pd();
        for (; n + 16 <= N; n += 16) {
            __m512 v = vexp16(_mm512_loadu_ps(e + n));
            __m512d lo = _mm512_cvtps_pd(_mm512_castps512_ps256(v));
            __m512d hi = _mm512_cvtps_pd(_mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(v), 1)));
            a0 = _mm512_fmadd_pd(lo, _mm512_loadu_pd(w0 + n), a0); b0 = _mm512_fmadd_pd(hi, _mm512_loadu_pd(w0 + n + 8), b0);
            a1 = _mm512_fmadd_pd(lo, _mm512_loadu_pd(w1 + n), a1); b1 = _mm512_fmadd_pd(hi, _mm512_loadu_pd(w1 + n + 8), b1);
            a2 = _mm512_fmadd_pd(lo, _mm512_loadu_pd(w2 + n), a2); b2 = _mm512_fmadd_pd(hi, _mm512_loadu_pd(w2 + n + 8), b2);
        }
        s0 = _mm512_reduce_add_pd(_mm512_add_pd(a0, b0));
        s1 = _mm512_reduce_add_pd(_mm512_add_pd(a1, b1));
        s2 = _mm512_reduce_add_pd(_mm512_add_pd(a2, b2));
#endif
        for (; n < N; ++n) {
            double v = (double)sexp(e[n]);
            s0 += v * w0[n]; s1 += v * w1[n]; s2 += v * w2[n];
        }
        out[3 * i] = s0; out[3 * i + 1] = s1; out[3 * i + 2] = s2;
    }
}
/* Fingertip pose vectors by forward kinematics along each digit's palm -> tip path (the compiled
   form of handopt.kinematics.TipKinematics.encode, float64 throughout).  ops (nops, 2): (kind,
   index) with kind 0 = right-multiply by the constant transform consts[index] (4 x 4 row-major),
   kind 1 = rotate about the running z axis by joint angle index; digit d's ops are
   ops[dstart[d] .. dstart[d + 1]), the first a constant.  cs, sn (nj, B): cos and sin of the joint
   angles (row stride ld).  The running transform is kept as S = its 3 x 4 part by columns (x, y, z, t) for a
   block of samples, so every step vectorises over the samples.  out (B, 12 ndig): per digit
   [t * scale, x, y, z columns]. */
void handopt_fk(const int64_t* ops, const int64_t* dstart, int64_t ndig, const double* consts,
                const double* cs, const double* sn, int64_t ld, int64_t B, double scale, double* out) {
    enum { BLK = 64 };
    double S[12][BLK], N[12][BLK];
    for (int64_t b0 = 0; b0 < B; b0 += BLK) {
        const int64_t nb = B - b0 < BLK ? B - b0 : BLK;
        for (int64_t d = 0; d < ndig; ++d) {
            for (int64_t o = dstart[d]; o < dstart[d + 1]; ++o) {
                const int64_t kind = ops[2 * o], idx = ops[2 * o + 1];
                if (kind == 0) {
                    const double* C = consts + 16 * idx;
                    if (o == dstart[d]) {
                        for (int r = 0; r < 4; ++r)
                            for (int c = 0; c < 3; ++c)
                                for (int64_t b = 0; b < nb; ++b) S[3 * r + c][b] = C[4 * c + r];
                    } else {
                        for (int j = 0; j < 4; ++j) {
                            const double c0 = C[j], c1 = C[4 + j], c2 = C[8 + j], c3 = C[12 + j];
                            for (int c = 0; c < 3; ++c)
                                for (int64_t b = 0; b < nb; ++b)
                                    N[3 * j + c][b] = c0 * S[c][b] + c1 * S[3 + c][b] + c2 * S[6 + c][b] + c3 * S[9 + c][b];
                        }
                        memcpy(S, N, sizeof S);
                    }
                } else {
                    const double* co = cs + idx * ld + b0;
                    const double* si = sn + idx * ld + b0;
                    for (int c = 0; c < 3; ++c)
                        for (int64_t b = 0; b < nb; ++b) {
                            const double x = S[c][b], y = S[3 + c][b];
                            S[c][b] = x * co[b] + y * si[b];
                            S[3 + c][b] = y * co[b] - x * si[b];
                        }
                }
            }
            for (int64_t b = 0; b < nb; ++b) {
                double* w = out + (b0 + b) * 12 * ndig + 12 * d;
                w[0] = S[9][b] * scale; w[1] = S[10][b] * scale; w[2] = S[11][b] * scale;
                for (int r = 0; r < 9; ++r) w[3 + r] = S[r][b];
            }
        }
    }
}
/* Fused: out[i, 0..2] = sum_n exp(U[i] . V_n) * W[0..2, n] over ntiles tiles of 16 centres, without
   materialising the (B, n) exponents.  U (B, K) float32 rows; VT (ntiles, K, 16): tile t holds
   V[16t + j][d] at [t][d][j]; W (3, ldw) float64 with ldw >= 16 ntiles (zero-padded). */
static void fused_rows1(const float* u, int64_t K, const float* VT, int64_t ntiles, const double* W,
                        int64_t ldw, double* o) {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0;
    float e[16];
    for (int64_t t = 0; t < ntiles; ++t) {
        const float* vt = VT + t * K * 16;
        for (int j = 0; j < 16; ++j) e[j] = 0.0f;
        for (int64_t d = 0; d < K; ++d) {
            const float ud = u[d];
            for (int j = 0; j < 16; ++j) e[j] += ud * vt[d * 16 + j];
        }
        for (int j = 0; j < 16; ++j) {
            const double v = (double)sexp(e[j]);
            const int64_t n = t * 16 + j;
            s0 += v * W[n]; s1 += v * W[ldw + n]; s2 += v * W[2 * ldw + n];
        }
    }
    o[0] = s0; o[1] = s1; o[2] = s2;
}
void handopt_fused(const float* U, int64_t B, int64_t K, const float* VT, int64_t ntiles, const double* W,
                   int64_t ldw, double* out) {
    int64_t i = 0;
#if defined(__AVX512F__)
    /* Loop order: blocks of TB tiles outside, groups of 4 queries inside, so a block of centres
       (TB * 4 KiB) is read from cache once per query group instead of streaming every tile of the
       prefix per group; the 12 float64 accumulators of each group live in acc between blocks. */
    const int64_t TB = 16;
    const double* w0 = W; const double* w1 = W + ldw; const double* w2 = W + 2 * ldw;
    const int64_t B4 = B - B % 4;
    double* acc = (double*)calloc((size_t)(B4 > 0 ? B4 : 1) * 24, sizeof(double));
    if (acc != NULL) {
        for (int64_t tb = 0; tb < ntiles; tb += TB) {
            const int64_t te = tb + TB < ntiles ? tb + TB : ntiles;
            for (i = 0; i < B4; i += 4) {
                const float* u0 = U + i * K; const float* u1 = u0 + K; const float* u2 = u1 + K; const float* u3 = u2 + K;
                double* ac = acc + i * 24;
                __m512d s00 = _mm512_loadu_pd(ac), s01 = _mm512_loadu_pd(ac + 8), s02 = _mm512_loadu_pd(ac + 16);
                __m512d s10 = _mm512_loadu_pd(ac + 24), s11 = _mm512_loadu_pd(ac + 32), s12 = _mm512_loadu_pd(ac + 40);
                __m512d s20 = _mm512_loadu_pd(ac + 48), s21 = _mm512_loadu_pd(ac + 56), s22 = _mm512_loadu_pd(ac + 64);
                __m512d s30 = _mm512_loadu_pd(ac + 72), s31 = _mm512_loadu_pd(ac + 80), s32 = _mm512_loadu_pd(ac + 88);
                for (int64_t t = tb; t < te; ++t) {
                    const float* vt = VT + t * K * 16;
                    __m512 a0 = _mm512_setzero_ps(), a1 = _mm512_setzero_ps(), a2 = _mm512_setzero_ps(), a3 = _mm512_setzero_ps();
                    for (int64_t d = 0; d < K; ++d) {
                        const __m512 v = _mm512_loadu_ps(vt + d * 16);
                        a0 = _mm512_fmadd_ps(_mm512_set1_ps(u0[d]), v, a0);
                        a1 = _mm512_fmadd_ps(_mm512_set1_ps(u1[d]), v, a1);
                        a2 = _mm512_fmadd_ps(_mm512_set1_ps(u2[d]), v, a2);
                        a3 = _mm512_fmadd_ps(_mm512_set1_ps(u3[d]), v, a3);
                    }
                    const int64_t n = t * 16;
                    const __m512d w0l = _mm512_loadu_pd(w0 + n), w0h = _mm512_loadu_pd(w0 + n + 8);
                    const __m512d w1l = _mm512_loadu_pd(w1 + n), w1h = _mm512_loadu_pd(w1 + n + 8);
                    const __m512d w2l = _mm512_loadu_pd(w2 + n), w2h = _mm512_loadu_pd(w2 + n + 8);
#define HANDOPT_ACC(a, x0, x1, x2) { \
                    const __m512 ev = vexp16(a); \
                    const __m512d lo = _mm512_cvtps_pd(_mm512_castps512_ps256(ev)); \
                    const __m512d hi = _mm512_cvtps_pd(_mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(ev), 1))); \
                    x0 = _mm512_fmadd_pd(hi, w0h, _mm512_fmadd_pd(lo, w0l, x0)); \
                    x1 = _mm512_fmadd_pd(hi, w1h, _mm512_fmadd_pd(lo, w1l, x1)); \
                    x2 = _mm512_fmadd_pd(hi, w2h, _mm512_fmadd_pd(lo, w2l, x2)); }
                    HANDOPT_ACC(a0, s00, s01, s02)
                    HANDOPT_ACC(a1, s10, s11, s12)
                    HANDOPT_ACC(a2, s20, s21, s22)
                    HANDOPT_ACC(a3, s30, s31, s32)
#undef HANDOPT_ACC
                }
                _mm512_storeu_pd(ac, s00); _mm512_storeu_pd(ac + 8, s01); _mm512_storeu_pd(ac + 16, s02);
                _mm512_storeu_pd(ac + 24, s10); _mm512_storeu_pd(ac + 32, s11); _mm512_storeu_pd(ac + 40, s12);
                _mm512_storeu_pd(ac + 48, s20); _mm512_storeu_pd(ac + 56, s21); _mm512_storeu_pd(ac + 64, s22);
                _mm512_storeu_pd(ac + 72, s30); _mm512_storeu_pd(ac + 80, s31); _mm512_storeu_pd(ac + 88, s32);
            }
        }
        for (i = 0; i < B4; ++i)
            for (int k = 0; k < 3; ++k) out[3 * i + k] = _mm512_reduce_add_pd(_mm512_loadu_pd(acc + i * 24 + 8 * k));
        free(acc);
        i = B4;
    }
#endif
    for (; i < B; ++i) fused_rows1(U + i * K, K, VT, ntiles, W, ldw, out + 3 * i);
}
"""


# AMX (Intel Advanced Matrix Extensions) variant of the fused kernel: the dot products run on the
# tile unit in bfloat16 with float32 accumulation.  bfloat16 keeps 8 significant bits, so each
# float32 operand is split into three bfloat16 parts (x = h + m + l, exact to 2^-24 |x|), stored
# side by side (U3 = [Uh Um Ul], V3 = [Vh Vm Vl]), and the six products that matter are summed in
# one float32 accumulator: hh + hm + mh + hl + lh + mm (the dropped ones are below 2^-24), so the
# result is U . V to float32 accuracy (measured: closer to float64 than a float32 GEMM).
_AMX_SOURCE = _C_EXP + r"""
#include <math.h>
#include <unistd.h>
#include <sys/syscall.h>
typedef struct { uint8_t palette; uint8_t start_row; uint8_t reserved[14]; uint16_t colsb[16]; uint8_t rows[16]; } handopt_tilecfg;
/* Ask Linux for the AMX tile state (once per process); 1 when granted. */
int handopt_amx_init(void) {
    return syscall(SYS_arch_prctl, 0x1023 /* ARCH_REQ_XCOMP_PERM */, 18 /* XFEATURE_XTILEDATA */) == 0;
}
static inline uint16_t bf16_rne(float x) {  /* float32 -> bfloat16, round to nearest even (finite x) */
    uint32_t b; memcpy(&b, &x, 4);
    b += 0x7FFFu + ((b >> 16) & 1u);
    return (uint16_t)(b >> 16);
}
static inline float bf16_f(uint16_t h) { const uint32_t b = (uint32_t)h << 16; float x; memcpy(&x, &b, 4); return x; }
/* Rows of the AMX kernel's U3 = [Uh Um Ul] for U = [gamma (y - R_ref), 1, 0 ...] (float32, width K >
   D) and ss = |y - R_ref|^2, for the query rows rows[i] of Y (float64, row stride D). */
void handopt_amx_rows(const double* Y, int64_t D, const int64_t* rows, int64_t n, const double* R,
                      const int64_t* ref, double gamma, int64_t K, uint16_t* U3, double* ss) {
    for (int64_t i = 0; i < n; ++i) {
        const double* y = Y + rows[i] * D;
        const double* r = R + ref[i] * D;
        uint16_t* o = U3 + i * 3 * K;
        double s = 0.0;
        for (int64_t d = 0; d < K; ++d) {
            float x = d == D ? 1.0f : 0.0f;
            if (d < D) { const double u = y[d] - r[d]; s += u * u; x = (float)(gamma * u); }
            const uint16_t h = bf16_rne(x);
            const float rem = x - bf16_f(h);
            const uint16_t m = bf16_rne(rem);
            o[d] = h; o[K + d] = m; o[2 * K + d] = bf16_rne(rem - bf16_f(m));
        }
        ss[i] = s;
    }
}
/* The fine plan of n queries against k clusters.  D2 (n, k) float32 = |y|^2 + |c|^2 - 2 y.c from
   a GEMM, yy (n,) = |y|^2; cluster j is needed when D2 - (yy + c2_j) 1e-5 - 1e-6 (a lower bound
   on the true squared distance, the rounding bound taken off) is below thresh2_j, i.e. when
   D2 < thr_j + 1e-5 yy with thr_j = (thresh2_j + 1e-5 c2_j + 1e-6)(1 + 1e-6) (precomputed).  Per
   row: ref = cref[argmin_j D2]; cnt = clusters needed; P = the end column, in ref's order (ends
   (n_ref, k) int32), of the farthest needed cluster.  A row needing at most few clusters is
   dropped (cnt = 0) when the bound summed over all clusters, sum_j mass_j exp(-gamma/2
   max(0, sqrt(lb_j) - r_j)^2) with lb_j = max(0, D2 - (yy + c2_j) 1e-5 - 1e-6), is at most tolf. */
void handopt_amx_plan(const float* D2, int64_t n, int64_t k, const float* yy, const float* thr,
                      const int64_t* cref, const int32_t* ends, int64_t* ref, int64_t* P, int64_t* cnt,
                      const float* c2, const float* rad, const float* mass, float gamma, float tolf, int64_t few) {
    for (int64_t i = 0; i < n; ++i) {
        const float* d = D2 + i * k;
        const __m512 lim = _mm512_set1_ps(1e-5f * yy[i]);
        __m512 vmin = _mm512_set1_ps(3.0e38f);
        int64_t j = 0;
        for (; j + 16 <= k; j += 16) vmin = _mm512_min_ps(vmin, _mm512_loadu_ps(d + j));
        float dmin = _mm512_reduce_min_ps(vmin);
        for (; j < k; ++j) if (d[j] < dmin) dmin = d[j];
        int64_t best = 0;
        while (best < k - 1 && d[best] != dmin) ++best;
        const int32_t* e = ends + cref[best] * k;
        __m512i vp = _mm512_setzero_si512();
        int64_t c = 0;
        for (j = 0; j + 16 <= k; j += 16) {
            const __mmask16 m = _mm512_cmp_ps_mask(_mm512_loadu_ps(d + j), _mm512_add_ps(_mm512_loadu_ps(thr + j), lim), _CMP_LT_OQ);
            c += __builtin_popcount((unsigned)m);
            vp = _mm512_mask_max_epi32(vp, m, vp, _mm512_loadu_si512((const void*)(e + j)));
        }
        int32_t p = _mm512_reduce_max_epi32(vp);
        for (; j < k; ++j) if (d[j] < thr[j] + 1e-5f * yy[i]) { ++c; if (e[j] > p) p = e[j]; }
        if (c > 0 && c <= few) {
            double total = 0.0;
            for (j = 0; j < k; ++j) {
                float lb = d[j] - ((yy[i] + c2[j]) * 1e-5f + 1e-6f);
                lb = lb > 0.0f ? sqrtf(lb) - rad[j] : -rad[j];
                lb = lb > 0.0f ? lb : 0.0f;
                total += (double)mass[j] * exp(-0.5 * (double)gamma * (double)lb * (double)lb);
            }
            if (total * (1.0 + 1e-6) <= (double)tolf) c = 0;
        }
        ref[i] = cref[best]; P[i] = p; cnt[i] = c;
    }
}
/* exp without clamping: scalef gives 0 (not garbage) far below the float range; x <= 88. */
static inline __m512 amx_exp16(__m512 x) {
    __m512 k;
    const __m512 p = vexp16_poly(x, &k);
    return _mm512_scalef_ps(p, k);
}
#define AMX_W_ARGS const __m512d a0, const __m512d a1, const __m512d a2, const __m512d a3, \
    const __m512d b0, const __m512d b1, const __m512d b2, const __m512d b3
#define AMX_W_PASS a0, a1, a2, a3, b0, b1, b2, b3
#define AMX_W_LOAD(n) \
    a0 = _mm512_loadu_pd(w0 + (n)); a1 = _mm512_loadu_pd(w0 + (n) + 8); a2 = _mm512_loadu_pd(w0 + (n) + 16); a3 = _mm512_loadu_pd(w0 + (n) + 24); \
    b0 = _mm512_loadu_pd(w1 + (n)); b1 = _mm512_loadu_pd(w1 + (n) + 8); b2 = _mm512_loadu_pd(w1 + (n) + 16); b3 = _mm512_loadu_pd(w1 + (n) + 24);
/* exp and float64 accumulation of rows q0..q1 of a stored 2 x 2 block of tiles (32 queries x 32
   centres: cbuf[0..255] queries 0-15 x centres 0-15, +256 centres 16-31, +512/+768 queries 16-31). */
static inline __attribute__((always_inline)) void amx_expacc(const float* cbuf, int q0, int q1, double* acc, AMX_W_ARGS) {
    for (int q = q0; q < q1; ++q) {
        const float* row = cbuf + (q < 16 ? q * 16 : 512 + (q - 16) * 16);
        const __m512 e0 = amx_exp16(_mm512_load_ps(row));
        const __m512 e1 = amx_exp16(_mm512_load_ps(row + 256));
        const __m512d l0 = _mm512_cvtps_pd(_mm512_castps512_ps256(e0));
        const __m512d h0 = _mm512_cvtps_pd(_mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(e0), 1)));
        const __m512d l1 = _mm512_cvtps_pd(_mm512_castps512_ps256(e1));
        const __m512d h1 = _mm512_cvtps_pd(_mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(e1), 1)));
        double* ac = acc + q * 16;
        __m512d s0 = _mm512_loadu_pd(ac), s1 = _mm512_loadu_pd(ac + 8);
        s0 = _mm512_fmadd_pd(l0, a0, s0); s0 = _mm512_fmadd_pd(h0, a1, s0);
        s0 = _mm512_fmadd_pd(l1, a2, s0); s0 = _mm512_fmadd_pd(h1, a3, s0);
        s1 = _mm512_fmadd_pd(l0, b0, s1); s1 = _mm512_fmadd_pd(h0, b1, s1);
        s1 = _mm512_fmadd_pd(l1, b2, s1); s1 = _mm512_fmadd_pd(h1, b3, s1);
        _mm512_storeu_pd(ac, s0); _mm512_storeu_pd(ac + 8, s1);
    }
}
/* out[i, 0..1] = sum_n exp(U[i] . V_n) W[0..1, n] over the first gtiles[i / 32] tiles of 16 centres.
   U3 (B, 3K) bf16 rows [Uh Um Ul], K % 32 == 0; VB (ntiles, 3K/32, 16, 16, 2) bf16 with
   [t][c][r][j][p] = V3[16 t + j][32 c + 2 r + p] for V3 = [Vh Vm Vl] (the tile unit's
   pair-interleaved layout); gtiles: one even count per group of 32 rows; W (2, ldw) float64,
   ldw >= 16 max(gtiles), zero where padded.  Blocks of 16 centre tiles outside (read from cache
   by every group); per step 32 queries x 32 centres in four accumulator tiles, the query part
   loaded once for all the centre parts it multiplies (36 tile loads per 48 products); software-pipelined: while the tiles
   accumulate one step, the vector units exponentiate and accumulate the previous one.  A last
   group of fewer than 32 rows is copied into a zero-padded buffer.  Returns 0, or 1 on bad
   sizes, 2 when out of memory. */
int handopt_amx(const uint16_t* U3, int64_t B, int64_t K3, const uint16_t* VB, const int64_t* gtiles,
                const double* W, int64_t ldw, double* out) {
    if (B <= 0 || K3 % 96 || K3 <= 0) return 1;
    const int64_t ng = (B + 31) / 32;
    int64_t maxt = 0;
    for (int64_t g = 0; g < ng; ++g) {
        if (gtiles[g] < 0 || gtiles[g] % 2) return 1;
        if (gtiles[g] > maxt) maxt = gtiles[g];
    }
    if (ldw < 16 * maxt) return 1;
    double* acc = (double*)calloc((size_t)ng * 32 * 16, sizeof(double));
    uint16_t* tail = NULL;
    if (acc == NULL) return 2;
    if (B % 32) {
        tail = (uint16_t*)calloc((size_t)32 * K3, sizeof(uint16_t));
        if (tail == NULL) { free(acc); return 2; }
        memcpy(tail, U3 + (ng - 1) * 32 * K3, (size_t)(B % 32) * K3 * sizeof(uint16_t));
    }
    handopt_tilecfg cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.palette = 1;
    for (int i = 0; i < 8; ++i) { cfg.colsb[i] = 64; cfg.rows[i] = 16; }
    _tile_loadconfig(&cfg);
    const int64_t nk = K3 / 32;      /* 32-wide chunks of U3 / V3 */
    const int64_t np = nk / 3;       /* chunks per part */
    /* products (query part, centre part): hh hm hl, mh mm, lh; each query chunk loaded once */
    const int64_t nsteps = 6 * np;
    const int64_t TB = 16;
    const double* w0 = W; const double* w1 = W + ldw;
    float cbuf[4 * 256] __attribute__((aligned(64)));
    for (int64_t tb = 0; tb < maxt; tb += TB) {
        for (int64_t g = 0; g < ng; ++g) {
            const int64_t te = tb + TB < gtiles[g] ? tb + TB : gtiles[g];
            if (te <= tb) continue;
            const uint16_t* ua = (tail != NULL && g == ng - 1) ? tail : U3 + g * 32 * K3;
            const uint16_t* ub = ua + 16 * K3;
            double* ac = acc + g * 32 * 16;
            int prev = 0;  /* a block of products waits in cbuf */
            __m512d a0, a1, a2, a3, b0, b1, b2, b3;
            a0 = a1 = a2 = a3 = b0 = b1 = b2 = b3 = _mm512_setzero_pd();
            for (int64_t t = tb; t < te; t += 2) {
                const uint16_t* va = VB + t * nk * 512;
                const uint16_t* vb = va + nk * 512;
                _tile_zero(0); _tile_zero(1); _tile_zero(2); _tile_zero(3);
                int64_t step = 0;
                for (int pa = 0; pa < 3; ++pa) {
                    for (int64_t h = 0; h < np; ++h) {
                        const int64_t ca = pa * np + h;
                        _tile_loadd(4, ua + 32 * ca, K3 * 2);
                        _tile_loadd(5, ub + 32 * ca, K3 * 2);
                        for (int pb = 0; pb < 3 - pa; ++pb, ++step) {
                            const int64_t cb = pb * np + h;
                            _tile_loadd(6, va + 512 * cb, 64);
                            _tile_loadd(7, vb + 512 * cb, 64);
                            _tile_dpbf16ps(0, 4, 6);
                            _tile_dpbf16ps(1, 4, 7);
                            _tile_dpbf16ps(2, 5, 6);
                            _tile_dpbf16ps(3, 5, 7);
                            if (prev) amx_expacc(cbuf, (int)(step * 32 / nsteps), (int)((step + 1) * 32 / nsteps), ac, AMX_W_PASS);
                        }
                    }
                }
                _tile_stored(0, cbuf, 64); _tile_stored(1, cbuf + 256, 64);
                _tile_stored(2, cbuf + 512, 64); _tile_stored(3, cbuf + 768, 64);
                prev = 1;
                AMX_W_LOAD(t * 16)
            }
            amx_expacc(cbuf, 0, 32, ac, AMX_W_PASS);
        }
    }
    _tile_release();
    for (int64_t i = 0; i < B; ++i)
        for (int k = 0; k < 2; ++k) out[2 * i + k] = _mm512_reduce_add_pd(_mm512_loadu_pd(acc + i * 16 + 8 * k));
    free(acc);
    free(tail);
    return 0;
}
"""

_LIB = None
_FUSED = None
_FK = None
_AMX = None
_AMX_ROWS = None
_AMX_PLAN = None
_AMX_TRIED = False
_LIB_TRIED = False
_LIB_LOCK = threading.Lock()
_POOL: ThreadPoolExecutor | None = None


def _cpu_key() -> str:
    try:
        flags = [l for l in Path("/proc/cpuinfo").read_text().splitlines() if l.startswith(("flags", "model name"))][:2]
    except OSError:
        flags = []
    return platform.machine() + "|" + "|".join(flags)


def _cache_dir() -> Path:
    base = os.environ.get("HANDOPT_CACHE") or os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "handopt"


def _compile(source: str, stem: str, extra_flags: tuple = (), libs: tuple = ()):
    """ctypes handle of ``source`` built into a shared library (cached per source, compiler and
    CPU), or None when no compiler works."""
    cc = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc") or shutil.which("clang")
    if not cc:
        return None
    flags = ["-O3", "-march=native", *extra_flags, "-shared", "-fPIC"]
    key = hashlib.sha256((source + cc + " ".join(flags + list(libs)) + _cpu_key()).encode()).hexdigest()[:16]
    for d in (_cache_dir(), Path(tempfile.gettempdir()) / "handopt-cache"):
        so = d / f"{stem}-{key}.so"
        try:
            if not so.exists():
                d.mkdir(parents=True, exist_ok=True)
                with tempfile.TemporaryDirectory(dir=d) as tmp:
                    src = Path(tmp) / f"{stem}.c"
                    src.write_text(source)
                    out = Path(tmp) / f"{stem}.so"
                    subprocess.run([cc, *flags, "-o", str(out), str(src), *libs], check=True,
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=120)
                    os.replace(out, so)
            return ctypes.CDLL(str(so))
        except (OSError, subprocess.SubprocessError):
            continue
    return None


_KERNEL_ARGS = [ctypes.c_void_p, ctypes.c_int64, ctypes.c_int64, ctypes.c_void_p, ctypes.c_int64,
                ctypes.c_void_p, ctypes.c_int64, ctypes.c_void_p]


def _load_native():
    """The compiled kernel (ctypes), or None when disabled (HANDOPT_NATIVE=0) or no compiler works."""
    global _LIB, _LIB_TRIED, _FUSED
    with _LIB_LOCK:
        if _LIB_TRIED:
            return _LIB
        _LIB_TRIED = True
        if os.environ.get("HANDOPT_NATIVE", "1") == "0":
            return None
        lib = _compile(_C_SOURCE, "expacc")
        if lib is None:
            return None
        fn = lib.handopt_expacc
        fn.argtypes = [ctypes.c_void_p, ctypes.c_int64, ctypes.c_int64, ctypes.c_int64,
                       ctypes.c_void_p, ctypes.c_int64, ctypes.c_void_p]
        fn.restype = None
        fused = lib.handopt_fused
        fused.argtypes = _KERNEL_ARGS
        fused.restype = None
        if not (_self_test(fn) and _self_test_fused(fused)):
            return None
        global _FK
        _FK = lib.handopt_fk
        _FK.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int64, ctypes.c_void_p, ctypes.c_void_p,
                        ctypes.c_void_p, ctypes.c_int64, ctypes.c_int64, ctypes.c_double, ctypes.c_void_p]
        _FK.restype = None
        _LIB, _FUSED = fn, fused
        return _LIB


def _cpu_flags() -> set:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("flags"):
                return set(line.split(":", 1)[1].split())
    except OSError:
        pass
    return set()


def _load_amx():
    """The AMX kernel (ctypes), or None: not an x86-64 Linux CPU with AMX-BF16, the kernel refuses
    the tile state, no compiler takes the AMX flags, the self-test fails, or disabled
    (HANDOPT_NATIVE=0 or HANDOPT_AMX=0)."""
    global _AMX, _AMX_TRIED
    with _LIB_LOCK:
        if _AMX_TRIED:
            return _AMX
        _AMX_TRIED = True
    if (os.environ.get("HANDOPT_NATIVE", "1") == "0" or os.environ.get("HANDOPT_AMX", "1") == "0"
            or platform.system() != "Linux" or platform.machine() not in ("x86_64", "AMD64")
            or not {"amx_bf16", "amx_tile", "avx512f"} <= _cpu_flags()):
        return None
    with _LIB_LOCK:
        lib = _compile(_AMX_SOURCE, "amx", ("-mamx-tile", "-mamx-bf16"), ("-lm",))
        if lib is None or lib.handopt_amx_init() != 1:
            return None
        fn = lib.handopt_amx
        fn.argtypes = [ctypes.c_void_p, ctypes.c_int64, ctypes.c_int64, ctypes.c_void_p, ctypes.c_void_p,
                       ctypes.c_void_p, ctypes.c_int64, ctypes.c_void_p]
        fn.restype = ctypes.c_int
        if not _self_test_amx(fn):
            return None
        global _AMX_ROWS, _AMX_PLAN
        _AMX_ROWS, _AMX_PLAN = lib.handopt_amx_rows, lib.handopt_amx_plan
        _AMX_ROWS.argtypes = [ctypes.c_void_p, ctypes.c_int64, ctypes.c_void_p, ctypes.c_int64, ctypes.c_void_p,
                              ctypes.c_void_p, ctypes.c_double, ctypes.c_int64, ctypes.c_void_p, ctypes.c_void_p]
        _AMX_PLAN.argtypes = [ctypes.c_void_p, ctypes.c_int64, ctypes.c_int64, ctypes.c_void_p, ctypes.c_void_p,
                              ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p,
                              ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_float, ctypes.c_float,
                              ctypes.c_int64]
        _AMX_ROWS.restype = _AMX_PLAN.restype = None
        _AMX = fn
        return _AMX


def _self_test(fn) -> bool:
    g = torch.Generator().manual_seed(0)
    E = (torch.rand(5, 37, generator=g) * 60 - 50).float()
    W = torch.randn(3, 37, generator=g, dtype=torch.float64)
    out = torch.empty(5, 3, dtype=torch.float64)
    fn(E.data_ptr(), 37, 5, 37, W.data_ptr(), 37, out.data_ptr())
    ref = torch.exp(E.double()) @ W.T
    return bool(torch.allclose(out, ref, rtol=1e-6, atol=1e-30))


def _tiles(V: torch.Tensor) -> torch.Tensor:
    """(N, K) float32 rows -> (ceil(N / 16), K, 16) tiles for the fused kernel (zero-padded)."""
    N, K = V.shape
    pad = (-N) % 16
    Vp = torch.nn.functional.pad(V, (0, 0, 0, pad))
    return Vp.reshape(-1, 16, K).transpose(1, 2).contiguous()


def _fused(U: torch.Tensor, VT: torch.Tensor, ntiles: int, W: torch.Tensor) -> torch.Tensor:
    """(B, 3) float64 = exp(U @ V[:16 ntiles].T) @ W[:, :16 ntiles].T with the fused kernel."""
    B, K = U.shape
    out = torch.empty(B, 3, dtype=torch.float64)
    _FUSED(U.data_ptr(), B, K, VT.data_ptr(), ntiles, W.data_ptr(), W.shape[1], out.data_ptr())
    return out


def _self_test_fused(fn) -> bool:
    g = torch.Generator().manual_seed(1)
    U = (torch.rand(7, 64, generator=g) - 0.5).float()
    V = (torch.rand(37, 64, generator=g) - 0.5).float() * 4
    W = torch.nn.functional.pad(torch.randn(3, 37, generator=g, dtype=torch.float64), (0, 11))
    VT = _tiles(V)
    out = torch.empty(7, 3, dtype=torch.float64)
    fn(U.data_ptr(), 7, 64, VT.data_ptr(), 3, W.data_ptr(), 48, out.data_ptr())
    ref = torch.exp((U.double() @ V.double().T)) @ W[:, :37].T
    return bool(torch.allclose(out, ref, rtol=1e-5, atol=1e-9))


def _bf16x3(X: torch.Tensor):
    """float32 X = h + m + l in bfloat16 (each part rounds the remainder of the previous)."""
    h = X.bfloat16()
    r = X - h.float()
    m = r.bfloat16()
    return h, m, (r - m.float()).bfloat16()


def _amx_rows(U: torch.Tensor) -> torch.Tensor:
    """(B, K) float32 queries -> (B, 3K) bfloat16 ``[Uh Um Ul]``."""
    return torch.cat(_bf16x3(U), 1).contiguous()


def _amx_tiles(V: torch.Tensor) -> torch.Tensor:
    """(N, K) float32 centres -> (ntiles, 3K/32, 16, 16, 2) bfloat16 tiles of ``[Vh Vm Vl]`` in the
    tile unit's pair-interleaved layout, ntiles even (zero-padded centres)."""
    V3 = torch.cat(_bf16x3(torch.nn.functional.pad(V, (0, 0, 0, (-V.shape[0]) % 32))), 1)
    nt, K3 = V3.shape[0] // 16, V3.shape[1]
    return V3.reshape(nt, 16, K3 // 32, 16, 2).permute(0, 2, 3, 1, 4).contiguous()


def _amx(U3: torch.Tensor, VB: torch.Tensor, gtiles: torch.Tensor, W: torch.Tensor) -> torch.Tensor:
    """(B, 2) float64: row i = sum over the first ``16 gtiles[i // 32]`` centres of
    exp(U_i . V_n) W[:2, n], for ``U3 = _amx_rows(U)`` (B rows), VB from :func:`_amx_tiles`,
    ``gtiles`` (ceil(B / 32),) int64 even tile counts, W zero-padded to VB's tiles."""
    B = U3.shape[0]
    gtiles = gtiles.to(torch.int64).contiguous()
    if gtiles.numel() != -(-B // 32) or (B and int(gtiles.max()) > VB.shape[0]):
        raise ValueError("gtiles: expected one tile count per 32 rows, at most the tables' tiles")
    out = torch.empty(B, 2, dtype=torch.float64)
    if B == 0:
        return out
    rc = _AMX(U3.data_ptr(), B, U3.shape[1], VB.data_ptr(), gtiles.data_ptr(), W.data_ptr(), W.shape[1],
              out.data_ptr())
    if rc != 0:
        raise MemoryError("the AMX projection kernel could not allocate its accumulators") if rc == 2 else \
            RuntimeError(f"the AMX projection kernel refused its arguments (code {rc})")
    return out


def _self_test_amx(fn) -> bool:
    global _AMX
    g = torch.Generator().manual_seed(2)
    U = (torch.rand(40, 64, generator=g) - 0.5).float()
    V = (torch.rand(70, 64, generator=g) - 0.5).float() * 4
    VB = _amx_tiles(V)
    W = torch.nn.functional.pad(torch.randn(3, 70, generator=g, dtype=torch.float64), (0, VB.shape[0] * 16 - 70))
    saved, _AMX = _AMX, fn
    try:
        gt = torch.tensor([VB.shape[0], 2], dtype=torch.int64)  # rows 32-39 see only 32 centres
        out = _amx(_amx_rows(U), VB, gt, W)
    except (RuntimeError, MemoryError):
        return False
    finally:
        _AMX = saved
    K = torch.exp(U.double() @ V.double().T)
    K[32:, 32:] = 0.0
    err = (out - K @ W[:2, :70].T).abs() / (K @ W[:2, :70].abs().T)
    return bool(torch.isfinite(out).all()) and float(err.max()) <= 1e-6


def amx_kernel_available() -> bool:
    return _load_amx() is not None


def kernel_name() -> str:
    """Which projection kernel runs here: ``amx-bf16x3``, ``avx512-fused`` (or ``fused`` without
    AVX-512), ``gemm+expacc`` or ``torch``."""
    if amx_kernel_available():
        return "amx-bf16x3"
    if fused_kernel_available():
        return "avx512-fused" if "avx512f" in _cpu_flags() else "fused"
    return "gemm+expacc" if native_kernel_available() else "torch"


def native_fk():
    """``fk(ops, starts, consts, cos, sin, scale) -> (B, 12 n_digits)`` with the compiled
    forward-kinematics kernel, the samples split over the worker threads; None without the
    native library (see :func:`_load_native`)."""
    if _load_native() is None or _FK is None:
        return None

    def fk(ops, starts, consts, cos, sin, scale):
        nd, B = starts.numel() - 1, cos.shape[1]
        out = torch.empty(B, 12 * nd, dtype=torch.float64)
        _split_rows(lambda a, b: _FK(ops.data_ptr(), starts.data_ptr(), nd, consts.data_ptr(), cos.data_ptr() + 8 * a,
                                     sin.data_ptr() + 8 * a, B, b - a, scale, out.data_ptr() + 8 * 12 * nd * a), B)
        return out

    return fk


def fused_kernel_available() -> bool:
    return _load_native() is not None and _FUSED is not None


def native_kernel_available() -> bool:
    return _load_native() is not None


def _pool() -> ThreadPoolExecutor:
    global _POOL
    if _POOL is None:
        _POOL = ThreadPoolExecutor(max(1, torch.get_num_threads()), thread_name_prefix="handopt-expacc")
    return _POOL


def _expacc(E: torch.Tensor, W: torch.Tensor, native: bool, n: int | None = None,
            threads: int | None = None) -> torch.Tensor:
    """(B, 3) float64 = exp(E) @ W[:, :n].T for E (B, n) float32 (contiguous), W (3, >= n) float64."""
    B = E.shape[0]
    n = E.shape[1] if n is None else n
    out = torch.empty(B, 3, dtype=torch.float64)
    fn = _load_native() if native else None
    if fn is None:
        return torch.mm(torch.exp(E).double(), W[:, :n].T)
    ldw = W.shape[1]
    threads = torch.get_num_threads() if threads is None else threads
    if threads <= 1 or B * n < 1 << 17 or B < 2 * threads:
        fn(E.data_ptr(), n, B, n, W.data_ptr(), ldw, out.data_ptr())
        return out
    step = -(-B // threads)
    parts = [(s, min(step, B - s)) for s in range(0, B, step)]
    futs = [_pool().submit(fn, E.data_ptr() + 4 * s * n, n, b, n, W.data_ptr(), ldw, out.data_ptr() + 8 * 3 * s)
            for s, b in parts]
    for f in futs:
        f.result()
    return out


# ---------------------------------------------------------------------------------------------
# the projector
# ---------------------------------------------------------------------------------------------
def _split_rows(fn, n: int, min_rows: int = 2048) -> None:
    """fn(a, b) over [0, n) in one contiguous share per worker thread (fn releases the GIL)."""
    threads = max(1, torch.get_num_threads())
    if threads <= 1 or n < 2 * min_rows:
        fn(0, n)
        return
    cuts = [n * i // threads for i in range(threads + 1)]
    for f in [_pool().submit(fn, a, b) for a, b in zip(cuts[:-1], cuts[1:]) if b > a]:
        f.result()


def _kmeans(X: torch.Tensor, k: int, iters: int = 30, seed: int = 0) -> torch.Tensor:
    """Labels of a k-means++ seeded Lloyd clustering of the rows of X (float64)."""
    gen = torch.Generator().manual_seed(seed)
    first = int(torch.randint(X.shape[0], (1,), generator=gen))
    idx = [first]
    d2 = ((X - X[first]) ** 2).sum(1)
    for _ in range(k - 1):
        s = float(d2.sum())
        if s <= 0:
            break
        i = int(torch.multinomial(d2 / s, 1, generator=gen))
        idx.append(i)
        d2 = torch.minimum(d2, ((X - X[i]) ** 2).sum(1))
    C = X[idx].clone()
    for _ in range(iters):
        lab = torch.cdist(X, C).argmin(1)
        cnt = torch.bincount(lab, minlength=C.shape[0]).to(X.dtype)
        S = torch.zeros_like(C).index_add_(0, lab, X)
        nz = cnt > 0
        C_new = C.clone()
        C_new[nz] = S[nz] / cnt[nz, None]
        if torch.equal(C_new, C):
            break
        C = C_new
    return torch.cdist(X, C).argmin(1)


def dense_project(Y, Y_train, y_mean, A, gamma: float, batch: int = 1024) -> torch.Tensor:
    """Plain dense float64 projection (the reference): ``exp(-gamma/2 |y - y_n|^2) @ A``."""
    Y = torch.as_tensor(Y, dtype=torch.float64) - torch.as_tensor(y_mean, dtype=torch.float64)
    Yt = torch.as_tensor(Y_train, dtype=torch.float64) - torch.as_tensor(y_mean, dtype=torch.float64)
    A = torch.as_tensor(A, dtype=torch.float64)
    tn = (Yt * Yt).sum(1)
    out = torch.empty(Y.shape[0], A.shape[1], dtype=torch.float64)
    for s in range(0, Y.shape[0], batch):
        y = Y[s:s + batch]
        d2 = ((y * y).sum(1, keepdim=True) + tn).addmm_(y, Yt.T, alpha=-2.0).clamp_min_(0.0)
        out[s:s + batch] = d2.mul_(-0.5 * gamma).exp_() @ A
    return out


class FastProjector:
    """``x = K_bc(Y, Y_train) A`` with skipped clusters bounded by ``tol`` (see module doc).

    ``n_clusters`` k-means clusters of the training poses; ``block`` queries per GEMM;
    ``native``: use the compiled kernel if it builds (None: yes unless HANDOPT_NATIVE=0).
    """

    # evaluate blocks in worker threads with single-threaded GEMMs instead of one multi-threaded
    # GEMM per block; measured no faster on the 2-core machine, so off by default
    parallel_blocks = False

    def __init__(self, Y_train, y_mean, A, gamma: float, n_clusters: int = 128, tol: float = DEFAULT_TOL,
                 block: int = 128, chunk: int = 32768, n_refs: int = 4, split_power: float = 0.5, seed: int = 0,
                 native: bool | None = None):
        if not (tol > 0 and math.isfinite(tol)):
            raise ValueError(f"tol: expected a finite value > 0, got {tol!r}")
        if not gamma > 0:
            raise ValueError(f"gamma: expected > 0, got {gamma!r}")
        self.y_mean = torch.as_tensor(np.asarray(y_mean), dtype=torch.float64).reshape(-1).clone()
        Yc = torch.as_tensor(np.asarray(Y_train), dtype=torch.float64) - self.y_mean
        A = torch.as_tensor(np.asarray(A), dtype=torch.float64)
        N, D = Yc.shape
        self.q = A.shape[1]
        if self.q != 2:
            raise ValueError(f"A: the fast projector handles latent_dim 2, got {self.q}")
        self.gamma = float(gamma)
        self.tol = float(tol)
        self.block = int(block)
        if self.block <= 0 or self.block % 32:
            raise ValueError(f"block: expected a positive multiple of 32 queries, got {block!r}")
        self.chunk = int(chunk)
        self.native = (os.environ.get("HANDOPT_NATIVE", "1") != "0") if native is None else bool(native)
        k = int(max(1, min(n_clusters, N // 8 if N >= 16 else 1)))
        lab = _kmeans(Yc, k, seed=seed)
        order = torch.argsort(lab, stable=True)
        lab = lab[order]
        uniq, lab = torch.unique(lab, return_inverse=True)  # drop empty clusters
        k = int(uniq.numel())
        self.Y = Yc[order].contiguous()               # (N, D) float64, sorted by cluster
        self.A = A[order].contiguous()                # (N, 2)
        self.order = order
        self.label = lab                              # cluster of each (sorted) training pose
        counts = torch.bincount(lab, minlength=k)
        self.starts = torch.cat([torch.zeros(1, dtype=torch.long), counts.cumsum(0)])
        C = torch.zeros(k, D, dtype=torch.float64).index_add_(0, lab, self.Y) / counts[:, None].double()
        self.C = C
        self.C2 = (C * C).sum(1)
        self.radius = (self.Y - C[lab]).norm(dim=1)
        self.r = torch.zeros(k, dtype=torch.float64).scatter_reduce_(0, lab, self.radius, "amax")
        absA = self.A.abs()
        self.mass = torch.zeros(k, 2, dtype=torch.float64).index_add_(0, lab, absA).max(1).values  # (k,)
        self.W = torch.stack([self.A[:, 0], self.A[:, 1], absA.max(1).values]).contiguous()  # (3, N)
        self.n_clusters = k
        self.N, self.D = N, D
        # per-cluster skip radius L_k: share tol_k = tol * m_k^p / sum m^p, m_k exp(-gamma/2 L_k^2) = tol_k
        w = self.mass.clamp_min(1e-300) ** split_power
        tol_k = self.tol * w / w.sum()
        L = torch.sqrt((2.0 / self.gamma * torch.log(self.mass.clamp_min(1e-300) / tol_k)).clamp_min(0.0))
        self.skip_radius = L
        self.thresh2 = ((L + self.r) * (1.0 + 1e-9) + 1e-9) ** 2  # (k,) squared, with a margin for rounding
        # reference points for the float32 shift: a coarse k-means of the cluster centres
        n_ref = int(max(1, min(n_refs, k)))
        ref_lab = _kmeans(C, n_ref, seed=seed) if n_ref > 1 else torch.zeros(k, dtype=torch.long)
        ref_ids, ref_lab = torch.unique(ref_lab, return_inverse=True)
        self.R = torch.zeros(int(ref_ids.numel()), D, dtype=torch.float64).index_add_(0, ref_lab, C * counts[:, None].double())
        self.R /= torch.zeros(int(ref_ids.numel()), dtype=torch.float64).index_add_(0, ref_lab, counts.double())[:, None]
        self.cluster_ref = ref_lab
        self.R2 = (self.R * self.R).sum(1)
        ref_of_point = ref_lab[lab]
        self.ref_radius = torch.zeros(self.R.shape[0], dtype=torch.float64).scatter_reduce_(
            0, ref_of_point, (self.Y - self.R[ref_of_point]).norm(dim=1), "amax")
        self.ref_mass = torch.zeros(self.R.shape[0], dtype=torch.float64).index_add_(0, ref_lab, self.mass)
        # float32 copies for the plan (bounds made conservative there)
        self.R32, self.R2_32 = self.R.float(), self.R2.float()
        self.C32, self.C2_32 = C.float(), self.C2.float()
        self.ref_radius32 = (self.ref_radius * (1 + 1e-6)).float()
        self.ref_mass32 = (self.ref_mass * (1 + 1e-6)).float()
        self.r32 = (self.r * (1 + 1e-6)).float()
        self.mass32 = (self.mass * (1 + 1e-6)).float()
        self.thresh2_32 = (self.thresh2 * (1 + 1e-6)).float()
        self._ref_cache: dict[int, tuple] = {}
        # per reference: the clusters ordered by their lower-bound distance from it, and the end
        # column of each cluster in that order
        sizes = self.starts[1:] - self.starts[:-1]
        self._corder = [torch.argsort((C - self.R[r]).norm(dim=1) - self.r, stable=True) for r in range(self.R.shape[0])]
        self._ends = torch.zeros(self.R.shape[0], k, dtype=torch.long)
        for r, co in enumerate(self._corder):
            self._ends[r, co] = sizes[co].cumsum(0)
        self._ends32 = self._ends.to(torch.int32).contiguous()
        # the AMX plan's per-cluster limit (see handopt_amx_plan): the same bound, rearranged
        self._thr_amx = ((self.thresh2_32.double() + 1e-5 * self.C2_32.double() + 1e-6) * (1 + 1e-6)).float().contiguous()
        self._pad = (-(D + 1)) % 16
        self.stats = {}

    @classmethod
    def from_gp(cls, gp, **kw) -> "FastProjector":
        sd = gp.state_dict(include_factor=False)
        return cls(sd["Y_train"], sd["y_mean"], sd["A"], sd["gamma_bc"], **kw)

    # -- bounds ---------------------------------------------------------------------------
    def _plan(self, Yc: torch.Tensor, amx: bool = False):
        """(near rows, their D2 to the centres (n_near, k), their need mask (n_near, k)); with
        ``amx``, (near rows, their reference, their prefix end) from :meth:`_plan_amx`.

        Cluster k is skipped for a query when ``D_k - r_k >= L_k``; the radii ``L_k`` share
        ``tol`` between the clusters (``sum_k m_k exp(-gamma/2 L_k^2) = tol``), so the skipped
        clusters contribute at most ``tol`` per latent coordinate.  Queries whose bounds summed
        over all reference groups (coarse) or over the few clusters they would need (fine) stay
        below ``tol`` skip everything.  Distances come from float32 GEMMs; every comparison is
        made conservative by a rounding bound ``delta``.
        """
        Y32 = Yc.float()
        yy = (Y32 * Y32).sum(1, keepdim=True)
        G2 = torch.addmm(self.R2_32[None, :], Y32, self.R32.T, alpha=-2.0).add_(yy)
        G2.sub_(self._delta(yy, self.R2_32)).clamp_min_(0.0)
        lbg = (G2.sqrt_() - self.ref_radius32).clamp_min_(0.0)
        far = lbg.square_().mul_(-0.5 * self.gamma).exp_().mul_(self.ref_mass32).sum(1) <= self.tol * (1 - 1e-5)
        cand = (~far).nonzero().squeeze(1)
        if cand.numel() == 0:
            return cand, None, None
        yc = yy.index_select(0, cand)
        D2 = torch.addmm(self.C2_32[None, :], Y32.index_select(0, cand), self.C32.T, alpha=-2.0).add_(yc)
        if amx:
            return self._plan_amx(cand, D2, yc)
        D2.sub_(self._delta(yc, self.C2_32)).clamp_min_(0.0)  # a lower bound on the true D2
        need = D2 < self.thresh2_32
        cnt = need.sum(1)
        few = ((cnt > 0) & (cnt <= max(1, self.n_clusters // 4))).nonzero().squeeze(1)
        if few.numel():
            lb = (D2.index_select(0, few).sqrt() - self.r32).clamp_min_(0.0)
            total = lb.square_().mul_(-0.5 * self.gamma).exp_().mul_(self.mass32).sum(1)
            gone = few[total <= self.tol * (1 - 1e-5)]
            cnt[gone] = 0
        keep = (cnt > 0).nonzero().squeeze(1)
        return cand[keep], D2.index_select(0, keep), need.index_select(0, keep)

    def _plan_amx(self, cand, D2, yc):
        """The fine plan in one compiled pass over D2 (same bounds as :meth:`_plan`)."""
        n = cand.numel()
        ref, P, cnt = (torch.empty(n, dtype=torch.int64) for _ in range(3))
        D2, yc = D2.contiguous(), yc.reshape(-1).contiguous()
        k = self.n_clusters
        few = max(1, k // 4)
        tolf = float(torch.tensor(self.tol * (1 - 1e-5), dtype=torch.float32))

        def part(a, b):
            _AMX_PLAN(D2.data_ptr() + 4 * a * k, b - a, k, yc.data_ptr() + 4 * a, self._thr_amx.data_ptr(),
                      self.cluster_ref.data_ptr(), self._ends32.data_ptr(), ref.data_ptr() + 8 * a,
                      P.data_ptr() + 8 * a, cnt.data_ptr() + 8 * a, self.C2_32.data_ptr(), self.r32.data_ptr(),
                      self.mass32.data_ptr(), self.gamma, tolf, few)

        _split_rows(part, n)
        keep = (cnt > 0).nonzero().squeeze(1)
        return cand[keep], ref[keep], P[keep]

    @staticmethod
    def _delta(yy: torch.Tensor, cc: torch.Tensor) -> torch.Tensor:
        """Bound on the float32 rounding of ``|y|^2 + |c|^2 - 2 y.c`` (62-term GEMM, generous)."""
        return (yy + cc[None, :]).mul_(1e-5).add_(1e-6)

    def _ref_tables(self, ref: int):
        """(V, W, end, VT, Wp, VB) for reference point ``ref``, cached.

        The clusters are ordered by their lower-bound distance from the reference, so that the
        clusters a block of queries near it needs form (nearly) a prefix: ``V`` (N, D+1) float32
        holds ``[v_n, -gamma/2 |v_n|^2]`` with ``v_n = y_n - R_ref`` in that order, ``W`` (3, N)
        the weights ``[a_n1, a_n2, max_j |a_nj|]``, ``end[k]`` the end column of cluster k; ``VT``
        V in the fused kernel's tiles, ``VB`` in the AMX kernel's (None without it), ``Wp`` W
        zero-padded to whole tiles.
        """
        t = self._ref_cache.get(ref)
        amx = self.native and _load_amx() is not None
        if t is not None and amx and t[5] is None:  # built for another kernel: add the AMX tiles
            VB = _amx_tiles(t[0])
            t = (*t[:4], torch.nn.functional.pad(t[1], (0, VB.shape[0] * 16 - t[1].shape[1])).contiguous(), VB)
            self._ref_cache[ref] = t
        if t is None:
            Rr = self.R[ref]
            corder = self._corder[ref]
            cols = torch.cat([torch.arange(int(self.starts[k]), int(self.starts[k + 1])) for k in corder.tolist()])
            end = self._ends[ref]
            v = self.Y[cols] - Rr
            V = torch.cat([v, -0.5 * self.gamma * (v * v).sum(1, keepdim=True)], 1).float()
            V = torch.nn.functional.pad(V, (0, self._pad)).contiguous()  # zero columns: GEMM-friendly width
            W = self.W[:, cols].contiguous()
            VB = _amx_tiles(V) if amx else None                        # AMX layout (bf16 x 3)
            VT = _tiles(V)                                             # fused-kernel layout
            ntiles = VB.shape[0] if amx else VT.shape[0]
            Wp = torch.nn.functional.pad(W, (0, ntiles * 16 - W.shape[1])).contiguous()
            t = (V, W, end, VT, Wp, VB)
            self._ref_cache[ref] = t
        return t

    # -- projection -----------------------------------------------------------------------
    def project(self, Y, return_bound: bool = False):
        """Latent points (M, 2) float64; with ``return_bound`` also ``skipped`` (M,), a bound on the
        omitted sum per coordinate (``tol`` for every query: where nothing was skipped it is not
        tracked).
        """
        Y = torch.as_tensor(Y, dtype=torch.float64)
        if Y.ndim != 2 or Y.shape[1] != self.D:
            raise ValueError(f"Y: expected shape (M, {self.D}), got {tuple(Y.shape)}")
        M = Y.shape[0]
        X = torch.zeros(M, 3, dtype=torch.float64)
        pairs = 0
        n_near = 0
        for s in range(0, M, self.chunk):
            Yc = Y[s:s + self.chunk] - self.y_mean
            p, nn = self._project_chunk(Yc, X[s:s + self.chunk])
            pairs += p
            n_near += nn
        self.stats = {"n": M, "n_near": n_near, "pairs_per_pose": pairs / max(M, 1),
                      "pairs_per_near_pose": pairs / max(n_near, 1)}
        if return_bound:
            return X[:, :2].contiguous(), torch.full((M,), self.tol, dtype=torch.float64)
        return X[:, :2].contiguous()

    def _project_chunk(self, Yc: torch.Tensor, out: torch.Tensor):
        if self.native and _load_amx() is not None:
            near, ref, Pi = self._plan(Yc, amx=True)
            return self._project_chunk_amx(Yc, out, near, ref, Pi) if near.numel() else (0, 0)
        near, D2, need_near = self._plan(Yc)
        if near.numel() == 0:
            return 0, 0
        g = self.gamma
        nearest = D2.argmin(1)
        key = self.cluster_ref[nearest] * self.n_clusters + nearest  # by reference, then nearest cluster
        o = torch.argsort(key, stable=True)
        rows_all = near[o]
        ref_all = self.cluster_ref[nearest[o]]
        pairs = 0
        tasks = []
        change = (torch.nonzero(ref_all[1:] != ref_all[:-1]).squeeze(1) + 1).tolist()
        seg = [0] + change + [rows_all.numel()]
        for a, b in zip(seg[:-1], seg[1:]):
            ref = int(ref_all[a])
            V, W, end, VT, Wp, _ = self._ref_tables(ref)
            rows_g = rows_all[a:b]
            u = Yc.index_select(0, rows_g) - self.R[ref]
            U = torch.cat([(g * u).float(), torch.ones(rows_g.numel(), 1), torch.zeros(rows_g.numel(), self._pad)], 1)
            fac = torch.exp(-0.5 * g * (u * u).sum(1, keepdim=True))
            need_g = need_near.index_select(0, o[a:b])
            # each row needs the prefix up to its farthest needed cluster; sort rows by it so a
            # block's GEMM (the longest prefix in the block) wastes little
            Pi = torch.where(need_g, end[None, :], 0).max(1).values
            po = torch.argsort(Pi, stable=True)
            rows_g, Pi, u, fac = rows_g[po], Pi[po], u[po], fac[po]
            U = U[po]
            for s in range(0, rows_g.numel(), self.block):
                e = min(rows_g.numel(), s + self.block)
                P = int(Pi[e - 1])
                if P == 0:
                    continue
                tasks.append((U[s:e], V, W, P, rows_g[s:e], fac[s:e], VT, Wp))
                pairs += (e - s) * P
        self._run_blocks(tasks, out)
        return pairs, int(near.numel())

    def _project_chunk_amx(self, Yc, out, near, ref, Pi):
        """The AMX path: rows sorted by (reference, prefix), their kernel inputs built in one
        compiled pass, then one kernel call per (reference, share of a worker thread), each group
        of 32 queries with its own prefix of centres."""
        for r in torch.bincount(ref, minlength=self.R.shape[0]).nonzero().squeeze(1).tolist():
            self._ref_tables(r)
        o = torch.argsort(ref * (self.N + 1) + Pi, stable=True)  # by reference, then prefix
        rows, ref, Pi = near[o].contiguous(), ref[o].contiguous(), Pi[o]
        n = rows.numel()
        Kw = self.D + 1 + self._pad
        U3 = torch.empty(n, 3 * Kw, dtype=torch.bfloat16)
        ss = torch.empty(n, dtype=torch.float64)
        Yc = Yc.contiguous()

        def part(a, b):
            _AMX_ROWS(Yc.data_ptr(), self.D, rows.data_ptr() + 8 * a, b - a, self.R.data_ptr(), ref.data_ptr() + 8 * a,
                      self.gamma, Kw, U3.data_ptr() + 2 * 3 * Kw * a, ss.data_ptr() + 8 * a)

        _split_rows(part, n)
        fac = ss.mul_(-0.5 * self.gamma).exp_()
        change = (torch.nonzero(ref[1:] != ref[:-1]).squeeze(1) + 1).tolist()
        seg = [0] + change + [n]
        threads = max(1, torch.get_num_threads())
        tasks, pairs = [], 0
        for a, b in zip(seg[:-1], seg[1:]):
            VB, Wp = self._ref_cache[int(ref[a])][5], self._ref_cache[int(ref[a])][4]
            ng = -(-(b - a) // 32)
            Pg = torch.nn.functional.pad(Pi[a:b], (0, ng * 32 - (b - a))).reshape(ng, 32).max(1).values
            gt = (Pg + 31) // 32 * 2                                  # even tile counts
            pairs += int((torch.clamp(b - a - 32 * torch.arange(ng), max=32) * gt).sum()) * 16
            # split the groups between the threads by work (tiles x rows)
            cw = torch.cumsum(gt, 0).double()
            cuts = [0] + [int(torch.searchsorted(cw, cw[-1] * k / threads)) for k in range(1, threads)] + [ng]
            for c0, c1 in zip(cuts[:-1], cuts[1:]):
                if c1 > c0:
                    r0, r1 = a + 32 * c0, min(b, a + 32 * c1)
                    tasks.append((r0, r1, VB, gt[c0:c1], Wp))
        res = torch.empty(n, 2, dtype=torch.float64)

        def run(t):
            r0, r1, VB, gt, Wp = t
            res[r0:r1] = _amx(U3[r0:r1], VB, gt, Wp)

        if threads <= 1 or len(tasks) < 2:
            for t in tasks:
                run(t)
        else:
            for _ in _pool().map(run, tasks):
                pass
        out[rows, :2] = res.mul_(fac[:, None])
        return pairs, n

    def _run_blocks(self, tasks, out: torch.Tensor) -> None:
        """Evaluate the blocks.  With the fused kernel (exp(U V^T) W in one pass, no exponent
        matrix in memory), blocks run in ``torch.get_num_threads()`` worker threads (the kernel
        releases the GIL).  Otherwise a GEMM then the exp-accumulate kernel (or torch) per block."""
        threads = torch.get_num_threads()
        if self.native and fused_kernel_available():
            def fused(t):
                U, _, _, P, rows, fac, VT, Wp = t
                return rows, _fused(U, VT, -(-P // 16), Wp).mul_(fac)

            results = map(fused, tasks) if threads <= 1 or len(tasks) < 2 else _pool().map(fused, tasks)
            for rows, R in results:
                out[rows] = R
            return

        def one(t):
            U, V, W, P, rows, fac = t[:6]
            E = torch.mm(U, V[:P].T)
            return rows, _expacc(E, W, self.native, P, threads=1).mul_(fac)

        if threads <= 1 or len(tasks) < 2 * threads or not self.parallel_blocks:
            for t in tasks:
                rows, R = one(t) if threads <= 1 else (t[4], _expacc(torch.mm(t[0], t[1][:t[3]].T), t[2],
                                                                      self.native, t[3]).mul_(t[5]))
                out[rows] = R
            return
        torch.set_num_threads(1)
        try:
            for rows, R in _pool().map(one, tasks):
                out[rows] = R
        finally:
            torch.set_num_threads(threads)

    # -- cells for the AI ------------------------------------------------------------------
    def cells(self, Y, grid, margin: float = DEFAULT_MARGIN):
        """(flat cell index per pose (-1 outside), latent points, number recomputed densely).

        Points whose fast projection lies within ``margin`` + skipped bound of a cell boundary
        are recomputed with the dense float64 projection, so the cells equal the dense ones
        whenever the fast projection's error is below ``margin``.
        """
        X, skipped = self.project(Y, return_bound=True)
        o = torch.as_tensor(grid.origin, dtype=torch.float64)
        w = torch.as_tensor(grid.cell, dtype=torch.float64)
        f = (X - o) / w
        dist = torch.minimum(f - torch.floor(f), torch.ceil(f) - f) * w  # distance to nearest boundary
        unsure = ((dist <= (margin + skipped)[:, None]).any(1)).nonzero().squeeze(1)
        if unsure.numel():
            Yu = torch.as_tensor(Y, dtype=torch.float64).index_select(0, unsure)
            X[unsure] = dense_project(Yu, self.Y + self.y_mean, self.y_mean, self.A, self.gamma)
        return grid.cell_index(X), X, int(unsure.numel())


# ---------------------------------------------------------------------------------------------
# checked construction for a FrozenManifold
# ---------------------------------------------------------------------------------------------
ACCURACY_TARGET = 1e-4  # latent units, max deviation from the dense float64 projection


def build_checked(manifold, n_check: int = 1000, **kw) -> "FastProjector | None":
    """A FastProjector for ``manifold`` if it reproduces the dense projection within
    ``ACCURACY_TARGET / 2`` on human training and test poses (a sample of ``n_check`` each) and
    on poses far from them; otherwise None (callers then use the dense projection)."""
    gp = manifold.gp
    if gp.latent_dim != 2:
        return None
    fp = FastProjector.from_gp(gp, **kw)
    sd = gp.state_dict(include_factor=False)
    g = torch.Generator().manual_seed(0)
    sets = [torch.as_tensor(sd["Y_train"])]
    if "Y_test" in getattr(manifold, "extras", {}):
        sets.append(torch.as_tensor(manifold.extras["Y_test"]))
    Y = torch.cat([S[torch.randperm(S.shape[0], generator=g)[:n_check]] for S in sets])
    Y = torch.cat([Y, Y[:200] + 0.3 * torch.randn(min(200, Y.shape[0]), Y.shape[1], generator=g, dtype=Y.dtype)])
    X = fp.project(Y)
    X0 = dense_project(Y, sd["Y_train"], sd["y_mean"], sd["A"], sd["gamma_bc"])
    fp.check_deviation = float((X - X0).abs().max())
    return fp if fp.check_deviation <= ACCURACY_TARGET / 2 else None
