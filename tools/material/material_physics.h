#pragma once

// The physics of the seed material tests (Wang et al. 2022, §2.1 and §3): one formula per
// function, inputs in the units a lab records (mm, N, g, degrees), results in the units the
// paper prints. Each function checks its inputs and throws std::invalid_argument naming the
// first one out of range.
namespace repose::cli {

/// Seed volume [mm³] from length L, width W and thickness T [mm], all > 0 and W·T ≤ L²
/// (the denominator must stay positive): V = π W T L² / (12 L − 6 √(W T)).
/// Wang et al. 2022, eq. 1 (after Gupta & Das 1997).
double seedVolumeMm3(double lengthMm, double widthMm, double thicknessMm);

/// Principal radii of curvature of a seed pressed between two plates in its thickness
/// direction, and the Hertz angle between them.
struct ContactCurvature {
  /// Smallest radius of curvature at the contact, R_Z [mm]: the arc over the width.
  double minRadiusMm = 0;
  /// Largest radius of curvature at the contact, R′_Z [mm]: the arc over the length.
  double maxRadiusMm = 0;
  /// cos θ = (R′_Z − R_Z) / (R′_Z + R_Z), in [0, 1): 0 for a sphere.
  double cosTheta = 0;
};

/// Wang et al. 2022, eq. 13: each radius is that of the circular arc of height T/2 over the
/// chord W (or L), R = ((T/2)² + (C/2)²) / T. The printed equation misplaces a bracket; this
/// is the arc radius it abbreviates. L ≥ W ≥ T > 0 [mm].
ContactCurvature seedContactCurvature(double lengthMm, double widthMm, double thicknessMm);

/// The Hertz solution for an elliptical contact with curvature angle cos θ
/// = (B − A)/(A + B) (Timoshenko & Goodier, Theory of Elasticity, §140).
struct HertzEllipse {
  /// Eccentricity e of the contact ellipse, in [0, 1).
  double eccentricity = 0;
  /// Axis ratio b/a = √(1 − e²), in (0, 1].
  double axisRatio = 1;
  /// Timoshenko's coefficients of the semi-axes, a = m·c, b = n·c with
  /// c = (3 F (k₁ + k₂) π / (4 (A + B)))^(1/3): m = (2 E(e) / (π (b/a)²))^(1/3), n = m·b/a.
  double m = 1;
  double n = 1;
  /// The ASAE S368.4 constant K_U of the approach (deformation) at one contact:
  /// K_U = K(e) (b/a)^(2/3) / E(e)^(1/3); (π/2)^(2/3) = 1.3513 for a sphere.
  double ku = 0;
};

/// Solves the Hertz relation B/A = (E(e)/(1 − e²) − K(e)) / (K(e) − E(e)) with
/// B/A = (1 + cos θ)/(1 − cos θ) for e, with GSL's complete elliptic integrals K and E.
/// cosTheta in [0, 0.9999].
HertzEllipse hertzEllipse(double cosTheta);

/// Apparent Young's modulus [MPa] of a convex body compressed between two parallel plates
/// with the same curvature at both contacts, ASAE S368.4 / Wang et al. 2022, eq. 12:
/// E = 0.338 F (1 − ν²) / d^(3/2) · [2 K_U (1/R_Z + 1/R′_Z)^(1/3)]^(3/2).
/// load F [N] > 0 (at the limit of cracking), deformation d [mm] > 0 (total, both plates),
/// Poisson ratio ν in (−1, 0.5), curvature as from seedContactCurvature.
double hertzYoungsModulusMpa(double loadN, double deformationMm, double poisson, const ContactCurvature& curvature);

/// Shear modulus from Young's modulus (same unit): G = E / (2 (1 + ν)). Wang et al. 2022, eq. 14.
double shearModulus(double youngsModulus, double poisson);

/// Coefficient of restitution of a drop test, e = √(h′/h), Wang et al. 2022, eq. 15.
/// drop height h [mm] > 0, rebound height h′ [mm] in [0, h].
double restitutionFromDrop(double dropHeightMm, double reboundHeightMm);

/// Static friction coefficient from the inclined-plane angle at which the sample starts to
/// slide, μ = tan θ; θ [deg] in [0, 90).
double staticFrictionFromAngle(double angleDeg);

/// Particle density [kg/m³] by immersion: mass [g] > 0 over displaced liquid volume [cm³] > 0.
double immersionDensityKgM3(double massG, double displacedVolumeCm3);

}  // namespace repose::cli
