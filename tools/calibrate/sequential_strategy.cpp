#include "sequential_strategy.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "calibration_band.h"
#include "calibration_json.h"
#include "repose/doe/design.h"
#include "repose/doe/gaussian_process.h"
#include "repose/doe/level_set.h"
#include "repose/doe/stats_distributions.h"

namespace repose::cli {

using nlohmann::json;

namespace {

// An earlier chosen point is kept while its expected squared error is within this factor of the
// best setting's (SequentialStrategy::choose).
constexpr double kStayWithin = 1.25;

std::string degrees(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v << "°";
  return s.str();
}

class SequentialStrategy {
 public:
  SequentialStrategy(const CalibrateConfig& c, StageRunner& runner, json& report, std::size_t jobs)
      : c_(c), s_(c.sequential), runner_(runner), report_(report), batch_(s_.batch > 0 ? s_.batch : jobs) {
    for (const auto i : s_.factors) box_.push_back(c_.factors[i].factor);
    candidates_ = doe::latinHypercube(s_.candidates, box_.size(), s_.seed + 1);
    target_.value = c_.target.mean;
    target_.tolerance = c_.verification.tolerancePct / 100 * c_.target.mean;
    target_.standardError = c_.target.n > 0 ? c_.target.sd / std::sqrt(static_cast<double>(c_.target.n)) : 0;
  }

  std::optional<std::vector<double>> run() {
    report_["sequential"] = {{"factors", boxJson()},
                             {"batch", batch_},
                             {"budget", s_.budget},
                             {"probability", s_.probability},
                             {"noise", s_.noiseFromReplicates ? "replicates" : "fit"},
                             {"tolerance_deg", target_.tolerance},
                             {"target_se_deg", target_.standardError},
                             {"stages", json::array()},
                             {"iterations", json::array()}};
    doe::Matrix initial = doe::latinHypercube(s_.initialRuns, box_.size(), s_.seed);
    for (unsigned r = 0; r < s_.replicates; ++r) initial.emplace_back(box_.size(), 0.0);
    if (!runBatch("initial", initial)) return std::nullopt;
    doe::LevelSetChoice choice;
    std::optional<doe::GaussianProcess> last;  // the fit that made the last choice
    for (int step = 1;; ++step) {
      const auto& gp = last.emplace(fit());
      choice = choose(gp);
      json& iteration = report_["sequential"]["iterations"].emplace_back(iterationJson(gp, choice));
      const std::size_t runs = x_.size();
      if (choice.probability >= s_.probability) {
        report_["sequential"]["stopped"] = "probability";
        break;
      }
      if (runsSoFar_ >= s_.budget) {
        report_["sequential"]["stopped"] = "budget";
        break;
      }
      const std::size_t size = std::min(batch_, s_.budget - runsSoFar_);
      // Runs at the chosen point narrow the uncertainty the stop rule judges faster than any
      // other; runs where they teach the most about the whole level set narrow the band. The
      // share of the latter is /sequential/explore, counted over the batches so far so that a
      // share of a batch of 1 or 2 is kept on average (docs/SEQUENTIAL.md).
      const auto exploredBy = [&](int steps) {
        return static_cast<std::size_t>(std::floor(s_.explore * static_cast<double>(steps * batch_) + 1e-9));
      };
      const std::size_t explore = std::min(size, exploredBy(step) - exploredBy(step - 1));
      doe::Matrix next(size - explore, choice.point);
      if (explore > 0) {
        // Given the batch's runs at the chosen point, whose values are not known yet (the mean
        // is believed there).
        doe::GaussianProcess believer = gp;
        for (const auto& row : next) believer = believer.withRun(row, choice.prediction.mean);
        for (const auto i : doe::levelSetBatch(believer, candidates_, target_, std::min(explore, candidates_.size())))
          next.push_back(candidates_[i]);
      }
      json nextJson = json::array();
      for (const auto& row : next) nextJson.push_back(actual(row));
      iteration["next"] = nextJson;
      if (!runBatch("sequential-" + std::to_string(step), next)) return std::nullopt;
      if (x_.size() == runs)
        throw std::runtime_error("sequential: every run of stage sequential-" + std::to_string(step) +
                                 " failed, so the search cannot go on (see the report's failed runs)");
    }
    return verification(std::move(*last), choice);
  }

 private:
  // Runs coded rows as one stage, each with the next fill seed; false under --plan.
  bool runBatch(const std::string& stage, const doe::Matrix& rows) {
    std::vector<json> points;
    std::vector<unsigned> seeds;
    for (const auto& row : rows) {
      seeds.push_back(c_.baseSeed + static_cast<unsigned>(runsSoFar_ + seeds.size()));
      points.push_back(pointConfig(c_, fullPoint(row), seeds.back()));
    }
    const auto y = runner_.runStage(stage, points);
    if (!y) return false;
    runsSoFar_ += rows.size();
    std::vector<DesignPoint> design;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (!(*y)[i]) continue;
      x_.push_back(rows[i]);
      y_.push_back((*y)[i]->response);
      design.push_back({actual(rows[i]), {(*y)[i]->response}, {seeds[i]}, {(*y)[i]->angles}});
    }
    report_["sequential"]["stages"].push_back({{"stage", stage}, {"design", designJson(box_, design, c_.response)}});
    return true;
  }

  // The setting nearest the target; but an earlier chosen point stays chosen while its expected
  // squared error is within a quarter of the best one's. Along a valley of equal angles many
  // points are about as good, and a choice that wanders along it spreads the runs made at the
  // chosen point over many places instead of pinning one down.
  doe::LevelSetChoice choose(const doe::GaussianProcess& gp) {
    doe::LevelSetChoice best = doe::settingNearestTarget(gp, candidates_, target_);
    for (const auto& earlier : chosenSoFar_) {
      const auto p = gp.predict(earlier);
      const double error = (p.mean - target_.value) * (p.mean - target_.value) + p.sdMean * p.sdMean;
      if (error <= kStayWithin * best.expectedSquaredError &&
          (best.point != earlier || error < best.expectedSquaredError))
        best = {earlier, p, error, doe::probabilityWithinTolerance(p, target_)};
    }
    if (std::find(chosenSoFar_.begin(), chosenSoFar_.end(), best.point) == chosenSoFar_.end())
      chosenSoFar_.push_back(best.point);
    return best;
  }

  doe::GaussianProcess fit() const {
    if (x_.size() < 2)
      throw std::runtime_error("sequential: only " + std::to_string(x_.size()) +
                               " run(s) finished, too few for the surrogate (see the report's failed runs)");
    doe::GpFitOptions options;
    options.seed = s_.seed;
    if (s_.noiseFromReplicates) {
      try {
        options.noiseVariance = doe::pooledReplicateVariance(x_, y_).variance;
      } catch (const std::invalid_argument&) {
        throw std::runtime_error(
            "sequential: fewer than 2 replicate fills of the centre finished, so the noise of a "
            "run cannot be estimated (see the report's failed runs), or set /sequential/noise "
            "to \"fit\"");
      }
    }
    try {
      return doe::GaussianProcess::fit(x_, y_, options);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("sequential: the surrogate cannot be fitted: ") + e.what());
    }
  }

  json iterationJson(const doe::GaussianProcess& gp, const doe::LevelSetChoice& choice) const {
    const auto& h = gp.hyperparameters();
    // The band's share of the box, the candidates standing in for its volume: how much of the
    // box the runs have not ruled out.
    std::size_t inBand = 0;
    double lowest = HUGE_VAL, highest = -HUGE_VAL;
    for (const auto& c : candidates_) {
      const auto p = gp.predict(c);
      inBand += doe::inBand(p, target_) ? 1 : 0;
      lowest = std::min(lowest, p.mean);
      highest = std::max(highest, p.mean);
    }
    if (inBand == 0)
      throw std::runtime_error("sequential: no setting in the factors' box is consistent with the target " +
                               degrees(target_.value) + " after " + std::to_string(x_.size()) +
                               " runs: the surrogate predicts " + degrees(lowest) + " to " + degrees(highest) +
                               " over the box; widen the factors' ranges (the runs so far are kept)");
    json noise = {{"variance", h.noiseVariance}};
    if (s_.noiseFromReplicates) noise["df"] = doe::pooledReplicateVariance(x_, y_).df;
    return {{"runs", x_.size()},
            {"signal_variance", h.signalVariance},
            {"length_scales_coded", h.lengthScales},
            {"noise", noise},
            {"mean_deg", gp.constantMean()},
            {"chosen", actual(choice.point)},
            {"predicted_deg", choice.prediction.mean},
            {"sd_deg", choice.prediction.sdMean},
            {"probability", choice.probability},
            {"expected_error_deg", std::sqrt(choice.expectedSquaredError)},
            {"band_fraction", static_cast<double>(inBand) / static_cast<double>(candidates_.size())},
            {"predicted_range_deg", {lowest, highest}}};
  }

  // The band on the plane of the two factors the surrogate finds most influential (shortest
  // length scales), the others held at the chosen point.
  json bandJson(const doe::GaussianProcess& gp, const std::vector<double>& chosen) const {
    std::vector<std::size_t> plane(box_.size());
    for (std::size_t i = 0; i < plane.size(); ++i) plane[i] = i;
    const auto& l = gp.hyperparameters().lengthScales;
    std::stable_sort(plane.begin(), plane.end(), [&](std::size_t a, std::size_t b) { return l[a] < l[b]; });
    plane.resize(std::min<std::size_t>(2, plane.size()));
    std::sort(plane.begin(), plane.end());
    const BandPredictor predict = [&](const std::vector<double>& point) {
      std::vector<double> coded;
      for (std::size_t i = 0; i < box_.size(); ++i) coded.push_back(doe::encode(box_[i], point[i]));
      const auto p = gp.predict(coded);
      return BandPrediction{p.mean, p.sdMean};
    };
    const BandRule rule{target_.value, target_.standardError, doe::normalQuantile(1 - (1 - target_.confidence) / 2),
                        target_.confidence};
    return cli::bandJson(box_, plane, actual(chosen), predict, rule);
  }

  // The verification of the paper's workflow at the chosen point; a round that misses, with
  // rounds left, adds its repeats to the surrogate's runs, which then chooses again.
  std::optional<std::vector<double>> verification(doe::GaussianProcess fitted, doe::LevelSetChoice choice) {
    const auto& v = c_.verification;
    std::vector<double> point = fullPoint(choice.point);
    std::optional<doe::GaussianProcess> gp = std::move(fitted);
    if (v.skip) {
      finish(*gp, choice);
      report_["verification"] = {{"skipped", true}};
      return point;
    }
    json rounds = json::array();
    for (int round = 0;; ++round) {
      const auto r = runner_.verificationRound(round, point, choice.prediction.mean, false, rounds);
      if (!r) return std::nullopt;
      if (round + 1 >= static_cast<int>(v.rounds) || r->statistics.meanRelativeErrorPct <= v.tolerancePct) break;
      for (const double value : r->values) {
        x_.push_back(choice.point);
        y_.push_back(value);
      }
      gp = fit();
      choice = choose(*gp);
      report_["sequential"]["iterations"].push_back(iterationJson(*gp, choice));
      report_["sequential"]["iterations"].back()["after_verification_round"] = round + 1;
      point = fullPoint(choice.point);
    }
    finish(*gp, choice);
    report_["verification"]["rounds"] = rounds;
    report_["verification"]["tolerance_pct"] = v.tolerancePct;
    return point;
  }

  void finish(const doe::GaussianProcess& gp, const doe::LevelSetChoice& choice) {
    report_["sequential"]["chosen"] = {{"point", actual(choice.point)},
                                       {"predicted_deg", choice.prediction.mean},
                                       {"sd_deg", choice.prediction.sdMean},
                                       {"probability", choice.probability}};
    report_["sequential"]["runs_before_verification"] = runsSoFar_;
    report_["sequential"]["band"] = bandJson(gp, choice.point);
    // The final surrogate, whole: its runs (coded) and hyperparameters give back every prediction
    // (docs/SEQUENTIAL.md), e.g. to ask whether another calibration's point lies in this band.
    const auto& h = gp.hyperparameters();
    report_["sequential"]["surrogate"] = {{"kernel", "matern52"},
                                          {"runs_coded", gp.runs()},
                                          {"values_deg", gp.values()},
                                          {"signal_variance", h.signalVariance},
                                          {"length_scales_coded", h.lengthScales},
                                          {"noise_variance", h.noiseVariance},
                                          {"constant_mean_deg", gp.constantMean()}};
  }

  json boxJson() const {
    json a = json::array();
    for (const auto& f : box_) a.push_back({{"name", f.name}, {"low", f.low}, {"high", f.high}});
    return a;
  }

  std::vector<double> actual(const std::vector<double>& coded) const {
    std::vector<double> v;
    for (std::size_t i = 0; i < box_.size(); ++i) v.push_back(doe::decode(box_[i], coded[i]));
    return v;
  }

  // Every factor's value for a coded row of the searched ones; the others at their centre.
  std::vector<double> fullPoint(const std::vector<double>& coded) const {
    auto values = c_.centres();
    for (std::size_t i = 0; i < s_.factors.size(); ++i) values[s_.factors[i]] = doe::decode(box_[i], coded[i]);
    return values;
  }

  const CalibrateConfig& c_;
  const SequentialSettings& s_;
  StageRunner& runner_;
  json& report_;
  const std::size_t batch_;
  std::vector<doe::Factor> box_;  // the searched factors
  doe::Matrix candidates_;        // coded
  doe::LevelSetTarget target_;
  doe::Matrix x_;  // the finished runs, coded
  std::vector<double> y_;
  std::size_t runsSoFar_ = 0;  // run, finished or not: the next run's seed is base_seed + this
  doe::Matrix chosenSoFar_;    // the points chosen by the fits so far, coded
};

}  // namespace

std::optional<std::vector<double>> runSequentialStrategy(const CalibrateConfig& config, StageRunner& runner,
                                                         json& report, std::size_t jobs) {
  return SequentialStrategy(config, runner, report, std::max<std::size_t>(jobs, 1)).run();
}

}  // namespace repose::cli
