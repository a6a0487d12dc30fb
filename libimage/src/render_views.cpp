#include "repose/image/render_views.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace repose::image {

MultiViewMeasurement measureViews(HeapRenderer& renderer, std::span<const Sphere> spheres, const RenderOptions& options,
                                  std::span<const double> azimuthsDeg, const MeasureOptions& measure,
                                  const ViewCallback& onView) {
  if (azimuthsDeg.empty()) throw std::invalid_argument("measure views: no azimuths given");
  MultiViewMeasurement out;
  RenderOptions view = options;
  for (const double azimuth : azimuthsDeg) {
    view.azimuthDeg = azimuth;
    const cv::Mat picture = renderer.render(spheres, view);
    HeapMeasurement m;
    try {
      m = measureHeap(picture, measure);
    } catch (const std::runtime_error& e) {
      std::ostringstream s;
      s << "view " << azimuth << "°: " << e.what();
      throw std::runtime_error(s.str());
    }
    if (onView) onView(azimuth, picture, m);
    out.views.push_back({azimuth, std::move(m)});
  }
  const double n = static_cast<double>(out.views.size());
  for (const auto& v : out.views) {
    out.meanDeg += v.measurement.meanDeg / n;
    out.leftMeanDeg += v.measurement.leftDeg / n;
    out.rightMeanDeg += v.measurement.rightDeg / n;
  }
  if (out.views.size() > 1) {
    double ss = 0;
    for (const auto& v : out.views) ss += (v.measurement.meanDeg - out.meanDeg) * (v.measurement.meanDeg - out.meanDeg);
    out.spreadDeg = std::sqrt(ss / (n - 1));
  }
  return out;
}

}  // namespace repose::image
