// The CPU warper: for each destination triangle, the rows of covered pixels (exact
// spans from rasterize_spans) are walked with the triangle's affine map back into the
// source, which is sampled bilinearly.
//
// Speed comes from doing per row and per triangle what can be done there:
//  - the map dst -> src is affine per triangle, so along a row the source position
//    just advances by a constant step: 32.32 fixed point, one add per pixel and per
//    axis (drift over 16384 pixels < 1e-5 pixel);
//  - the position is rounded to 1/4096 texel and turned into four 14-bit weights that
//    sum to exactly 2^14, blended in 32-bit integers; at a texel centre the weights are
//    (2^14, 0, 0, 0), so the texel comes back bit-exact;
//  - RGB and RGBA spans of 8 pixels or more go eight pixels at a time through AVX2
//    (picked at run time, the build stays plain x86-64); shorter ones one pixel at a
//    time with SSE2 (all channels in two pmaddwd); grey and grey+alpha are scalar. All
//    paths do the same integer arithmetic, so they agree bit for bit;
//  - clamping to the edge is only done for the parts of spans whose samples reach the
//    outermost half texel (a template flag, not a per-pixel branch), and the channel
//    count is a template parameter;
//  - a triangle whose vertices do not move is copied span by span.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <thread>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define MIEN_WARP_AVX2 1
#endif

#include "mien/warp.h"
#include "mien/assert.h"

namespace mien {
namespace {

constexpr int kPositionFractionBits = 32;
constexpr int kWeightBits = 12;
constexpr std::uint32_t kWeightOne = 1u << kWeightBits;
constexpr int kBlendBits = 14;
constexpr std::uint32_t kBlendOne = 1u << kBlendBits;
constexpr double kPositionOne = 4294967296.0;  // 2^32
/// Added to the walked position once per span, so that cutting it to kWeightBits
/// rounds to the nearest weight instead of truncating (halves the position error).
constexpr std::int64_t kWeightRounding = std::int64_t{1} << (kPositionFractionBits - kWeightBits - 1);

/// Source texel-space position (texel centres at integers: u = x - 0.5) as an affine
/// function of the destination pixel position: u = ux*x + uy*y + u0, same for v.
struct AffineMap {
  double ux, uy, u0, vx, vy, v0;
};

/// The map taking destination triangle `to` onto source triangle `from`; false when
/// `to` is degenerate.
bool triangle_map(const Vec2 from[3], const Vec2 to[3], AffineMap& m) {
  const double d00 = to[1].x - to[0].x, d01 = to[2].x - to[0].x;
  const double d10 = to[1].y - to[0].y, d11 = to[2].y - to[0].y;
  const double det = d00 * d11 - d01 * d10;
  if (det == 0.0 || !std::isfinite(det)) return false;
  const double i00 = d11 / det, i01 = -d01 / det, i10 = -d10 / det, i11 = d00 / det;
  const double s00 = from[1].x - from[0].x, s01 = from[2].x - from[0].x;
  const double s10 = from[1].y - from[0].y, s11 = from[2].y - from[0].y;
  m.ux = s00 * i00 + s01 * i10;
  m.uy = s00 * i01 + s01 * i11;
  m.vx = s10 * i00 + s11 * i10;
  m.vy = s10 * i01 + s11 * i11;
  m.u0 = from[0].x - 0.5 - m.ux * to[0].x - m.uy * to[0].y;
  m.v0 = from[0].y - 0.5 - m.vx * to[0].x - m.vy * to[0].y;
  return true;
}

/// 32.32 fixed point, rounded to nearest (inline; std::llround is a library call, and
/// this runs twice per span).
std::int64_t to_fixed(double v) {
  const double scaled = v * kPositionOne;
  return static_cast<std::int64_t>(scaled < 0.0 ? scaled - 0.5 : scaled + 0.5);
}

/// Bilinear weights of the four texels around a position with fractions fx, fy
/// (kWeightBits each), as 14-bit integers that sum to exactly 2^14: at a texel centre
/// (fx = fy = 0) the first weight is 2^14 and the texel comes back unchanged.
struct BilinearWeights {
  std::uint32_t w00, w01, w10, w11;
};
inline BilinearWeights bilinear_weights(std::uint32_t fx, std::uint32_t fy) {
  static_assert(kWeightBits == 12, "the weights below are 14-bit products of 12-bit fractions");
  const std::uint32_t w11 = (fx * fy) >> 10;
  const std::uint32_t w01 = (fx << 2) - w11, w10 = (fy << 2) - w11;
  return {kBlendOne - w01 - w10 - w11, w01, w10, w11};
}

/// Where the source's texels are. Copied into locals before a span so the compiler
/// need not reload them after every byte store (uint8_t stores may alias anything).
struct TexelGrid {
  const std::uint8_t* base;
  std::size_t stride;
  int max_x, max_y;
  explicit TexelGrid(const Image& src)
      : base(src.pixels.data()), stride(src.stride()), max_x(src.width - 1), max_y(src.height - 1) {}
};

/// The four texels of the sample at (u, v), clamped to the image when Clamp.
template <int C, bool Clamp>
struct TexelQuad {
  const std::uint8_t *p00, *p01, *p10, *p11;
  BilinearWeights w;
  TexelQuad(const TexelGrid g, std::int64_t u, std::int64_t v) {
    const int ix = static_cast<int>(u >> kPositionFractionBits);
    const int iy = static_cast<int>(v >> kPositionFractionBits);
    const auto fx = static_cast<std::uint32_t>(u >> (kPositionFractionBits - kWeightBits)) & (kWeightOne - 1);
    const auto fy = static_cast<std::uint32_t>(v >> (kPositionFractionBits - kWeightBits)) & (kWeightOne - 1);
    w = bilinear_weights(fx, fy);
    if constexpr (Clamp) {
      const int x0 = std::clamp(ix, 0, g.max_x), x1 = std::clamp(ix + 1, 0, g.max_x);
      const int y0 = std::clamp(iy, 0, g.max_y), y1 = std::clamp(iy + 1, 0, g.max_y);
      const std::uint8_t* r0 = g.base + static_cast<std::size_t>(y0) * g.stride;
      const std::uint8_t* r1 = g.base + static_cast<std::size_t>(y1) * g.stride;
      p00 = r0 + x0 * C;
      p01 = r0 + x1 * C;
      p10 = r1 + x0 * C;
      p11 = r1 + x1 * C;
    } else {
      p00 = g.base + static_cast<std::size_t>(iy) * g.stride + ix * C;
      p01 = p00 + C;
      p10 = p00 + g.stride;
      p11 = p10 + C;
    }
  }
};

#if defined(MIEN_WARP_AVX2)
/// Eight consecutive pixels of a span with AVX2 (chosen at run time; the
/// build itself targets plain x86-64): positions and weights for eight lanes at once,
/// texels by gather, and the same integer arithmetic as the one-pixel loop, so the
/// result is bit-identical to it. The 64-bit positions of pixels {0,1,4,5} are in
/// u_a/v_a and of {2,3,6,7} in u_b/v_b, so one shuffle_ps of the pair yields their
/// 32-bit halves in pixel order. Returns the pixels as RGBx words: 0-3 in the low
/// half, 4-7 in the high half.
template <int C, bool Clamp>
__attribute__((target("avx2"), always_inline)) inline __m256i blend_eight(const TexelGrid& g, __m256i u_a,
                                                                           __m256i u_b, __m256i v_a, __m256i v_b) {
  const __m256i fraction_mask = _mm256_set1_epi32(static_cast<int>(kWeightOne - 1));
  const __m256i rounding = _mm256_set1_epi32(1 << (kBlendBits - 1));
  const __m256i zero = _mm256_setzero_si256();
  const __m256i ix = _mm256_castps_si256(
      _mm256_shuffle_ps(_mm256_castsi256_ps(u_a), _mm256_castsi256_ps(u_b), _MM_SHUFFLE(3, 1, 3, 1)));
  const __m256i iy = _mm256_castps_si256(
      _mm256_shuffle_ps(_mm256_castsi256_ps(v_a), _mm256_castsi256_ps(v_b), _MM_SHUFFLE(3, 1, 3, 1)));
  const __m256i u_low = _mm256_castps_si256(
      _mm256_shuffle_ps(_mm256_castsi256_ps(u_a), _mm256_castsi256_ps(u_b), _MM_SHUFFLE(2, 0, 2, 0)));
  const __m256i v_low = _mm256_castps_si256(
      _mm256_shuffle_ps(_mm256_castsi256_ps(v_a), _mm256_castsi256_ps(v_b), _MM_SHUFFLE(2, 0, 2, 0)));
  const __m256i fx = _mm256_and_si256(_mm256_srli_epi32(u_low, kPositionFractionBits - kWeightBits), fraction_mask);
  const __m256i fy = _mm256_and_si256(_mm256_srli_epi32(v_low, kPositionFractionBits - kWeightBits), fraction_mask);
  // bilinear_weights(), eight at a time.
  const __m256i w11 = _mm256_srli_epi32(_mm256_mullo_epi32(fx, fy), 10);
  const __m256i w01 = _mm256_sub_epi32(_mm256_slli_epi32(fx, 2), w11);
  const __m256i w10 = _mm256_sub_epi32(_mm256_slli_epi32(fy, 2), w11);
  const __m256i w00 = _mm256_sub_epi32(_mm256_sub_epi32(_mm256_set1_epi32(static_cast<int>(kBlendOne)), w01),
                                       _mm256_add_epi32(w10, w11));
  const __m256i w_top = _mm256_or_si256(w00, _mm256_slli_epi32(w01, 16));
  const __m256i w_bottom = _mm256_or_si256(w10, _mm256_slli_epi32(w11, 16));

  const __m256i stride = _mm256_set1_epi32(static_cast<int>(g.stride));
  __m256i t00, t01, t10, t11;
  if constexpr (!Clamp) {
    const __m256i offset = _mm256_add_epi32(
        _mm256_mullo_epi32(iy, stride), C == 3 ? _mm256_add_epi32(ix, _mm256_add_epi32(ix, ix)) : _mm256_slli_epi32(ix, 2));
    // For RGB the right-hand texels are read one byte early (so their 4-byte word ends
    // inside the image) and shifted down.
    constexpr int right = C == 3 ? C - 1 : C;
    t00 = _mm256_i32gather_epi32(reinterpret_cast<const int*>(g.base), offset, 1);
    t10 = _mm256_i32gather_epi32(reinterpret_cast<const int*>(g.base + g.stride), offset, 1);
    t01 = _mm256_i32gather_epi32(reinterpret_cast<const int*>(g.base + right), offset, 1);
    t11 = _mm256_i32gather_epi32(reinterpret_cast<const int*>(g.base + g.stride + right), offset, 1);
    if constexpr (C == 3) {
      t01 = _mm256_srli_epi32(t01, 8);
      t11 = _mm256_srli_epi32(t11, 8);
    }
  } else {
    // Clamp-to-edge: each of the four texels has its own clamped column and row. An
    // RGB texel in column x > 0 is read as the 4-byte word ending with it (then shifted
    // down), in column 0 as the word starting with it (needs a width of 2 or more).
    const __m256i zero32 = _mm256_setzero_si256(), one = _mm256_set1_epi32(1);
    const __m256i max_x = _mm256_set1_epi32(g.max_x), max_y = _mm256_set1_epi32(g.max_y);
    const __m256i x0 = _mm256_min_epi32(_mm256_max_epi32(ix, zero32), max_x);
    const __m256i x1 = _mm256_min_epi32(_mm256_max_epi32(_mm256_add_epi32(ix, one), zero32), max_x);
    const __m256i row0 = _mm256_mullo_epi32(_mm256_min_epi32(_mm256_max_epi32(iy, zero32), max_y), stride);
    const __m256i row1 =
        _mm256_mullo_epi32(_mm256_min_epi32(_mm256_max_epi32(_mm256_add_epi32(iy, one), zero32), max_y), stride);
    __m256i col0, col1, shift0 = zero32, shift1 = zero32;
    if constexpr (C == 3) {
      const __m256i early0 = _mm256_min_epi32(x0, one), early1 = _mm256_min_epi32(x1, one);
      col0 = _mm256_sub_epi32(_mm256_add_epi32(x0, _mm256_add_epi32(x0, x0)), early0);
      col1 = _mm256_sub_epi32(_mm256_add_epi32(x1, _mm256_add_epi32(x1, x1)), early1);
      shift0 = _mm256_slli_epi32(early0, 3);
      shift1 = _mm256_slli_epi32(early1, 3);
    } else {
      col0 = _mm256_slli_epi32(x0, 2);
      col1 = _mm256_slli_epi32(x1, 2);
    }
    const auto* base = reinterpret_cast<const int*>(g.base);
    t00 = _mm256_srlv_epi32(_mm256_i32gather_epi32(base, _mm256_add_epi32(row0, col0), 1), shift0);
    t01 = _mm256_srlv_epi32(_mm256_i32gather_epi32(base, _mm256_add_epi32(row0, col1), 1), shift1);
    t10 = _mm256_srlv_epi32(_mm256_i32gather_epi32(base, _mm256_add_epi32(row1, col0), 1), shift0);
    t11 = _mm256_srlv_epi32(_mm256_i32gather_epi32(base, _mm256_add_epi32(row1, col1), 1), shift1);
  }
  // (p00, p01) and (p10, p11) byte pairs per channel, widened to 16 bits: one
  // register per pixel pair (k, k+4), as the one-pixel loop has per pixel.
  const __m256i top_lo = _mm256_unpacklo_epi8(t00, t01), top_hi = _mm256_unpackhi_epi8(t00, t01);
  const __m256i bot_lo = _mm256_unpacklo_epi8(t10, t11), bot_hi = _mm256_unpackhi_epi8(t10, t11);
#define MIEN_BLEND_PAIR(top_pairs, bottom_pairs, selector)                                                       \
  _mm256_srli_epi32(                                                                                            \
      _mm256_add_epi32(_mm256_add_epi32(_mm256_madd_epi16(top_pairs, _mm256_shuffle_epi32(w_top, selector)),       \
                                        _mm256_madd_epi16(bottom_pairs, _mm256_shuffle_epi32(w_bottom, selector))), \
                       rounding),                                                                                \
      kBlendBits)
  const __m256i s0 = MIEN_BLEND_PAIR(_mm256_unpacklo_epi8(top_lo, zero), _mm256_unpacklo_epi8(bot_lo, zero), 0x00);
  const __m256i s1 = MIEN_BLEND_PAIR(_mm256_unpackhi_epi8(top_lo, zero), _mm256_unpackhi_epi8(bot_lo, zero), 0x55);
  const __m256i s2 = MIEN_BLEND_PAIR(_mm256_unpacklo_epi8(top_hi, zero), _mm256_unpacklo_epi8(bot_hi, zero), 0xAA);
  const __m256i s3 = MIEN_BLEND_PAIR(_mm256_unpackhi_epi8(top_hi, zero), _mm256_unpackhi_epi8(bot_hi, zero), 0xFF);
#undef MIEN_BLEND_PAIR
  return _mm256_packus_epi16(_mm256_packs_epi32(s0, s1), _mm256_packs_epi32(s2, s3));
}

/// Stores eight blended pixels (blend_eight's layout) as C-byte pixels, exactly: for
/// RGB the first 16-byte store spills 4 bytes into pixels 4-5, which the exact
/// 8 + 4-byte stores of the high half then overwrite; nothing beyond the 8 pixels is
/// touched.
template <int C>
__attribute__((target("avx2"), always_inline)) inline void store_eight(std::uint8_t* out, __m256i packed) {
  if constexpr (C == 4) {
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), packed);
  } else {
    const __m256i compact = _mm256_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1, 0, 1, 2, 4, 5,
                                             6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
    packed = _mm256_shuffle_epi8(packed, compact);
    const __m128i high = _mm256_extracti128_si256(packed, 1);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm256_castsi256_si128(packed));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(out + 12), high);
    const auto tail = static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_srli_si128(high, 8)));
    std::memcpy(out + 20, &tail, 4);
  }
}

/// A span of at least 8 pixels, eight at a time; the last group is placed
/// to end exactly at the span's end (overlapping the one before it, whose pixels it
/// rewrites with the same values).
template <int C, bool Clamp>
__attribute__((target("avx2"))) void warp_span_avx2(const TexelGrid g, std::uint8_t* out, int count, std::int64_t u,
                                                    std::int64_t v, std::int64_t du, std::int64_t dv) {
  static_assert(C == 3 || C == 4);
  // (A lambda would not inherit the avx2 target, hence the macro.)
#define MIEN_POSITIONS(p, d, a, b)                                  \
  a = _mm256_set_epi64x(p + 5 * d, p + 4 * d, p + d, p);            \
  b = _mm256_set_epi64x(p + 7 * d, p + 6 * d, p + 3 * d, p + 2 * d)
  __m256i u_a, u_b, v_a, v_b;
  MIEN_POSITIONS(u, du, u_a, u_b);
  MIEN_POSITIONS(v, dv, v_a, v_b);
  const __m256i u_step = _mm256_set1_epi64x(8 * du), v_step = _mm256_set1_epi64x(8 * dv);
  int n = 0;
  for (; n + 8 <= count; n += 8, out += 8 * C) {
    store_eight<C>(out, blend_eight<C, Clamp>(g, u_a, u_b, v_a, v_b));
    u_a = _mm256_add_epi64(u_a, u_step);
    u_b = _mm256_add_epi64(u_b, u_step);
    v_a = _mm256_add_epi64(v_a, v_step);
    v_b = _mm256_add_epi64(v_b, v_step);
  }
  if (n == count) return;
  const int last = count - 8;
  const std::int64_t u_last = u + last * du, v_last = v + last * dv;
  MIEN_POSITIONS(u_last, du, u_a, u_b);
  MIEN_POSITIONS(v_last, dv, v_a, v_b);
#undef MIEN_POSITIONS
  store_eight<C>(out - (n - last) * C, blend_eight<C, Clamp>(g, u_a, u_b, v_a, v_b));
}

bool cpu_has_avx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
#endif

/// One destination row of `count` pixels, sampled from `src` along the walk (u, v) +
/// n (du, dv). Clamp = false requires every sampled position to lie in
/// [0, W-1) x [0, H-1) (texel space), so that all four texels exist.
template <int C, bool Clamp>
__attribute__((always_inline)) inline void warp_span(const TexelGrid grid, std::uint8_t* out, int count, std::int64_t u, std::int64_t v,
               const std::int64_t du, const std::int64_t dv) {
#if defined(MIEN_WARP_AVX2)
  if constexpr (C == 3 || C == 4) {
    if (count >= 8 && (!Clamp || grid.max_x >= 1) && cpu_has_avx2()) {
      warp_span_avx2<C, Clamp>(grid, out, count, u, v, du, dv);
      return;
    }
  }
#endif
#if defined(__SSE2__)
  if constexpr (C == 3 || C == 4) {
    // All channels of a pixel at once: texels interleaved as (p00, p01) and (p10, p11)
    // 16-bit pairs, and pmaddwd applies two weights per channel in one instruction.
    const __m128i zero = _mm_setzero_si128();
    const __m128i rounding = _mm_set1_epi32(1 << (kBlendBits - 1));
    const auto load4 = [](const std::uint8_t* p) {
      std::uint32_t bits;
      std::memcpy(&bits, p, 4);
      return _mm_cvtsi32_si128(static_cast<int>(bits));
    };
    const auto load3 = [&](const std::uint8_t* p) {
      if constexpr (C == 4) return load4(p);
      std::uint16_t low;
      std::memcpy(&low, p, 2);
      return _mm_cvtsi32_si128(static_cast<int>(low | (std::uint32_t{p[2]} << 16)));
    };
    for (int n = 0; n < count; ++n, out += C, u += du, v += dv) {
      const TexelQuad<C, Clamp> q(grid, u, v);
      // Without clamping p01 and p11 are right neighbours, so p00 and p10 can be read
      // as 4 bytes; p01 and p11 are read 3 bytes deep (4 for RGBA).
      const __m128i t0 = Clamp ? load3(q.p00) : load4(q.p00), b0 = Clamp ? load3(q.p10) : load4(q.p10);
      const __m128i top = _mm_unpacklo_epi8(_mm_unpacklo_epi8(t0, load3(q.p01)), zero);
      const __m128i bottom = _mm_unpacklo_epi8(_mm_unpacklo_epi8(b0, load3(q.p11)), zero);
      const __m128i w_top = _mm_set1_epi32(static_cast<int>(q.w.w00 | (q.w.w01 << 16)));
      const __m128i w_bottom = _mm_set1_epi32(static_cast<int>(q.w.w10 | (q.w.w11 << 16)));
      __m128i sum = _mm_add_epi32(_mm_madd_epi16(top, w_top), _mm_madd_epi16(bottom, w_bottom));
      sum = _mm_srli_epi32(_mm_add_epi32(sum, rounding), kBlendBits);
      sum = _mm_packus_epi16(_mm_packs_epi32(sum, sum), zero);
      const auto bits = static_cast<std::uint32_t>(_mm_cvtsi128_si32(sum));
      // RGB: a 4-byte store spills into the next pixel of the span, which is written
      // next anyway; only the span's last pixel gets an exact 3-byte store.
      if (C == 4 || n + 1 < count)
        std::memcpy(out, &bits, 4);
      else
        std::memcpy(out, &bits, 3);
    }
    return;
  }
#endif
  for (int n = 0; n < count; ++n, out += C, u += du, v += dv) {
    const TexelQuad<C, Clamp> q(grid, u, v);
    for (int c = 0; c < C; ++c)
      out[c] = static_cast<std::uint8_t>(
          (q.p00[c] * q.w.w00 + q.p01[c] * q.w.w01 + q.p10[c] * q.w.w10 + q.p11[c] * q.w.w11 +
           (1u << (kBlendBits - 1))) >>
          kBlendBits);
  }
}

/// Narrows [a, b) to the steps n at which start + n*step stays inside [lo, hi], with a
/// step of safety on each side against rounding.
void narrow_to_interior(double start, double step, double lo, double hi, int& a, int& b) {
  if (step == 0.0) {
    if (start < lo || start > hi) b = a;
    return;
  }
  double n_lo = (lo - start) / step, n_hi = (hi - start) / step;
  if (n_lo > n_hi) std::swap(n_lo, n_hi);
  // Truncation instead of ceil/floor (library calls without SSE4.1); the extra step
  // on the left only makes the unchecked part one pixel shorter.
  if (n_lo > -1.0) a = std::max(a, static_cast<int>(std::min(n_lo, 1e9)) + 2);
  if (n_hi < 1e9) b = std::min(b, n_hi < 0.0 ? 0 : static_cast<int>(n_hi));
}

template <int C>
void warp_triangle_rows(const Image& src, const Vec2 from[3], const Vec2 to[3], Image& dst, int row_begin,
                        int row_end) {
  const bool still = from[0] == to[0] && from[1] == to[1] && from[2] == to[2];
  if (still && src.width == dst.width && src.height == dst.height) {
    detail::rasterize_spans(to[0], to[1], to[2], dst.width, row_begin, row_end, [&](int y, int x0, int x1) {
      std::memcpy(dst.row(y) + x0 * C, src.row(y) + x0 * C, static_cast<std::size_t>(x1 - x0) * C);
    });
    return;
  }
  AffineMap m;
  if (!triangle_map(from, to, m)) return;

  // Covered centres lie in the snapped destination triangle, so their source positions
  // lie in its image under the map: that decides whether clamping can be skipped.
  detail::SnappedTriangle snapped;
  if (!detail::snap_triangle(to[0], to[1], to[2], snapped)) return;
  double u_lo = HUGE_VAL, u_hi = -HUGE_VAL, v_lo = HUGE_VAL, v_hi = -HUGE_VAL;
  for (int k = 0; k < 3; ++k) {
    const double x = static_cast<double>(snapped.x[k]) / detail::kSubpixelOne;
    const double y = static_cast<double>(snapped.y[k]) / detail::kSubpixelOne;
    const double u = m.ux * x + m.uy * y + m.u0, v = m.vx * x + m.vy * y + m.v0;
    u_lo = std::min(u_lo, u), u_hi = std::max(u_hi, u), v_lo = std::min(v_lo, v), v_hi = std::max(v_hi, v);
  }
  // Positions far outside any image only come from (nearly) degenerate triangles; they
  // would overflow the fixed-point walk.
  constexpr double kFar = 1 << 28;
  if (!(u_lo > -kFar && u_hi < kFar && v_lo > -kFar && v_hi < kFar)) return;
  // Beyond the walk's rounding (2^-13 from kWeightRounding, 1e-5 of drift), so the
  // right and bottom neighbours of every sampled texel exist.
  constexpr double kMargin = 1e-3;
  const bool interior = u_lo >= kMargin && v_lo >= kMargin && u_hi <= src.width - 1 - kMargin &&
                        v_hi <= src.height - 1 - kMargin;

  const std::int64_t du = to_fixed(m.ux), dv = to_fixed(m.vx);
  const TexelGrid grid(src);
  const double u_max = src.width - 1 - kMargin, v_max = src.height - 1 - kMargin;
  detail::rasterize_snapped_spans(snapped, dst.width, row_begin, row_end, [&](int y, int x0, int x1) {
    const double px = x0 + 0.5, py = y + 0.5;
    const double u_start = m.ux * px + m.uy * py + m.u0, v_start = m.vx * px + m.vy * py + m.v0;
    const std::int64_t u = to_fixed(u_start) + kWeightRounding;
    const std::int64_t v = to_fixed(v_start) + kWeightRounding;
    const int count = x1 - x0;
    std::uint8_t* out = dst.row(y) + x0 * C;
    if (interior) {
      warp_span<C, false>(grid, out, count, u, v, du, dv);
      return;
    }
    // Only the part of the span whose samples come near the source's edge needs
    // clamping: [0, a) and [b, count) clamp, [a, b) runs unchecked.
    int a = 0, b = count;
    narrow_to_interior(u_start, m.ux, kMargin, u_max, a, b);
    narrow_to_interior(v_start, m.vx, kMargin, v_max, a, b);
    if (a >= b) {
      warp_span<C, true>(grid, out, count, u, v, du, dv);
      return;
    }
    warp_span<C, true>(grid, out, a, u, v, du, dv);
    warp_span<C, false>(grid, out + a * C, b - a, u + a * du, v + a * dv, du, dv);
    warp_span<C, true>(grid, out + b * C, count - b, u + b * du, v + b * dv, du, dv);
  });
}

template <int C>
void warp_rows(const Image& src, const std::vector<Vec2>& from, const std::vector<Vec2>& to,
               const std::vector<Triangle>& triangles, Image& dst, int row_begin, int row_end) {
  for (const Triangle& t : triangles) {
    const Vec2 f[3] = {from[t[0]], from[t[1]], from[t[2]]};
    const Vec2 d[3] = {to[t[0]], to[t[1]], to[t[2]]};
    warp_triangle_rows<C>(src, f, d, dst, row_begin, row_end);
  }
}

void warp_band(const Image& src, const std::vector<Vec2>& from, const std::vector<Vec2>& to,
               const std::vector<Triangle>& triangles, Image& dst, int row_begin, int row_end) {
  switch (src.channels) {
    case 1: return warp_rows<1>(src, from, to, triangles, dst, row_begin, row_end);
    case 2: return warp_rows<2>(src, from, to, triangles, dst, row_begin, row_end);
    case 3: return warp_rows<3>(src, from, to, triangles, dst, row_begin, row_end);
    case 4: return warp_rows<4>(src, from, to, triangles, dst, row_begin, row_end);
    default: MIEN_ASSERT(false, "warp: channel count must be 1 to 4, got " + std::to_string(src.channels));
  }
}

}  // namespace

void warp_triangles(const Image& source, const std::vector<Vec2>& from, const std::vector<Vec2>& to,
                    const std::vector<Triangle>& triangles, Image& destination, const WarpOptions& options) {
  MIEN_ASSERT_EQ(to.size(), from.size(), "warp: one destination vertex per source vertex");
  MIEN_ASSERT_EQ(destination.channels, source.channels, "warp: the destination has the source's channel count");
  MIEN_ASSERT(!source.empty() && !destination.empty(), "warp: non-empty images");
  MIEN_ASSERT(&source != &destination, "warp: source and destination must be different images");
  for (const Triangle& t : triangles)
    MIEN_ASSERT(t[0] >= 0 && t[1] >= 0 && t[2] >= 0 && static_cast<std::size_t>(std::max({t[0], t[1], t[2]})) < from.size(),
                "warp: triangle vertex indices within the vertices");

  int threads = options.threads;
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, std::max(1, destination.height / 16));  // bands of at least 16 rows
  if (threads == 1) {
    warp_band(source, from, to, triangles, destination, 0, destination.height);
    return;
  }
  // Horizontal bands: each thread rasterizes every triangle clipped to its rows, so no
  // two threads ever write the same pixel.
  std::vector<std::thread> workers;
  workers.reserve(static_cast<std::size_t>(threads - 1));
  const auto band_start = [&](int k) {
    return static_cast<int>(static_cast<long long>(destination.height) * k / threads);
  };
  for (int k = 1; k < threads; ++k)
    workers.emplace_back([&, k] { warp_band(source, from, to, triangles, destination, band_start(k), band_start(k + 1)); });
  warp_band(source, from, to, triangles, destination, 0, band_start(1));
  for (std::thread& w : workers) w.join();
}

Image warp_image(const Image& source, const std::vector<Vec2>& from, const std::vector<Vec2>& to,
                 const std::vector<Triangle>& triangles, const WarpOptions& options) {
  Image destination = source;
  warp_triangles(source, from, to, triangles, destination, options);
  return destination;
}

}  // namespace mien
