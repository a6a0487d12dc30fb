#pragma once

// GLSL of the sphere impostors: one instanced quad per sphere covering its projected outline,
// and a fragment shader that intersects the pixel's ray with the sphere, discards misses and
// writes the true depth of the hit, so overlapping spheres occlude each other exactly.
// View space: x right, y up, z depth away from the camera [mm]. Pixel rows count from the top.
namespace repose::image::detail {

inline constexpr const char* kSphereVertexShader = R"(
layout(location = 0) in vec4 sphere;   // view-space centre [mm] and radius [mm]
uniform vec2 framebuffer;              // size [px]
uniform vec2 principal;                // principal point (column, row from top) [px]
uniform float scale;                   // orthographic: px per mm; perspective: focal length [px]
uniform int perspective;
uniform vec2 depthRange;             // nearest and farthest sphere surface [mm]
flat out vec4 vSphere;

// Extent of the sphere's image along one axis: the tangents from the eye to the circle that the
// sphere projects to in the (axis, depth) plane, as image-plane coordinates (axis / depth).
vec2 perspectiveExtent(float c, float depth, float r) {
  float d = length(vec2(c, depth));
  float centre = atan(c, depth);
  float halfAngle = asin(min(r / d, 1.0));
  return vec2(tan(centre - halfAngle), tan(centre + halfAngle));
}

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
  vec2 lo, hi;
  if (perspective == 0) {
    lo = sphere.xy - sphere.w;
    hi = sphere.xy + sphere.w;
  } else {
    vec2 ex = perspectiveExtent(sphere.x, sphere.z, sphere.w);
    vec2 ey = perspectiveExtent(sphere.y, sphere.z, sphere.w);
    lo = vec2(ex.x, ey.x);
    hi = vec2(ex.y, ey.y);
  }
  // Half a pixel of margin: rasterisation then surely reaches every pixel the sphere touches.
  vec2 p = mix(lo, hi, corner);
  vec2 pixel = vec2(principal.x + scale * p.x, principal.y - scale * p.y);
  pixel += (corner * 2.0 - 1.0) * vec2(0.5, -0.5);
  // Without EXACT_DEPTH the whole quad sits at the sphere's nearest point: the fragment shader
  // then writes no depth and hidden fragments fail the depth test before shading (spheres are
  // sent front to back). The outline is exact either way; only which of two intersecting
  // spheres owns the pixels near their intersection differs.
  float depth = (sphere.z - sphere.w - depthRange.x) / (depthRange.y - depthRange.x);
  gl_Position = vec4(pixel.x / framebuffer.x * 2.0 - 1.0, 1.0 - pixel.y / framebuffer.y * 2.0, depth * 2.0 - 1.0, 1.0);
  vSphere = sphere;
}
)";

inline constexpr const char* kSphereFragmentShader = R"(
flat in vec4 vSphere;
uniform vec2 framebuffer;
uniform vec2 principal;
uniform float scale;
uniform int perspective;
uniform vec2 depthRange;   // nearest and farthest sphere surface [mm]
uniform vec3 colour;       // sphere colour, RGB in [0, 1]
uniform float shading;     // fraction of the colour modulated by Lambert shading
uniform vec3 light;        // unit vector towards the light, view space
out vec4 fragment;

void main() {
  vec2 pixel = vec2(gl_FragCoord.x, framebuffer.y - gl_FragCoord.y);
  vec2 q = vec2(pixel.x - principal.x, principal.y - pixel.y) / scale;
  vec3 c = vSphere.xyz;
  float r = vSphere.w;
  vec3 hit;
  if (perspective == 0) {
    // Ray (q, t) along +z: hits where |q - c.xy|^2 <= r^2.
    vec2 d = q - c.xy;
    float h = r * r - dot(d, d);
    if (h < 0.0) discard;
    hit = vec3(q, c.z - sqrt(h));
  } else {
    // Ray t·(q, 1) from the eye. The closest approach t0 = (dir·c)/|dir|^2 and the squared miss
    // distance |c - t0·dir|^2 avoid the cancellation of the textbook b^2 - ac at large distances.
    vec3 dir = vec3(q, 1.0);
    float a = dot(dir, dir);
    float t0 = dot(dir, c) / a;
    vec3 m = c - t0 * dir;
    float h = r * r - dot(m, m);
    if (h < 0.0) discard;
    hit = (t0 - sqrt(h / a)) * dir;
  }
#ifdef EXACT_DEPTH
  gl_FragDepth = clamp((hit.z - depthRange.x) / (depthRange.y - depthRange.x), 0.0, 1.0);
#endif
  vec3 n = (hit - c) / r;
  float lambert = max(dot(n, light), 0.0);
  fragment = vec4(colour * (1.0 - shading + shading * lambert), 1.0);
}
)";

// The anti-aliasing resolve: each output pixel is the mean of its factor × factor block of the
// supersampled image (a box filter, done on the GL side so only the final image is read back).
inline constexpr const char* kResolveVertexShader = R"(
void main() {
  // One triangle covering the viewport.
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

inline constexpr const char* kResolveFragmentShader = R"(
uniform sampler2D supersampled;
uniform int factor;
out vec4 fragment;
void main() {
  ivec2 origin = ivec2(gl_FragCoord.xy) * factor;
  vec4 sum = vec4(0.0);
  for (int j = 0; j < factor; ++j)
    for (int i = 0; i < factor; ++i) sum += texelFetch(supersampled, origin + ivec2(i, j), 0);
  fragment = sum / float(factor * factor);
}
)";

}  // namespace repose::image::detail
