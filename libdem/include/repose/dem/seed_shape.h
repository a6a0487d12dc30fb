#pragma once

#include <Eigen/Core>

namespace repose::dem {

/// A parametric sunflower-seed solid: flat, tapered to a tip, highest along its centre line.
/// Frame: x along the length (blunt end at x = -L/2, tip at x = +L/2), y across the width,
/// z through the thickness; the bounding box is exactly L × W × T, centred on the origin.
///
/// With s = x/L + 1/2 in (0, 1) the local width and thickness are
///   w(s) = W · B(s; a_w, b_w),  t(s) = T · B(s; a_t, b_t),
///   B(s; a, b) = s^a (1 − s)^b / (s*^a (1 − s*)^b),  s* = a / (a + b)   (peak value 1 at s*),
/// and the cross-section at s is the superellipse |2y / w|^p + |2z / t|^p ≤ 1
/// (p = 1 a rhombus — the seed's four-sided section —, p = 2 an ellipse).
/// docs/SHAPE.md gives the derivation of the defaults and the volume against the paper's Eq. 1.
struct SeedShapeDef {
  double length = 22.34e-3;             ///< L [m], > 0 (SH361 mean).
  double width = 9.30e-3;               ///< W [m], > 0.
  double thickness = 4.64e-3;           ///< T [m], > 0.
  double sectionExponent = 1.05;        ///< p, superellipse exponent of the cross-section, > 0.
  double widthBluntExponent = 0.5;      ///< a_w: 0.5 gives a round blunt end, > 0.
  double widthTipExponent = 1.0;        ///< b_w: 1 gives a straight taper to the tip, > 0.
  double thicknessBluntExponent = 0.5;  ///< a_t, > 0.
  double thicknessTipExponent = 0.75;   ///< b_t, > 0.
};

/// Throws std::invalid_argument naming the first non-positive field.
void validate(const SeedShapeDef& def);

/// Local width w(s) [m] and thickness t(s) [m] at s = x/L + 1/2; zero outside (0, 1).
double seedWidthAt(const SeedShapeDef& def, double s);
double seedThicknessAt(const SeedShapeDef& def, double s);

/// Whether point p [m] (seed frame) lies inside the solid.
bool seedContains(const SeedShapeDef& def, const Eigen::Vector3d& p);

/// Volume of the solid [m³]: L ∫ κ_p w(s) t(s) ds with the superellipse area factor
/// κ_p = Γ(1 + 1/p)² / Γ(1 + 2/p), integrated numerically (relative error < 1e-6).
double seedVolume(const SeedShapeDef& def);

/// The paper's Eq. 1 (Wang et al. 2022, after Gupta & Das 1997): V = π W T L² / (12 L − 6 √(W T)) [m³].
double seedVolumeEq1(double length, double width, double thickness);

}  // namespace repose::dem
