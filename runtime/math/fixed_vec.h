// FixedVec2/3/4 and FixedMat3/4: GLM-shaped vectors and column-major matrices over
// Fixed16, so that scene and vertex code written over facet::rvec4 / rmat4
// (real.h) compiles unchanged against GLM in float builds. The shape follows GLM:
// members x y z w, v[i], m[column][row], m[c] is column c, FixedVec4(v3, w),
// FixedMat4(diagonal), and free dot, cross, length, normalize, mix, min, max, clamp
// found by ADL. Default-constructed vectors and matrices are zero (GLM leaves
// them uninitialized, so generic code must not rely on either).
//
// Sums of products (dot, cross, mat * vec, mat * mat) are exact in 64 bits and
// rounded once, ties away from zero, then saturated; see docs/FIXED-POINT.md.
#pragma once

#include <array>
#include <bit>
#include <cstdint>

#include "runtime/core/check.h"
#include "runtime/math/fixed.h"

namespace facet::math {

template <int N>
struct FixedVec;

template <>
struct FixedVec<2> {
  Fixed16 x, y;

  constexpr FixedVec() = default;
  explicit constexpr FixedVec(Fixed16 s) : x(s), y(s) {}
  constexpr FixedVec(Fixed16 x_, Fixed16 y_) : x(x_), y(y_) {}
  explicit constexpr FixedVec(const FixedVec<3>& v);
  explicit constexpr FixedVec(const FixedVec<4>& v);

  static constexpr int length() { return 2; }
  constexpr Fixed16& operator[](int i) { return this->*component(i); }
  constexpr const Fixed16& operator[](int i) const { return this->*component(i); }
  friend constexpr bool operator==(const FixedVec&, const FixedVec&) = default;

 private:
  static constexpr Fixed16 FixedVec::*component(int i) {
    FACET_CHECK(i >= 0 && i < 2, "FixedVec2 index out of range");
    constexpr Fixed16 FixedVec::*members[] = {&FixedVec::x, &FixedVec::y};
    return members[i];
  }
};

template <>
struct FixedVec<3> {
  Fixed16 x, y, z;

  constexpr FixedVec() = default;
  explicit constexpr FixedVec(Fixed16 s) : x(s), y(s), z(s) {}
  constexpr FixedVec(Fixed16 x_, Fixed16 y_, Fixed16 z_) : x(x_), y(y_), z(z_) {}
  constexpr FixedVec(const FixedVec<2>& v, Fixed16 z_) : x(v.x), y(v.y), z(z_) {}
  explicit constexpr FixedVec(const FixedVec<4>& v);

  static constexpr int length() { return 3; }
  constexpr Fixed16& operator[](int i) { return this->*component(i); }
  constexpr const Fixed16& operator[](int i) const { return this->*component(i); }
  friend constexpr bool operator==(const FixedVec&, const FixedVec&) = default;

 private:
  static constexpr Fixed16 FixedVec::*component(int i) {
    FACET_CHECK(i >= 0 && i < 3, "FixedVec3 index out of range");
    constexpr Fixed16 FixedVec::*members[] = {&FixedVec::x, &FixedVec::y, &FixedVec::z};
    return members[i];
  }
};

template <>
struct FixedVec<4> {
  Fixed16 x, y, z, w;

  constexpr FixedVec() = default;
  explicit constexpr FixedVec(Fixed16 s) : x(s), y(s), z(s), w(s) {}
  constexpr FixedVec(Fixed16 x_, Fixed16 y_, Fixed16 z_, Fixed16 w_) : x(x_), y(y_), z(z_), w(w_) {}
  constexpr FixedVec(const FixedVec<3>& v, Fixed16 w_) : x(v.x), y(v.y), z(v.z), w(w_) {}
  constexpr FixedVec(const FixedVec<2>& v, Fixed16 z_, Fixed16 w_) : x(v.x), y(v.y), z(z_), w(w_) {}

  static constexpr int length() { return 4; }
  constexpr Fixed16& operator[](int i) { return this->*component(i); }
  constexpr const Fixed16& operator[](int i) const { return this->*component(i); }
  friend constexpr bool operator==(const FixedVec&, const FixedVec&) = default;

 private:
  static constexpr Fixed16 FixedVec::*component(int i) {
    FACET_CHECK(i >= 0 && i < 4, "FixedVec4 index out of range");
    constexpr Fixed16 FixedVec::*members[] = {&FixedVec::x, &FixedVec::y, &FixedVec::z, &FixedVec::w};
    return members[i];
  }
};

// Dropping trailing components, like glm::vec2(v3) and glm::vec3(v4).
constexpr FixedVec<2>::FixedVec(const FixedVec<3>& v) : x(v.x), y(v.y) {}
constexpr FixedVec<2>::FixedVec(const FixedVec<4>& v) : x(v.x), y(v.y) {}
constexpr FixedVec<3>::FixedVec(const FixedVec<4>& v) : x(v.x), y(v.y), z(v.z) {}

using FixedVec2 = FixedVec<2>;
using FixedVec3 = FixedVec<3>;
using FixedVec4 = FixedVec<4>;

namespace detail {

// An exact sum of products of Q16.16 raws (each a Q32.32 int64). Sums past int64
// wrap (defined, via the builtin) and are counted in carry_, so the total is
// sum_ + carry_ * 2^64 exactly and a carry can only mean "saturate".
class ProductSum {
 public:
  constexpr void add(Fixed16 a, Fixed16 b) { accumulate(std::int64_t{a.raw()} * b.raw()); }
  constexpr void subtract(Fixed16 a, Fixed16 b) { accumulate(-(std::int64_t{a.raw()} * b.raw())); }

  constexpr Fixed16 rounded() const {
    if (carry_ > 0) return Fixed16::max_value();
    if (carry_ < 0) return Fixed16::min_value();
    return Fixed16::from_raw(round_shift(sum_, 16));
  }

 private:
  constexpr void accumulate(std::int64_t product) {
    if (__builtin_add_overflow(sum_, product, &sum_)) carry_ += product < 0 ? -1 : 1;
  }

  std::int64_t sum_ = 0;
  int carry_ = 0;
};

// Sum of squared raws (Q32.32), saturating at 2^64 - 1 (only 4 x (-32768)^2 gets there).
template <int N>
constexpr std::uint64_t sum_of_squares(const FixedVec<N>& v) {
  std::uint64_t sum = 0;
  for (int i = 0; i < N; ++i) {
    const std::uint64_t m = magnitude(v[i].raw());
    const std::uint64_t square = m * m;  // <= 2^62
    sum = square > ~std::uint64_t{0} - sum ? ~std::uint64_t{0} : sum + square;
  }
  return sum;
}

}  // namespace detail

template <int N>
constexpr FixedVec<N> operator+(const FixedVec<N>& a, const FixedVec<N>& b) {
  FixedVec<N> r;
  for (int i = 0; i < N; ++i) r[i] = a[i] + b[i];
  return r;
}
template <int N>
constexpr FixedVec<N> operator-(const FixedVec<N>& a, const FixedVec<N>& b) {
  FixedVec<N> r;
  for (int i = 0; i < N; ++i) r[i] = a[i] - b[i];
  return r;
}
template <int N>
constexpr FixedVec<N> operator-(const FixedVec<N>& a) {
  FixedVec<N> r;
  for (int i = 0; i < N; ++i) r[i] = -a[i];
  return r;
}
template <int N>
constexpr FixedVec<N> operator*(const FixedVec<N>& a, const FixedVec<N>& b) {
  FixedVec<N> r;
  for (int i = 0; i < N; ++i) r[i] = a[i] * b[i];
  return r;
}
template <int N>
constexpr FixedVec<N> operator*(const FixedVec<N>& a, Fixed16 s) {
  FixedVec<N> r;
  for (int i = 0; i < N; ++i) r[i] = a[i] * s;
  return r;
}
template <int N>
constexpr FixedVec<N> operator*(Fixed16 s, const FixedVec<N>& a) {
  return a * s;
}
template <int N>
constexpr FixedVec<N> operator/(const FixedVec<N>& a, const FixedVec<N>& b) {
  FixedVec<N> r;
  for (int i = 0; i < N; ++i) r[i] = a[i] / b[i];
  return r;
}
template <int N>
constexpr FixedVec<N> operator/(const FixedVec<N>& a, Fixed16 s) {
  FixedVec<N> r;
  for (int i = 0; i < N; ++i) r[i] = a[i] / s;
  return r;
}
template <int N>
constexpr FixedVec<N>& operator+=(FixedVec<N>& a, const FixedVec<N>& b) {
  return a = a + b;
}
template <int N>
constexpr FixedVec<N>& operator-=(FixedVec<N>& a, const FixedVec<N>& b) {
  return a = a - b;
}
template <int N>
constexpr FixedVec<N>& operator*=(FixedVec<N>& a, const FixedVec<N>& b) {
  return a = a * b;
}
template <int N>
constexpr FixedVec<N>& operator*=(FixedVec<N>& a, Fixed16 s) {
  return a = a * s;
}
template <int N>
constexpr FixedVec<N>& operator/=(FixedVec<N>& a, Fixed16 s) {
  return a = a / s;
}

template <int N>
constexpr Fixed16 dot(const FixedVec<N>& a, const FixedVec<N>& b) {
  detail::ProductSum sum;
  for (int i = 0; i < N; ++i) sum.add(a[i], b[i]);
  return sum.rounded();
}

constexpr FixedVec3 cross(const FixedVec3& a, const FixedVec3& b) {
  detail::ProductSum x, y, z;
  x.add(a.y, b.z);
  x.subtract(a.z, b.y);
  y.add(a.z, b.x);
  y.subtract(a.x, b.z);
  z.add(a.x, b.y);
  z.subtract(a.y, b.x);
  return {x.rounded(), y.rounded(), z.rounded()};
}

// Correctly rounded; saturates past 32768.
template <int N>
constexpr Fixed16 length(const FixedVec<N>& v) {
  const std::uint64_t root = detail::rounded_sqrt(detail::sum_of_squares(v));  // <= 2^32
  return Fixed16::from_raw(detail::signed_saturated(root, false));
}

// v / length(v) within 0.51 step per component for every non-zero v, however tiny or large:
// the squared length is scaled by 4^j into [2^60, 2^62) before its square root, so
// the divisor keeps 30 significant bits. The zero vector stays zero (GLM gives NaN).
template <int N>
constexpr FixedVec<N> normalize(const FixedVec<N>& v) {
  const std::uint64_t squares = detail::sum_of_squares(v);
  if (squares == 0) return v;
  const int top_bit = 63 - std::countl_zero(squares);
  const int j = (61 - top_bit) >> 1;  // top_bit + 2j is 60 or 61; j >= -1
  const std::uint64_t scaled = j >= 0 ? squares << (2 * j) : squares >> 2;
  const auto root = static_cast<std::int64_t>(detail::rounded_sqrt(scaled));  // sqrt(squares) * 2^j
  FixedVec<N> r;
  for (int i = 0; i < N; ++i) {
    // |v[i]| * 2^j is at most about root <= 2^31, so the numerator stays below 2^48.
    const std::int64_t numerator = j >= 0 ? std::int64_t{v[i].raw()} * (std::int64_t{1} << (16 + j))
                                          : std::int64_t{v[i].raw()} * (std::int64_t{1} << 15);
    r[i] = Fixed16::from_raw(detail::round_divide(numerator, root));
  }
  return r;
}

// Linear interpolation a + (b - a) * t per component (math::mix, one rounding).
template <int N>
constexpr FixedVec<N> mix(const FixedVec<N>& a, const FixedVec<N>& b, Fixed16 t) {
  FixedVec<N> r;
  for (int i = 0; i < N; ++i) r[i] = mix(a[i], b[i], t);
  return r;
}
template <int N>
constexpr FixedVec<N> min(const FixedVec<N>& a, const FixedVec<N>& b) {
  FixedVec<N> r;
  for (int i = 0; i < N; ++i) r[i] = min(a[i], b[i]);
  return r;
}
template <int N>
constexpr FixedVec<N> max(const FixedVec<N>& a, const FixedVec<N>& b) {
  FixedVec<N> r;
  for (int i = 0; i < N; ++i) r[i] = max(a[i], b[i]);
  return r;
}
template <int N>
constexpr FixedVec<N> clamp(const FixedVec<N>& v, Fixed16 lo, Fixed16 hi) {
  FixedVec<N> r;
  for (int i = 0; i < N; ++i) r[i] = clamp(v[i], lo, hi);
  return r;
}

// Square column-major matrix: operator[](c) is column c, so m[c][r] is row r.
template <int N>
class FixedMat {
  static_assert(N == 3 || N == 4, "FixedMat is 3x3 or 4x4");

 public:
  using col_type = FixedVec<N>;

  constexpr FixedMat() = default;
  explicit constexpr FixedMat(Fixed16 diagonal) {
    for (int c = 0; c < N; ++c) columns_[c][c] = diagonal;
  }
  constexpr FixedMat(const col_type& c0, const col_type& c1, const col_type& c2) requires(N == 3)
      : columns_{c0, c1, c2} {}
  constexpr FixedMat(const col_type& c0, const col_type& c1, const col_type& c2, const col_type& c3) requires(N == 4)
      : columns_{c0, c1, c2, c3} {}
  // The upper-left 3x3 of a 4x4, like glm::mat3(m4). (Templates, so that neither
  // is ever taken for a copy constructor.)
  template <int M>
  requires(M == 4 && N == 3) explicit constexpr FixedMat(const FixedMat<M>& m)
      : columns_{col_type(m[0]), col_type(m[1]), col_type(m[2])} {}
  // A 3x3 in the upper left of the identity, like glm::mat4(m3).
  template <int M>
  requires(M == 3 && N == 4) explicit constexpr FixedMat(const FixedMat<M>& m)
      : columns_{col_type(m[0], Fixed16{}), col_type(m[1], Fixed16{}), col_type(m[2], Fixed16{}),
                 col_type(Fixed16{}, Fixed16{}, Fixed16{}, Fixed16(1))} {}

  static constexpr int length() { return N; }
  constexpr col_type& operator[](int c) {
    FACET_CHECK(c >= 0 && c < N, "FixedMat column out of range");
    return columns_[static_cast<std::size_t>(c)];
  }
  constexpr const col_type& operator[](int c) const {
    FACET_CHECK(c >= 0 && c < N, "FixedMat column out of range");
    return columns_[static_cast<std::size_t>(c)];
  }
  friend constexpr bool operator==(const FixedMat&, const FixedMat&) = default;

 private:
  std::array<col_type, N> columns_{};
};

using FixedMat3 = FixedMat<3>;
using FixedMat4 = FixedMat<4>;

template <int N>
constexpr FixedVec<N> operator*(const FixedMat<N>& m, const FixedVec<N>& v) {
  FixedVec<N> r;
  for (int row = 0; row < N; ++row) {
    detail::ProductSum sum;
    for (int c = 0; c < N; ++c) sum.add(m[c][row], v[c]);
    r[row] = sum.rounded();
  }
  return r;
}
template <int N>
constexpr FixedMat<N> operator*(const FixedMat<N>& a, const FixedMat<N>& b) {
  FixedMat<N> r;
  for (int c = 0; c < N; ++c) r[c] = a * b[c];
  return r;
}
template <int N>
constexpr FixedMat<N>& operator*=(FixedMat<N>& a, const FixedMat<N>& b) {
  return a = a * b;
}
template <int N>
constexpr FixedMat<N> transpose(const FixedMat<N>& m) {
  FixedMat<N> r;
  for (int c = 0; c < N; ++c)
    for (int row = 0; row < N; ++row) r[row][c] = m[c][row];
  return r;
}

}  // namespace facet::math
