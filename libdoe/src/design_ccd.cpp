#include <cmath>
#include <stdexcept>
#include <string>

#include "design_size.h"
#include "repose/doe/design.h"

namespace repose::doe {

double ccdAlpha(std::size_t k, const CcdOptions& o) {
  if (k < 2) throw std::invalid_argument("a central composite design needs at least 2 factors");
  if (o.type == CcdType::faceCentred) return 1;
  const double F = std::pow(2.0, static_cast<double>(k));
  const double kd = static_cast<double>(k);
  switch (o.alpha) {
    case CcdAlpha::rotatable:
      return std::pow(F, 0.25);  // Box & Hunter 1957
    case CcdAlpha::orthogonalBlocking: {
      // Box & Hunter 1957: the blocks are orthogonal when Σx_i²/n is the same in each block,
      // F/(F + n0c) = 2α²/(2k + n0a). rsm's star() and pyDOE3's star() solve the same equation.
      const double cube = F / (F + static_cast<double>(o.cubeCentres));
      return std::sqrt(cube * (2 * kd + static_cast<double>(o.axialCentres)) / 2);
    }
    case CcdAlpha::orthogonalQuadratic: {
      // Myers, Montgomery & Anderson-Cook, Response Surface Methodology: α⁴ = F Q / 4,
      // Q = (√(F + T) − √F)², T = 2k + n0: makes the quadratic columns orthogonal.
      const double n0 = static_cast<double>(o.cubeCentres + o.axialCentres);
      const double q = std::pow(std::sqrt(F + 2.0 * kd + n0) - std::sqrt(F), 2);
      return std::pow(F * q / 4, 0.25);
    }
    case CcdAlpha::value:
      if (!(o.alphaValue > 0) || !std::isfinite(o.alphaValue))
        throw std::invalid_argument("CCD alpha must be a finite number > 0, got " + std::to_string(o.alphaValue));
      return o.alphaValue;
  }
  return 1;
}

Matrix centralComposite(std::size_t k, const CcdOptions& o) {
  const double kd = static_cast<double>(k);
  detail::requireDesignSize(
      std::pow(2.0, kd) + 2 * kd + static_cast<double>(o.cubeCentres) + static_cast<double>(o.axialCentres), kd,
      "a central composite design of " + std::to_string(k) + " factors and " + std::to_string(o.cubeCentres) + " + " +
          std::to_string(o.axialCentres) + " centre points");
  const double alpha = ccdAlpha(k, o);
  // Inscribed: the same design shrunk by α so the axial points land on ±1.
  const double scale = o.type == CcdType::inscribed ? 1 / alpha : 1;
  Matrix m = fullFactorial(k, 2);
  for (auto& run : m)
    for (double& v : run) v *= scale;
  m = withCentrePoints(std::move(m), o.cubeCentres);
  for (std::size_t f = 0; f < k; ++f)
    for (double s : {-1.0, 1.0}) {
      std::vector<double> run(k, 0.0);
      run[f] = s * alpha * scale;
      m.push_back(run);
    }
  return withCentrePoints(std::move(m), o.axialCentres);
}

}  // namespace repose::doe
