#include "repose/doe/surface.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "design_size.h"

namespace repose::doe {

QuadraticForm quadraticForm(const ModelTerms& terms, const Eigen::VectorXd& coefficients) {
  const auto k = static_cast<Eigen::Index>(terms.factors.size());
  if (coefficients.size() != static_cast<Eigen::Index>(terms.terms.size()))
    throw std::invalid_argument("quadraticForm: one coefficient per term expected");
  QuadraticForm q{0, Eigen::VectorXd::Zero(k), Eigen::MatrixXd::Zero(k, k)};
  for (std::size_t t = 0; t < terms.terms.size(); ++t) {
    const auto& powers = terms.terms[t].powers;
    const double c = coefficients(static_cast<Eigen::Index>(t));
    std::vector<Eigen::Index> at;
    for (std::size_t f = 0; f < powers.size(); ++f)
      for (int e = 0; e < powers[f]; ++e) at.push_back(static_cast<Eigen::Index>(f));
    if (at.size() > 2)
      throw std::invalid_argument("term " + terms.name(t) + " is of order " + std::to_string(at.size()) +
                                  "; canonical analysis and steepest ascent take models up to order 2");
    if (at.empty())
      q.b0 += c;
    else if (at.size() == 1)
      q.b(at[0]) += c;
    else if (at[0] == at[1])
      q.B(at[0], at[0]) += c;
    else {
      q.B(at[0], at[1]) += c / 2;
      q.B(at[1], at[0]) += c / 2;
    }
  }
  return q;
}

CanonicalAnalysis canonicalAnalysis(const QuadraticForm& q) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(q.B);
  const Eigen::VectorXd& lambda = eig.eigenvalues();
  const double scale = lambda.cwiseAbs().maxCoeff();
  if (scale == 0) throw std::invalid_argument("the model has no second-order terms: no stationary point");
  Eigen::FullPivLU<Eigen::MatrixXd> lu(q.B);
  if (!lu.isInvertible()) throw std::invalid_argument("the second-order part is singular: no unique stationary point");
  CanonicalAnalysis c;
  c.stationaryPoint = -0.5 * lu.solve(q.b);
  c.stationaryValue = q.b0 + 0.5 * q.b.dot(c.stationaryPoint);
  c.eigenvalues = lambda;
  c.eigenvectors = eig.eigenvectors();
  if (lambda.cwiseAbs().minCoeff() < 1e-8 * scale)
    c.kind = "ridge";
  else if (lambda.maxCoeff() < 0)
    c.kind = "maximum";
  else if (lambda.minCoeff() > 0)
    c.kind = "minimum";
  else
    c.kind = "saddle point";
  return c;
}

Matrix steepestAscent(const QuadraticForm& q, double step, std::size_t steps, bool descent) {
  if (!(step > 0)) throw std::invalid_argument("steepest ascent: step must be > 0, got " + std::to_string(step));
  const double norm = q.b.norm();
  if (norm == 0) throw std::invalid_argument("steepest ascent: the first-order coefficients are all zero");
  detail::requireDesignSize(static_cast<double>(steps), static_cast<double>(q.b.size()), "a steepest-ascent path");
  const Eigen::VectorXd dir = (descent ? -1.0 : 1.0) * q.b / norm;
  Matrix path;
  for (std::size_t s = 0; s < steps; ++s) {
    std::vector<double> x(static_cast<std::size_t>(dir.size()));
    for (Eigen::Index f = 0; f < dir.size(); ++f)
      x[static_cast<std::size_t>(f)] = static_cast<double>(s) * step * dir(f);
    path.push_back(x);
  }
  return path;
}

}  // namespace repose::doe
