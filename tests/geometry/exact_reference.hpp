// Test-only exact references: determinants evaluated in GMP rationals, written independently
// of src/geometry (cofactor expansion of the 4x4 / 3x3 homogeneous matrices).
#pragma once
#include <gmp.h>

#include <array>

namespace nhmd::test {

class Q {
 public:
  Q() { mpq_init(v_); }
  explicit Q(double d) : Q() { mpq_set_d(v_, d); }
  Q(const Q& o) : Q() { mpq_set(v_, o.v_); }
  Q& operator=(const Q& o) {
    mpq_set(v_, o.v_);
    return *this;
  }
  ~Q() { mpq_clear(v_); }
  friend Q operator+(const Q& a, const Q& b) { Q r; mpq_add(r.v_, a.v_, b.v_); return r; }
  friend Q operator-(const Q& a, const Q& b) { Q r; mpq_sub(r.v_, a.v_, b.v_); return r; }
  friend Q operator*(const Q& a, const Q& b) { Q r; mpq_mul(r.v_, a.v_, b.v_); return r; }
  [[nodiscard]] int sign() const { return mpq_sgn(v_); }

 private:
  mpq_t v_;
};

/// det [[1 a0 a1] [1 b0 b1] [1 c0 c1]] by cofactors along the first column.
inline int ref_orient2d(const std::array<double, 2>& a, const std::array<double, 2>& b,
                        const std::array<double, 2>& c) {
  const Q a0(a[0]), a1(a[1]), b0(b[0]), b1(b[1]), c0(c[0]), c1(c[1]);
  const Q det = (b0 * c1 - b1 * c0) - (a0 * c1 - a1 * c0) + (a0 * b1 - a1 * b0);
  return det.sign();
}

/// det [[1 a] [1 b] [1 c] [1 d]] (4x4, rows (1, x, y, z)) equals det(b-a, c-a, d-a).
inline int ref_orient3d(const std::array<double, 3>& a, const std::array<double, 3>& b,
                        const std::array<double, 3>& c, const std::array<double, 3>& d) {
  const std::array<const std::array<double, 3>*, 4> r{&a, &b, &c, &d};
  // Expand along the column of ones: sum_i (-1)^i det3(rows without i).
  Q total;
  for (int i = 0; i < 4; ++i) {
    std::array<std::array<Q, 3>, 3> m;
    int row = 0;
    for (int k = 0; k < 4; ++k) {
      if (k == i) continue;
      for (int j = 0; j < 3; ++j) m[row][j] = Q((*r[k])[j]);
      ++row;
    }
    const Q d3 = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                 m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    total = (i % 2 == 0) ? total + d3 : total - d3;
  }
  return total.sign();  // subtracting row a from the others shows det4 = det(b-a, c-a, d-a)
}

}  // namespace nhmd::test
