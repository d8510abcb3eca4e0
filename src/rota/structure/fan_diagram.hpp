#pragma once
// Fan (Campbell) diagram: rotating frequencies against rotor speed, each mode followed across the
// speeds by eigenvector correlation (modal assurance criterion), not by sorting.
#include <functional>
#include <string>
#include <vector>

#include "rota/structure/free_vibration.hpp"

namespace rota::structure {

struct FanBranch {
  std::string label;                 // label at the first speed
  std::vector<double> frequency_hz;  // one per speed
  std::vector<double> mac;           // correlation with the previous speed (1 at the first)
  // the followed mode's own label at each speed (dominant field, numbered at that speed; "" where
  // none was matched). Where it differs from `label` the branch has changed character: at a
  // veering the frequencies do not cross and the two modes exchange their shapes.
  std::vector<std::string> mode_label;
  // the first speed index from which mode_label's field letter (F, L, T, A) differs from label's
  // for good, or -1
  int changed_from() const;
};

struct FanResult {
  std::vector<double> rpm;
  std::vector<FanBranch> branches;
};

// progress(done, total) is called after every speed.
FanResult fan_diagram(const beam::StructuralCase& c, const std::vector<double>& rpm, int modes,
                      const std::function<void(int, int)>& progress = {});

}  // namespace rota::structure
