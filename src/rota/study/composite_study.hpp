#pragma once
// Parametric free-vibration studies of a composite blade (the report's case list, cases H1 and H2): the
// rotating natural frequencies of the first modes against one parameter (a wall ply angle, the
// tip sweep or the tip anhedral). The caller gives the blade as a function of the parameter; each
// mode is followed across the parameter by eigenvector correlation (MAC), outward from a
// reference value where it is named, as the fan diagram follows modes across rotor speeds.
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "rota/beam/blade_input.hpp"
#include "rota/section/section_spec.hpp"
#include "rota/structure/free_vibration.hpp"

namespace rota::study {

// The blade at one value of the parameter. Every value must give the same mesh (the same number
// of dofs), so that mode shapes can be correlated. Called concurrently from several threads.
using CaseBuilder = std::function<beam::StructuralCase(double value)>;

struct StudyOptions {
  int modes = 6;            // branches reported: the lowest modes at the reference value
  double reference = 0.0;   // branches are named and followed from the value nearest to this
  bool gyroscopic = true;   // Coriolis coupling in the frequencies (solve_modes' default)
  int threads = 0;          // values solved at once; 0: the hardware concurrency
};

// The modes at one value of the parameter, ascending (a few more than StudyOptions::modes).
struct StudyPoint {
  double value = 0.0;
  std::vector<structure::Mode> modes;
};

// One mode followed across the parameter.
struct StudyBranch {
  std::string label;                // the label at the reference value ("1F", "1L", ...)
  std::vector<double> per_rev;      // frequency per rev at every value (NaN: lost)
  std::vector<double> hz;
  std::vector<std::string> labels;  // the label of the followed mode at every value
  std::vector<double> mac;          // correlation with the neighbouring value toward the reference
  double range() const;             // max - min of per_rev
};

struct ParametricStudy {
  std::string parameter;  // column name of the parameter, e.g. "lambda_h_deg"
  std::vector<double> values;
  int reference_index = 0;
  std::vector<StudyPoint> points;
  std::vector<StudyBranch> branches;  // in frequency order at the reference value
  const StudyBranch* branch(const std::string& label) const;  // by reference label, or nullptr
  double min_mac() const;  // the weakest correlation used to follow a branch
};

// Solves the blade at every value (static equilibrium, then free vibration) and follows the
// `modes` lowest modes of the reference value across the others. Throws what the builder or the
// solvers throw (the first failure).
ParametricStudy run_parametric_study(const std::string& parameter, const std::vector<double>& values,
                                     const CaseBuilder& build, const StudyOptions& options = {});

// CSV table: the parameter, then for every branch its frequency per rev (column = reference
// label) and the label of the followed mode at that value (column `<label>_mode`).
void write_study_csv(const ParametricStudy& study, std::ostream& out);

// ---- composite box blades ----

// Ply angles of a box set by wall family, in the study's layup convention: every ply of a wall
// family gets the same angle Lambda, with the fibres of the two opposite walls PARALLEL IN SPACE
// (the CAS configuration of docs/conventions.md 5 for each pair of walls):
//   horizontal walls (Lambda_h): top +Lambda_h, bottom -Lambda_h (ROTA angles, from x1 toward s);
//     the fibres of both point from x1 toward -x2 (aft, toward the trailing edge) for Lambda_h > 0.
//     Couples flap bending with torsion (K(torsion, bending_x2)).
//   vertical walls (Lambda_v): right (leading-edge side) +Lambda_v, left -Lambda_v, every web
//     +Lambda_v; the fibres of all point from x1 toward +x3 (up) for Lambda_v > 0.
//     Couples lag bending with torsion (K(torsion, bending_x3)).
// A family given as nullopt is left as it is. Isotropic plies (e.g. a non-structural mass ply)
// take the angle too, harmlessly.
section::BoxSpec with_wall_angles(const section::BoxSpec& box, std::optional<double> lambda_h,
                                  std::optional<double> lambda_v);

// The blade layout a study needs besides its section: rotor, straight-part elements and tip.
struct BladeLayout {
  beam::RotorInput rotor;  // radius: hub centre to the tip along the unrolled elastic axis
  int elements = 10;       // straight part
  beam::TipInput tip;
};

// The section solver followed by beam::from_section_result (safe on several threads at once).
beam::BeamSection analyse_section(const section::SectionSpec& spec, const section::MaterialTable& materials);

// A uniform hingeless blade of one section (stations at the root and at the tip), no pretwist.
beam::StructuralCase uniform_blade_case(const BladeLayout& layout, const beam::BeamSection& section,
                                        const std::string& label = "");

// The layout of a resolved structural case (input::structural_case reads and checks the case file).
BladeLayout blade_layout(const beam::StructuralCase& c);

}  // namespace rota::study
