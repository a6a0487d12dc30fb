#pragma once

#include <cmath>

namespace repose::dem {

/// sin t and cos t. A DEM body turns by ω Δt ≲ 1e-3 rad per step, where the truncated Taylor
/// series (to t⁹ and t¹⁰) is exact in double precision (the first dropped term is below
/// 3e-18 relative for |t| ≤ 0.1) and costs a tenth of libm's sincos; larger angles use libm.
struct SinCos {
  double sin, cos;
};

// Horner forms of the Taylor series in t²: sin t / t to t⁸, cos t to t¹⁰ (reciprocal
// constants: a multiplication is several times cheaper than a division).
inline double sincSeries(double t2) {
  return 1 - t2 * (1.0 / 6) * (1 - t2 * (1.0 / 20) * (1 - t2 * (1.0 / 42) * (1 - t2 * (1.0 / 72))));
}
inline double cosSeries(double t2) {
  return 1 - t2 * 0.5 * (1 - t2 * (1.0 / 12) * (1 - t2 * (1.0 / 30) * (1 - t2 * (1.0 / 56) * (1 - t2 * (1.0 / 90)))));
}

[[gnu::always_inline]] inline SinCos sinCos(double t) {
  const double t2 = t * t;
  // |t| ≤ 1e-3 (the common case): to t⁵ and t⁶, the first dropped terms below 1e-22.
  if (t2 <= 1e-6)
    return {t * (1 - t2 * (1.0 / 6) * (1 - t2 * (1.0 / 20))),
            1 - t2 * 0.5 * (1 - t2 * (1.0 / 12) * (1 - t2 * (1.0 / 30)))};
  if (t2 > 0.01) return {std::sin(t), std::cos(t)};
  return {t * sincSeries(t2), cosSeries(t2)};
}

/// cos t and sin(t)/t from t²: a rotation by the angle |θ| about θ̂ as a quaternion
/// (cos |θ|/2, sinc(|θ|/2) θ/2) needs neither the norm nor the axis.
struct CosSinc {
  double cos, sinc;
};

inline CosSinc cosSinc(double t2) {
  // |t| ≤ 1e-3 (the common case): to t⁴ and t⁶, the first dropped terms below 1e-22.
  if (t2 <= 1e-6)
    return {1 - t2 * 0.5 * (1 - t2 * (1.0 / 12) * (1 - t2 * (1.0 / 30))), 1 - t2 * (1.0 / 6) * (1 - t2 * (1.0 / 20))};
  if (t2 > 0.01) {
    const double t = std::sqrt(t2);
    return {std::cos(t), std::sin(t) / t};
  }
  return {cosSeries(t2), sincSeries(t2)};
}

}  // namespace repose::dem
