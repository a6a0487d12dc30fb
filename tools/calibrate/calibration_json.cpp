#include "calibration_json.h"

#include <cmath>
#include <optional>

#include "doe_json.h"
#include "view_files.h"

namespace repose::cli {

using nlohmann::json;

namespace {

json number(double v) {
  return jsonNumber(v);
}

json optionalNumber(const std::optional<double>& v) {
  return v ? jsonNumber(*v) : json();
}

}  // namespace

json designJson(const std::vector<doe::Factor>& factors, const std::vector<DesignPoint>& points,
                const std::string& response) {
  json names = json::array(), runs = json::array();
  for (const auto& f : factors) names.push_back(f.name);
  for (const auto& p : points) {
    json geometric = json::array(), image = json::array(), sd = json::array(), se = json::array();
    for (const auto& a : p.angles) {
      geometric.push_back(a.geometricDeg);
      image.push_back(optionalNumber(a.imageDeg));
      sd.push_back(optionalNumber(a.imageSdDeg));
      se.push_back(optionalNumber(a.imageSeDeg));
    }
    runs.push_back({{"x", p.x},
                    {"y", p.mean()},
                    {"values", p.values},
                    {"seeds", p.seeds},
                    {"geometric_deg", geometric},
                    {"image_deg", image},
                    {"image_sd_deg", sd},
                    {"image_se_deg", se}});
  }
  return {{"factors", names}, {"response", response}, {"runs", runs}};
}

RunAngles runAngles(const json& result) {
  RunAngles a;
  a.geometricDeg = result.at("geometric").at("mean_deg").get<double>();
  if (!result.contains("image") || !result["image"].contains("mean_deg")) return a;
  const json& image = result["image"];
  a.imageDeg = image["mean_deg"].get<double>();
  const json& sd = image.contains("sd_deg") ? image["sd_deg"] : image.value("spread_deg", json());
  if (sd.is_number()) a.imageSdDeg = sd.get<double>();
  const auto views = image.value("views", json::array()).size();
  if (image.contains("se_deg") && image["se_deg"].is_number())
    a.imageSeDeg = image["se_deg"].get<double>();
  else if (a.imageSdDeg && views > 1)
    a.imageSeDeg = *a.imageSdDeg / std::sqrt(static_cast<double>(views));
  return a;
}

json targetJson(const TargetSample& t) {
  return {{"mean_deg", t.mean}, {"sd_deg", t.sd}, {"n", t.n}, {"values_deg", t.values}};
}

json verificationJson(const Verification& v, const std::vector<double>& values, const std::vector<unsigned>& seeds,
                      const TargetSample& t, double alpha) {
  return {{"values_deg", values},
          {"seeds", seeds},
          {"mean_deg", v.mean},
          {"sd_deg", v.sd},
          {"target_deg", t.mean},
          {"target_sd_deg", t.sd},
          {"target_n", t.n},
          {"target_values_deg", t.values},
          {"relative_error_pct", v.relativeErrorPct},
          {"mean_relative_error_pct", v.meanRelativeErrorPct},
          {"F", number(v.F)},
          {"p_F", number(v.pFOneTailed)},
          {"p_F_two_sided", number(v.pFTwoSided)},
          {"t", number(v.t)},
          {"df", number(v.df)},
          {"p_t", number(v.pT)},
          {"alpha", alpha},
          {"variance_differs", v.varianceDiffers},
          {"mean_differs", v.meanDiffers}};
}

json heapRunJson(unsigned seed, const std::string& hash, const json& result, const std::filesystem::path& workdir) {
  const std::filesystem::path run = std::filesystem::path("runs") / hash;
  const auto angles = runAngles(result);
  json j = {{"seed", seed},
            {"run", run.string()},
            {"geometric_deg", angles.geometricDeg},
            {"image_deg", optionalNumber(angles.imageDeg)},
            {"image_sd_deg", optionalNumber(angles.imageSdDeg)},
            {"image_se_deg", optionalNumber(angles.imageSeDeg)},
            {"views", json::array()}};
  if (!result.contains("image")) return j;
  const json& image = result["image"];
  if (image.contains("error")) j["image_error"] = image["error"];
  for (const auto& v : image.value("views", json::array())) {
    json view = {{"azimuth_deg", v["azimuth_deg"]},
                 {"left_deg", v["left_deg"]},
                 {"right_deg", v["right_deg"]},
                 {"mean_deg", v["mean_deg"]}};
    // The heap test names every view's image by its azimuth (tools/heap/heap_run.cpp).
    const auto file = viewImagePath(run / "heap.png", v["azimuth_deg"].get<double>(), true);
    if (std::filesystem::exists(workdir / file)) view["file"] = file.string();
    j["views"].push_back(view);
  }
  return j;
}

}  // namespace repose::cli
