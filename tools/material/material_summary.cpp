#include "material_summary.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "material_physics.h"

namespace repose::cli {

namespace {

// Values with the CSV row each came from.
struct Sample {
  std::vector<double> values;
  std::vector<std::size_t> rows;
};

QuantityStats plain(const Sample& s) {
  QuantityStats q;
  q.summary = summarize(s.values);
  q.lillieforsP = std::numeric_limits<double>::quiet_NaN();
  return q;
}

// The subset of `s` without the entries at `drop` (ascending indices).
Sample without(const Sample& s, const std::vector<std::size_t>& drop) {
  Sample kept;
  std::size_t next = 0;
  for (std::size_t i = 0; i < s.values.size(); ++i) {
    if (next < drop.size() && drop[next] == i) {
      ++next;
      continue;
    }
    kept.values.push_back(s.values[i]);
    kept.rows.push_back(s.rows[i]);
  }
  return kept;
}

std::vector<std::size_t> rowsAt(const Sample& s, const std::vector<std::size_t>& idx) {
  std::vector<std::size_t> r;
  for (auto i : idx) r.push_back(s.rows[i]);
  return r;
}

// The paper's screening for a single quantity (§3.1: "box plots to test outliers and eliminate
// them"; §3.2–3.4 use "the same data processing method").
QuantityStats screened(const Sample& s) {
  const auto out = boxPlotOutliers(s.values);
  QuantityStats q = plain(without(s, out));
  q.removedRows = rowsAt(s, out);
  return q;
}

// Re-throws a physics error with the file and row it came from.
template <class F>
double at(const std::filesystem::path& file, std::size_t row, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(file.string() + ": row " + std::to_string(row) + ": " + e.what());
  }
}

void summarizeSizes(const MaterialTests& t, MaterialSummary& m) {
  Sample v, l, w, th;
  for (const auto& s : t.sizes) {
    v.values.push_back(at(t.sizeFile, s.row, [&] { return seedVolumeMm3(s.lengthMm, s.widthMm, s.thicknessMm); }));
    l.values.push_back(s.lengthMm);
    w.values.push_back(s.widthMm);
    th.values.push_back(s.thicknessMm);
    for (Sample* x : {&v, &l, &w, &th}) x->rows.push_back(s.row);
  }
  m.volumeMm3 = plain(v);
  m.volumeMm3->lillieforsP = lillieforsP(v.values);
  m.lengthMm = plain(l);
  m.widthMm = plain(w);
  m.thicknessMm = plain(th);
}

void summarizeDensity(const MaterialTests& t, MaterialSummary& m) {
  Sample d;
  for (const auto& s : t.immersions) {
    d.values.push_back(at(t.densityFile, s.row, [&] { return immersionDensityKgM3(s.massG, s.displacedVolumeCm3); }));
    d.rows.push_back(s.row);
  }
  m.densityKgM3 = screened(d);
}

void summarizeModuli(const MaterialTests& t, MaterialSummary& m) {
  Sample e, g;
  for (const auto& s : t.compressions) {
    const double E = at(t.compressionFile, s.row, [&] {
      const auto c = seedContactCurvature(s.lengthMm, s.widthMm, s.thicknessMm);
      return hertzYoungsModulusMpa(s.loadN, s.deformationMm, t.poissonRatio, c);
    });
    e.values.push_back(E);
    g.values.push_back(shearModulus(E, t.poissonRatio));
    e.rows.push_back(s.row);
    g.rows.push_back(s.row);
  }
  // G is E scaled by a constant, so the same seeds are outliers of both.
  const auto out = boxPlotOutliers(e.values);
  m.youngsModulusMpa = plain(without(e, out));
  m.shearModulusMpa = plain(without(g, out));
  m.youngsModulusMpa->removedRows = m.shearModulusMpa->removedRows = rowsAt(e, out);
}

void summarizeRestitution(const MaterialTests& t, MaterialSummary& m) {
  Sample seed, steel;
  for (const auto& s : t.drops) {
    Sample& x = s.contact == Contact::seed ? seed : steel;
    x.values.push_back(
        at(t.restitutionFile, s.row, [&] { return restitutionFromDrop(s.dropHeightMm, s.reboundHeightMm); }));
    x.rows.push_back(s.row);
  }
  if (!seed.values.empty()) m.restitutionSeedSeed = screened(seed);
  if (!steel.values.empty()) m.restitutionSeedSteel = screened(steel);
}

void summarizeFriction(const MaterialTests& t, MaterialSummary& m) {
  Sample seed, steel;
  for (const auto& s : t.inclines) {
    Sample& x = s.contact == Contact::seed ? seed : steel;
    x.values.push_back(at(t.frictionFile, s.row, [&] { return staticFrictionFromAngle(s.angleDeg); }));
    x.rows.push_back(s.row);
  }
  if (!seed.values.empty()) m.frictionSeedSeed = screened(seed);
  if (!steel.values.empty()) m.frictionSeedSteel = screened(steel);
}

void summarizeRepose(const MaterialTests& t, MaterialSummary& m) {
  Sample left, right, mean;
  std::vector<std::array<double, 2>> pairs;
  for (const auto& h : t.heaps) {
    if (!h.measured)
      throw std::runtime_error(t.reposeFile.string() + ": row " + std::to_string(h.row) +
                               ": photo angles must be measured before summarising");
    left.values.push_back(h.leftDeg);
    right.values.push_back(h.rightDeg);
    mean.values.push_back((h.leftDeg + h.rightDeg) / 2);
    pairs.push_back({h.leftDeg, h.rightDeg});
    for (Sample* x : {&left, &right, &mean}) x->rows.push_back(h.row);
  }
  // §4.1: "the Mahalanobis distance method was used to find and eliminate the multivariate
  // outliers" over the left and right angle of each heap.
  const auto out = mahalanobisOutliers(pairs);
  m.reposeLeftDeg = plain(without(left, out));
  m.reposeRightDeg = plain(without(right, out));
  m.reposeMeanDeg = plain(without(mean, out));
  m.reposeLeftDeg->removedRows = m.reposeRightDeg->removedRows = m.reposeMeanDeg->removedRows = rowsAt(left, out);
}

}  // namespace

MaterialSummary summarizeMaterial(const MaterialTests& t) {
  MaterialSummary m;
  m.name = t.name;
  m.poissonRatio = t.poissonRatio;
  if (t.sizes.empty())
    m.notMeasured.push_back("size.csv");
  else
    summarizeSizes(t, m);
  if (t.immersions.empty())
    m.notMeasured.push_back("density.csv");
  else
    summarizeDensity(t, m);
  if (t.compressions.empty())
    m.notMeasured.push_back("compression.csv");
  else
    summarizeModuli(t, m);
  if (t.drops.empty())
    m.notMeasured.push_back("restitution.csv");
  else
    summarizeRestitution(t, m);
  if (t.inclines.empty())
    m.notMeasured.push_back("friction.csv");
  else
    summarizeFriction(t, m);
  if (t.heaps.empty())
    m.notMeasured.push_back("repose.csv");
  else
    summarizeRepose(t, m);
  return m;
}

}  // namespace repose::cli
