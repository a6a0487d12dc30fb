#pragma once

#include "repose/dem/types.h"

namespace repose::dem::contact {

enum class Normal { hertz };
enum class Damping { none, restitution };
/// mindlin: the spring turned into the new tangent plane at its length; mindlinProjected: its
/// normal part dropped, as LIGGGHTS' tangential_model history does (contact/mindlin.h).
enum class Tangential { none, mindlin, mindlinProjected };
enum class Rolling { none, typeA, typeC };

/// The contact law as parsed sub-model choices: the force loop branches on these enums (no
/// virtual call per contact; the branch is the same for every contact, so it predicts well).
struct Model {
  Normal normal = Normal::hertz;
  Damping damping = Damping::restitution;
  Tangential tangential = Tangential::mindlin;
  Rolling rolling = Rolling::typeA;
  double rollingDampingRatio = 0.3;
};

/// Parses the names; throws std::invalid_argument naming the field, the bad name and the valid ones.
Model parseModel(const ContactModelDef& def);

}  // namespace repose::dem::contact
