#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <tuple>

#include "repose/doe/optimize.h"

namespace repose::doe {

namespace {

using Point = std::vector<double>;
// A grid edge: (0, i, j) from node (i, j) to (i+1, j); (1, i, j) from (i, j) to (i, j+1).
using Edge = std::tuple<int, std::size_t, std::size_t>;

struct Plane {
  const ResponseModel& model;
  double target;
  Point base;  // every factor; the two axes overwritten
  std::size_t fx, fy;
  double x0, dx, y0, dy;

  Point at(double x, double y) const {
    Point p = base;
    p[fx] = x;
    p[fy] = y;
    return p;
  }
  double f(double x, double y) const { return model.predict(at(x, y)) - target; }
};

// Bisection on the edge between two nodes of opposite sign: 80 halvings reach the resolution
// of a double.
Point crossing(const Plane& pl, double xa, double ya, double fa, double xb, double yb) {
  double lo = 0, hi = 1;
  for (int it = 0; it < 80; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double fm = pl.f(xa + mid * (xb - xa), ya + mid * (yb - ya));
    if ((fm >= 0) == (fa >= 0))
      lo = mid;
    else
      hi = mid;
  }
  const double t = 0.5 * (lo + hi);
  return pl.at(xa + t * (xb - xa), ya + t * (yb - ya));
}

}  // namespace

std::size_t TargetCurve::pointCount() const {
  std::size_t n = 0;
  for (const auto& b : branches) n += b.size();
  return n;
}

TargetCurve targetCurve(const ResponseModel& model, double target, const std::vector<Range>& bounds,
                        const TargetCurveOptions& o) {
  const std::size_t k = model.factors.size();
  if (bounds.size() != k)
    throw std::invalid_argument("target curve: " + std::to_string(bounds.size()) + " bounds for " + std::to_string(k) +
                                " factors");
  if (!std::isfinite(target)) throw std::invalid_argument("target curve: the target must be finite");
  for (std::size_t f = 0; f < k; ++f) {
    if (!std::isfinite(bounds[f].low) || !std::isfinite(bounds[f].high))
      throw std::invalid_argument("bounds of " + model.factors[f].name + " must be finite");
    if (!(bounds[f].low < bounds[f].high))
      throw std::invalid_argument("bounds of " + model.factors[f].name + ": low must be below high");
  }
  if (k < 2) throw std::invalid_argument("a target curve needs at least two factors (one factor: solve for the root)");
  if (o.xFactor >= k || o.yFactor >= k || o.xFactor == o.yFactor)
    throw std::invalid_argument("target curve: the two axes must be two different factors");
  if (o.grid < 3) throw std::invalid_argument("target curve: grid must have at least 3 points per axis");
  Point base(k);
  for (std::size_t f = 0; f < k; ++f)
    base[f] = o.fixed.empty() ? 0.5 * (bounds[f].low + bounds[f].high) : o.fixed.at(f);
  const std::size_t n = o.grid;
  const auto& bx = bounds[o.xFactor];
  const auto& by = bounds[o.yFactor];
  const Plane pl{model,
                 target,
                 base,
                 o.xFactor,
                 o.yFactor,
                 bx.low,
                 (bx.high - bx.low) / double(n - 1),
                 by.low,
                 (by.high - by.low) / double(n - 1)};
  auto X = [&](std::size_t i) { return i == n - 1 ? bx.high : pl.x0 + double(i) * pl.dx; };
  auto Y = [&](std::size_t j) { return j == n - 1 ? by.high : pl.y0 + double(j) * pl.dy; };
  TargetCurve curve;
  curve.lowest = std::numeric_limits<double>::infinity();
  curve.highest = -curve.lowest;
  std::vector<double> fn(n * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const double y = model.predict(pl.at(X(i), Y(j)));
      curve.lowest = std::min(curve.lowest, y);
      curve.highest = std::max(curve.highest, y);
      fn[i * n + j] = y - target;
    }
  auto F = [&](std::size_t i, std::size_t j) { return fn[i * n + j]; };
  auto pos = [&](std::size_t i, std::size_t j) { return F(i, j) >= 0; };

  std::map<Edge, Point> points;
  auto edgePoint = [&](const Edge& e) {
    auto it = points.find(e);
    if (it != points.end()) return;
    const auto [dir, i, j] = e;
    const std::size_t i2 = dir == 0 ? i + 1 : i, j2 = dir == 0 ? j : j + 1;
    points.emplace(e, crossing(pl, X(i), Y(j), F(i, j), X(i2), Y(j2)));
  };
  std::map<Edge, std::vector<Edge>> links;
  auto link = [&](const Edge& a, const Edge& b) {
    edgePoint(a);
    edgePoint(b);
    links[a].push_back(b);
    links[b].push_back(a);
  };
  for (std::size_t i = 0; i + 1 < n; ++i)
    for (std::size_t j = 0; j + 1 < n; ++j) {
      // Corners c0 (i,j), c1 (i+1,j), c2 (i+1,j+1), c3 (i,j+1); edges bottom, right, top, left.
      const bool s[4] = {pos(i, j), pos(i + 1, j), pos(i + 1, j + 1), pos(i, j + 1)};
      const Edge e[4] = {{0, i, j}, {1, i + 1, j}, {0, i, j + 1}, {1, i, j}};
      std::vector<int> crossed;
      for (int m = 0; m < 4; ++m)
        if (s[m] != s[(m + 1) % 4]) crossed.push_back(m);
      if (crossed.size() == 2)
        link(e[crossed[0]], e[crossed[1]]);
      else if (crossed.size() == 4) {
        // Saddle cell: the centre's sign says which diagonal pair of corners is joined.
        const bool centre = pl.f(0.5 * (X(i) + X(i + 1)), 0.5 * (Y(j) + Y(j + 1))) >= 0;
        if (centre == s[0]) {
          link(e[0], e[1]);
          link(e[2], e[3]);
        } else {
          link(e[3], e[0]);
          link(e[1], e[2]);
        }
      }
    }

  // Chain the segments: open branches start at an end (a point on the bounds), then closed loops.
  std::map<Edge, bool> used;
  auto walk = [&](const Edge& start) {
    std::vector<Point> branch;
    Edge prev = start, cur = start;
    branch.push_back(points.at(cur));
    used[cur] = true;
    while (true) {
      bool moved = false;
      for (const auto& next : links[cur])
        if (!used[next]) {
          prev = cur;
          cur = next;
          used[cur] = true;
          branch.push_back(points.at(cur));
          moved = true;
          break;
        }
      if (!moved) break;
    }
    (void)prev;
    curve.branches.push_back(std::move(branch));
  };
  for (const auto& [edge, neighbours] : links)
    if (neighbours.size() == 1 && !used[edge]) walk(edge);
  for (const auto& [edge, neighbours] : links)
    if (!used[edge]) walk(edge);
  return curve;
}

}  // namespace repose::doe
