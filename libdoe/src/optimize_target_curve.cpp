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

void checkTargetCurveInput(const ResponseModel& model, double target, const std::vector<Range>& bounds,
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
}

// The model on an n × n grid of the plane, less the target: node (i, j) at (X(i), Y(j)), the
// last node of an axis on its upper bound.
struct Grid {
  const Plane& pl;
  std::size_t n;
  double xHigh, yHigh;
  std::vector<double> fn;  // node (i, j) at i · n + j

  double X(std::size_t i) const { return i == n - 1 ? xHigh : pl.x0 + double(i) * pl.dx; }
  double Y(std::size_t j) const { return j == n - 1 ? yHigh : pl.y0 + double(j) * pl.dy; }
  double F(std::size_t i, std::size_t j) const { return fn[i * n + j]; }
  bool pos(std::size_t i, std::size_t j) const { return F(i, j) >= 0; }
};

// The curve's segments, found cell by cell (marching squares): the point where it crosses each
// grid edge, and per crossed edge the edges its segments join it to.
struct Contour {
  std::map<Edge, Point> points;
  std::map<Edge, std::vector<Edge>> links;
};

Contour traceContour(const Grid& g) {
  Contour c;
  auto edgePoint = [&](const Edge& e) {
    auto it = c.points.find(e);
    if (it != c.points.end()) return;
    const auto [dir, i, j] = e;
    const std::size_t i2 = dir == 0 ? i + 1 : i, j2 = dir == 0 ? j : j + 1;
    c.points.emplace(e, crossing(g.pl, g.X(i), g.Y(j), g.F(i, j), g.X(i2), g.Y(j2)));
  };
  auto link = [&](const Edge& a, const Edge& b) {
    edgePoint(a);
    edgePoint(b);
    c.links[a].push_back(b);
    c.links[b].push_back(a);
  };
  for (std::size_t i = 0; i + 1 < g.n; ++i)
    for (std::size_t j = 0; j + 1 < g.n; ++j) {
      // Corners c0 (i,j), c1 (i+1,j), c2 (i+1,j+1), c3 (i,j+1); edges bottom, right, top, left.
      const bool s[4] = {g.pos(i, j), g.pos(i + 1, j), g.pos(i + 1, j + 1), g.pos(i, j + 1)};
      const Edge e[4] = {{0, i, j}, {1, i + 1, j}, {0, i, j + 1}, {1, i, j}};
      std::vector<int> crossed;
      for (int m = 0; m < 4; ++m)
        if (s[m] != s[(m + 1) % 4]) crossed.push_back(m);
      if (crossed.size() == 2)
        link(e[crossed[0]], e[crossed[1]]);
      else if (crossed.size() == 4) {
        // Saddle cell: the centre's sign says which diagonal pair of corners is joined.
        const bool centre = g.pl.f(0.5 * (g.X(i) + g.X(i + 1)), 0.5 * (g.Y(j) + g.Y(j + 1))) >= 0;
        if (centre == s[0]) {
          link(e[0], e[1]);
          link(e[2], e[3]);
        } else {
          link(e[3], e[0]);
          link(e[1], e[2]);
        }
      }
    }
  return c;
}

// The segments chained into branches: open branches first, each from an end (a point on the
// bounds), then closed loops.
std::vector<std::vector<Point>> chainBranches(const Contour& c) {
  std::vector<std::vector<Point>> branches;
  std::map<Edge, bool> used;
  auto walk = [&](const Edge& start) {
    std::vector<Point> branch;
    Edge cur = start;
    branch.push_back(c.points.at(cur));
    used[cur] = true;
    while (true) {
      bool moved = false;
      for (const auto& next : c.links.at(cur))
        if (!used[next]) {
          cur = next;
          used[cur] = true;
          branch.push_back(c.points.at(cur));
          moved = true;
          break;
        }
      if (!moved) break;
    }
    branches.push_back(std::move(branch));
  };
  for (const auto& [edge, neighbours] : c.links)
    if (neighbours.size() == 1 && !used[edge]) walk(edge);
  for (const auto& [edge, neighbours] : c.links)
    if (!used[edge]) walk(edge);
  return branches;
}

}  // namespace

std::size_t TargetCurve::pointCount() const {
  std::size_t n = 0;
  for (const auto& b : branches) n += b.size();
  return n;
}

TargetCurve targetCurve(const ResponseModel& model, double target, const std::vector<Range>& bounds,
                        const TargetCurveOptions& o) {
  checkTargetCurveInput(model, target, bounds, o);
  const std::size_t k = model.factors.size();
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
  Grid grid{pl, n, bx.high, by.high, std::vector<double>(n * n)};
  TargetCurve curve;
  curve.lowest = std::numeric_limits<double>::infinity();
  curve.highest = -curve.lowest;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const double y = model.predict(pl.at(grid.X(i), grid.Y(j)));
      curve.lowest = std::min(curve.lowest, y);
      curve.highest = std::max(curve.highest, y);
      grid.fn[i * n + j] = y - target;
    }
  curve.branches = chainBranches(traceContour(grid));
  return curve;
}

}  // namespace repose::doe
