#pragma once

#include "render_camera.h"

namespace repose::image::detail {

/// Removes spheres that nearer ones hide entirely (orthographic cameras; perspective ones are left
/// as they are). Exact: a sphere is dropped only if every cell of a coarse screen grid that its
/// outline's bounding square touches is wholly covered by an earlier-drawn sphere whose centre is
/// nearer than this sphere's front point; both depth modes would then reject all its pixels.
/// Expects the spheres sorted front to back; keeps their order.
void cullHiddenSpheres(Camera& camera);

}  // namespace repose::image::detail
