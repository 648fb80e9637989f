// SPDX-License-Identifier: BSD-3-Clause
#include "synth/drape_links.hpp"

#include <algorithm>
#include <cmath>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define NT_DRAPE_AVX512 1
#include <immintrin.h>
#endif

namespace nt::synth::detail {

static_assert(sizeof(Vec) == 3 * sizeof(double), "positions are read as one array of coordinates");

std::vector<Link> links(const std::vector<ClothConstraints::Pair>& pairs, const std::vector<double>& w,
                        double alpha_tilde) {
  std::vector<Link> out;
  out.reserve(pairs.size());
  for (const auto& p : pairs) {
    const double denominator = w[p.a] + w[p.b] + alpha_tilde;
    if (denominator <= 0) continue;
    out.push_back(
        {p.a, p.b, p.rest, w[p.a] / denominator, w[p.b] / denominator, p.rest > 0 ? 1 / (p.rest * p.rest) : 0});
  }
  return out;
}

LinkGroups::LinkGroups(const std::vector<Link>& ls, std::size_t vertex_count) {
  std::vector<int> group_of(ls.size());
  std::vector<std::vector<bool>> used;  // used[g][v]: group g touches vertex v
  for (std::size_t i = 0; i < ls.size(); ++i) {
    std::size_t g = 0;
    while (g < used.size() && (used[g][ls[i].a] || used[g][ls[i].b])) ++g;
    if (g == used.size()) used.emplace_back(vertex_count, false);
    used[g][ls[i].a] = used[g][ls[i].b] = true;
    group_of[i] = static_cast<int>(g);
  }
  links_.reserve(ls.size());
  for (std::size_t g = 0; g < used.size(); ++g) {
    for (std::size_t i = 0; i < ls.size(); ++i)
      if (group_of[i] == static_cast<int>(g)) links_.push_back(ls[i]);
    group_end_.push_back(links_.size());
  }
  for (const Link& l : links_) {
    a3_.push_back(3 * l.a), b3_.push_back(3 * l.b);
    rest_.push_back(l.rest), ka_.push_back(l.ka), kb_.push_back(l.kb), inverse_rest2_.push_back(l.inverse_rest2);
  }
  a3_.resize(links_.size() + 8, 0), b3_.resize(links_.size() + 8, 0);
  rest_.resize(links_.size() + 8, 0), ka_.resize(links_.size() + 8, 0), kb_.resize(links_.size() + 8, 0);
  inverse_rest2_.resize(links_.size() + 8, 0);
}

void LinkGroups::project_all(std::vector<Vec>& x, bool backward, bool simd) const {
  const bool vector = simd && simd_projections_available();
  const std::size_t groups = group_end_.size();
  for (std::size_t k = 0; k < groups; ++k) {
    const std::size_t g = backward ? groups - 1 - k : k;
    const std::size_t begin = g == 0 ? 0 : group_end_[g - 1], end = group_end_[g];
    if (vector)
      project_group_avx512(x.data()->data(), begin, end);
    else
      project_group_scalar(x, begin, end);
  }
}

void LinkGroups::project_group_scalar(std::vector<Vec>& x, std::size_t begin, std::size_t end) const {
  for (std::size_t i = begin; i < end; ++i) project_near_rest(x, links_[i]);
}

#ifdef NT_DRAPE_AVX512

bool simd_projections_available() {
  static const bool available = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  return available;
}

// GCC 12's intrinsics start some results from _mm512_undefined_pd().
#pragma GCC diagnostic push
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace {

#define NT_AVX512 __attribute__((target("avx512f,avx512vl")))

// Vertices as rows [x y z] in memory, eight of them as three registers of
// coordinates (x0..x7, y0..y7, z0..z7) and back: loaded and stored row by
// row (24 bytes each), transposed in registers. A first version that
// gathered and scattered single coordinates was no faster than the scalar loop.
struct Rows {
  __m512d x, y, z;
};

// Rows j and j + 4 in one register.
NT_AVX512 inline __m512d load_pair(const double* x, const int* offset, int j) {
  return _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_maskz_loadu_pd(0x7, x + offset[j])),
                            _mm256_maskz_loadu_pd(0x7, x + offset[j + 4]), 1);
}

NT_AVX512 inline Rows load_rows(const double* x, const int* offset) {
  const __m512d r0 = load_pair(x, offset, 0), r1 = load_pair(x, offset, 1), r2 = load_pair(x, offset, 2),
                r3 = load_pair(x, offset, 3);
  const __m512d t0 = _mm512_unpacklo_pd(r0, r1), t1 = _mm512_unpackhi_pd(r0, r1);  // x0 x1 z0 z1 x4 x5 z4 z5, y..
  const __m512d t2 = _mm512_unpacklo_pd(r2, r3), t3 = _mm512_unpackhi_pd(r2, r3);  // x2 x3 z2 z3 x6 x7 z6 z7, y..
  const __m512i even = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0), odd = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
  return {_mm512_permutex2var_pd(t0, even, t2), _mm512_permutex2var_pd(t1, even, t3),
          _mm512_permutex2var_pd(t0, odd, t2)};
}

// The first `count` rows of `v` back to memory.
NT_AVX512 inline void store_rows(double* x, const int* offset, const Rows& v, std::size_t count) {
  const __m512i even = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0), odd = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
  const __m512d u01 = _mm512_permutex2var_pd(v.x, even, v.z), u23 = _mm512_permutex2var_pd(v.x, odd, v.z);
  const __m512d v23 = _mm512_shuffle_f64x2(v.y, v.y, _MM_SHUFFLE(3, 3, 1, 1));
  const __m512d r[4] = {_mm512_unpacklo_pd(u01, v.y), _mm512_unpackhi_pd(u01, v.y), _mm512_unpacklo_pd(u23, v23),
                        _mm512_unpackhi_pd(u23, v23)};
  for (std::size_t j = 0; j < count; ++j) {
    const __m512d pair = r[j % 4];
    _mm256_mask_storeu_pd(x + offset[j], 0x7, j < 4 ? _mm512_castpd512_pd256(pair) : _mm512_extractf64x4_pd(pair, 1));
  }
}

}  // namespace

// project_near_rest on eight links at once: the same operations in the same
// order, lane by lane; both branches are computed and the lane's one kept.
NT_AVX512 void LinkGroups::project_group_avx512(double* x, std::size_t begin, std::size_t end) const {
  const __m512d one = _mm512_set1_pd(1.0), half = _mm512_set1_pd(0.5);
  const __m512d near_low = _mm512_set1_pd(kNearLow), near_high = _mm512_set1_pd(kNearHigh);
  const __m512d tiny = _mm512_set1_pd(1e-24);
  for (std::size_t i = begin; i < end; i += 8) {
    const std::size_t count = std::min<std::size_t>(8, end - i);
    Rows a = load_rows(x, a3_.data() + i), b = load_rows(x, b3_.data() + i);
    __m512d dx = _mm512_sub_pd(a.x, b.x), dy = _mm512_sub_pd(a.y, b.y), dz = _mm512_sub_pd(a.z, b.z);
    const __m512d length2 =
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
    const __m512d t = _mm512_mul_pd(length2, _mm512_loadu_pd(inverse_rest2_.data() + i));
    // Near: !(t < low || t > high), as the scalar test (true for NaN).
    const __mmask8 near = _mm512_cmp_pd_mask(t, near_low, _CMP_NLT_UQ) & _mm512_cmp_pd_mask(t, near_high, _CMP_NGT_UQ);
    // Far and of no length: left as they are.
    const __mmask8 moved = __mmask8(~(__mmask8(~near) & _mm512_cmp_pd_mask(length2, tiny, _CMP_LT_OQ)));
    __m512d factor = _mm512_mul_pd(half, _mm512_sub_pd(t, one));
    // The square root and division only where a lane needs them: they take
    // longer than all the rest, and nearly every link is near its rest length.
    if (__mmask8(~near) & __mmask8((1u << count) - 1)) {
      const __m512d length = _mm512_sqrt_pd(length2);
      const __m512d far_factor = _mm512_div_pd(_mm512_sub_pd(length, _mm512_loadu_pd(rest_.data() + i)), length);
      factor = _mm512_mask_blend_pd(near, far_factor, factor);
    }
    dx = _mm512_mul_pd(dx, factor), dy = _mm512_mul_pd(dy, factor), dz = _mm512_mul_pd(dz, factor);
    const __m512d ka = _mm512_loadu_pd(ka_.data() + i), kb = _mm512_loadu_pd(kb_.data() + i);
    a.x = _mm512_mask_sub_pd(a.x, moved, a.x, _mm512_mul_pd(ka, dx));
    a.y = _mm512_mask_sub_pd(a.y, moved, a.y, _mm512_mul_pd(ka, dy));
    a.z = _mm512_mask_sub_pd(a.z, moved, a.z, _mm512_mul_pd(ka, dz));
    b.x = _mm512_mask_add_pd(b.x, moved, b.x, _mm512_mul_pd(kb, dx));
    b.y = _mm512_mask_add_pd(b.y, moved, b.y, _mm512_mul_pd(kb, dy));
    b.z = _mm512_mask_add_pd(b.z, moved, b.z, _mm512_mul_pd(kb, dz));
    // Lanes past the group's end belong to the next group, which may share
    // vertices with this one: they are not stored.
    store_rows(x, a3_.data() + i, a, count);
    store_rows(x, b3_.data() + i, b, count);
  }
}

#pragma GCC diagnostic pop

#else

bool simd_projections_available() { return false; }

void LinkGroups::project_group_avx512(double*, std::size_t, std::size_t) const {}

#endif

}  // namespace nt::synth::detail
