#pragma once
// The rotor and blade as the structural model takes them: fully resolved values (no defaults left,
// sections already analysed). Lengths, masses and forces in the case file's consistent units.
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "rota/aero/airfoil.hpp"
#include "rota/beam/beam_section.hpp"

namespace rota::beam {

struct RotorInput {
  int blades = 4;
  double radius = 1.0;         // R: hub centre to the blade tip along the unrolled elastic axis (tip arc included)
  double rpm = 0.0;            // rotor speed; Omega = rpm * 2 pi / 60
  double precone_deg = 0.0;    // beta_p, positive up
  double root_offset = 0.0;    // e1: hub centre to the blade root (where the beam starts)
  double collective_deg = 0.0; // theta_0, positive nose up
  double omega() const;        // rad/s
};

struct Station {
  double r = 0.0;              // radial position (from the hub centre), along the blade axis
  BeamSection section;
  std::string label;           // e.g. the section name, for outputs
};

struct TipInput {
  double length = 0.0;         // 0: no swept tip
  double sweep_deg = 0.0;      // Lambda_s, positive aft (toward the trailing edge)
  double anhedral_deg = 0.0;   // Lambda_a, positive UP (the report's convention)
  int elements = 1;
};

struct HingeInput {
  double spring = 0.0;         // moment per radian
  double damper = 0.0;         // moment per radian per second
};

struct RootInput {
  std::optional<HingeInput> flap_hinge;  // none: clamped in flap
  std::optional<HingeInput> lag_hinge;   // none: clamped in lag
  bool hingeless() const { return !flap_hinge && !lag_hinge; }
};

// Choices the report leaves open (docs/theory-beam.md).
struct ModelOptions {
  bool exact_root_shear = true;      // clamp: section stays in its plane (v' = gamma); false: v' = gamma = 0
  bool restrained_root_warping = true;  // alpha = 0 at the root; false: warping free at the root
  bool continuous_tip_warping = true;   // alpha continuous at the sweep junction; false: independent
};

struct BladeInput {
  int elements = 10;                       // straight part
  std::vector<Eigen::Vector2d> pretwist;   // (r, pretwist in degrees), linear between points
  std::vector<Station> stations;           // sorted by r, at least one
  TipInput tip;
  RootInput root;
  ModelOptions options;
};

// External loads in the blade frame (i_b outboard, j_b toward the leading edge, k_b up).
struct LoadInput {
  Eigen::Vector3d tip_force = Eigen::Vector3d::Zero();
  Eigen::Vector3d tip_moment = Eigen::Vector3d::Zero();
  Eigen::Vector3d distributed_force = Eigen::Vector3d::Zero();  // per unit length, uniform
};

struct StructuralCase {
  RotorInput rotor;
  BladeInput blade;
  LoadInput loads;
  aero::AeroInput aero;  // disabled: no airloads (structural analyses)
};

}  // namespace rota::beam
