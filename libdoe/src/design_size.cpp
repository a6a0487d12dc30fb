#include "design_size.h"

#include <cstdio>

#include "repose/doe/design.h"

namespace repose::doe::detail {

namespace {

std::string count(double n) {
  char buf[40];
  std::snprintf(buf, sizeof buf, n < 1e18 ? "%.0f" : "%.3g", n);
  return buf;
}

}  // namespace

void requireDesignSize(double runs, double factors, const std::string& design) {
  if (runs > static_cast<double>(kMaxDesignRuns))
    throw DesignTooLarge(design + " has " + count(runs) + " runs; a design has at most " +
                         count(static_cast<double>(kMaxDesignRuns)));
  if (runs * factors > static_cast<double>(kMaxDesignValues))
    throw DesignTooLarge(design + " has " + count(runs) + " runs of " + count(factors) + " factors (" +
                         count(runs * factors) + " values); a design has at most " +
                         count(static_cast<double>(kMaxDesignValues)) + " values");
}

}  // namespace repose::doe::detail
