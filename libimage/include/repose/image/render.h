#pragma once

#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include <opencv2/core/mat.hpp>

// Off-screen rendering of a simulated heap (OSMesa, no display) into a photo-like side view
// that the heap-profile pipeline measures exactly like a lab photo. docs/RENDER.md has the
// camera frame, the equations and the validation.
namespace repose::image {

/// One sphere of a simulated heap in the DEM frame: SI metres, +z up (gravity −z).
struct Sphere {
  double x = 0;  ///< centre x [m]
  double y = 0;  ///< centre y [m]
  double z = 0;  ///< centre z [m] (height above the base plate when the plate is at z = 0)
  double r = 0;  ///< radius [m], > 0
};

/// How the heap is projected onto the image.
enum class Projection {
  orthographic,  ///< parallel horizontal rays: every depth has the same scale (default)
  perspective,   ///< a pinhole camera at a finite distance, as a photo is taken
};

/// The camera and the look of a render. The view is horizontal; azimuth φ turns it about +z:
/// image right is u = (cos φ, sin φ, 0), image up is +z, the camera looks along
/// f = (−sin φ, cos φ, 0) (φ = 0: camera on the −y side looking along +y, image right = +x).
/// The base point of the heap axis (axis x, axis y, baseZM) appears at column width/2 and row
/// baseRowFraction · height (rows counted from the top): a point at (u, z) [mm] relative to it in
/// the vertical plane through the axis lands at column width/2 + s·u, row baseRow − s·z, with
/// s = pxPerMm, in both projections.
struct RenderOptions {
  int width = 2000;       ///< image width [px], > 0
  int height = 1500;      ///< image height [px], > 0
  double pxPerMm = 8;     ///< image scale [px/mm], > 0 (perspective: at the vertical plane through the axis)
  double azimuthDeg = 0;  ///< view azimuth about +z [deg]
  /// Heap axis (x, y) [m]; unset: the centre of the spheres' x-y bounding box.
  std::optional<cv::Point2d> axisM;
  double baseZM = 0;             ///< height of the base plate's top surface [m]
  double baseRowFraction = 0.8;  ///< image row of the base on the axis, as a fraction of height from the top, in [0, 1]

  Projection projection = Projection::orthographic;
  /// Perspective only: horizontal distance from the camera to the heap axis [mm], larger than
  /// the heap's radius. The focal length follows as f = pxPerMm · distance [px].
  double cameraDistanceMm = 1000;
  double cameraHeightMm = 0;  ///< perspective only: height of the camera above the base [mm]

  cv::Scalar backgroundBgr{235, 235, 235};  ///< background colour (blue, green, red), 0–255
  cv::Scalar seedBgr{40, 40, 40};           ///< sphere colour (blue, green, red), 0–255: dark seeds on light
  /// Fraction of the sphere colour modulated by Lambert shading from a light at the camera's upper
  /// left, in [0, 1]; 0 draws flat silhouettes.
  double shading = 0.25;

  bool drawPlate = true;               ///< draw the base plate as a band below baseZM (as in a photo)
  cv::Scalar plateBgr{140, 140, 140};  ///< plate colour (blue, green, red), 0–255
  double plateWidthMm = 0;             ///< plate width [mm] centred on the axis; 0: the whole image width
  /// Plate band height [mm], ≥ 0; 0: down to the image's bottom edge (a plate or table filling the
  /// lower part of the photo, as the pipeline's plate detection expects).
  double plateThicknessMm = 0;

  /// Anti-aliasing: the image is rendered at k × k times the pixels and box-averaged down
  /// (deterministic, unlike MSAA resolve), k in 1..4. The measured angles hardly depend on k
  /// (docs/RENDER.md); 2 keeps a 2000 × 1500 view fast.
  int supersampling = 2;
  /// Per-pixel depth of the ray-sphere hit (exact intersections between overlapping spheres)
  /// instead of one depth per sphere, its nearest point (spheres drawn front to back, hidden
  /// pixels skipped early: about twice as fast). The outline, and so every measured angle, is
  /// the same in both; only the shading near intersections of overlapping spheres differs.
  bool exactDepth = false;
  /// Skip spheres that nearer ones hide entirely, found on a coarse screen grid (orthographic
  /// only). The pixels are the same either way; most of a filled heap's spheres are skipped.
  bool cullHidden = true;
};

/// An off-screen rendering failure: OSMesa missing, no context, a shader or framebuffer error.
struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// An OSMesa OpenGL ≥ 3.3 core context with the sphere-impostor shaders, created once and reused
/// for many views (context creation and shader compilation cost more than a small render).
/// libOSMesa is opened at run time, so a machine without it gets a RenderError, not a failure to
/// start. A renderer is used by one thread at a time.
class HeapRenderer {
 public:
  /// Opens `osmesaLibrary` (default libOSMesa.so.8, then libOSMesa.so) and creates the context.
  /// Throws RenderError naming the library or the step that failed.
  explicit HeapRenderer(const std::string& osmesaLibrary = {});
  ~HeapRenderer();
  HeapRenderer(HeapRenderer&&) noexcept;
  HeapRenderer& operator=(HeapRenderer&&) noexcept;
  HeapRenderer(const HeapRenderer&) = delete;
  HeapRenderer& operator=(const HeapRenderer&) = delete;

  /// Renders the spheres into a width × height 8-bit BGR image (CV_8UC3). The same spheres and
  /// options give the same pixels on every call. Throws std::invalid_argument for bad options
  /// or spheres (naming the field and value) and RenderError for GL failures.
  cv::Mat render(std::span<const Sphere> spheres, const RenderOptions& options);

  /// The GL renderer and version strings, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6".
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One render with a renderer of its own (for a single view; reuse a HeapRenderer for several).
cv::Mat renderHeap(std::span<const Sphere> spheres, const RenderOptions& options);

}  // namespace repose::image
