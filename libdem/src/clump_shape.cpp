#include "repose/dem/clump_shape.h"

namespace repose::dem {

ClumpShape scaledClumpShape(const ClumpShape& shape, double factor) {
  ClumpShape out = shape;
  for (Eigen::Vector3d& c : out.centres) c *= factor;
  for (double& r : out.radii) r *= factor;
  return out;
}

}  // namespace repose::dem
