#pragma once

#include <doctest/doctest.h>

#include "repose/dem/mass_properties.h"

// Two sets of mass properties equal to the bit, member by member (each reported apart).
inline void checkSameBits(const repose::dem::MassProperties& a, const repose::dem::MassProperties& b) {
  CHECK(a.volume == b.volume);
  CHECK(a.mass == b.mass);
  CHECK(a.centreOfMass == b.centreOfMass);
  CHECK(a.inertia == b.inertia);
  CHECK(a.principalMoments == b.principalMoments);
  CHECK(a.principalAxes == b.principalAxes);
}
