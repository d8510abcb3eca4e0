#pragma once
// Changing one number of a case file, for parameter sweeps (`rota sweep --param PATH`).
//
// PATH is dot-separated and walks the YAML document from its top:
//   - a map key:     rotor.rpm, blade.tip.sweep_deg, sections.cus15.width (sections and materials
//                    are maps keyed by their name, so the name is simply the key);
//   - a list index, counted from 0:  blade.stations.0.r, sections.cus15.walls.all.0.angle (the
//                    first ply entry of the `all` walls; with `repeat: 6` it stands for six plies),
//                    sections.spar.webs.0.plies.1.thickness, blade.stations.1.stiffness.3.3;
//   - in a list of maps that have a `name` key, the name of an item instead of its index.
// The path must exist in the file as written: a key left out (its default applies) cannot be
// swept until it is written in the file.
#include <string>

namespace rota::io {

// The number at PATH of the case text. Throws InputError, located at the deepest node of the path
// that exists, when the path does not exist or does not lead to a number. Does not validate the case.
double parameter_value(const std::string& case_text, const std::string& file, const std::string& path);

// The case text with the number at PATH replaced by `value`. Only that number's characters change,
// so comments, layout and line numbers stay as they were. Throws InputError as parameter_value
// does, and when the edited case is invalid (io::parse_case validates it whole, e.g. a negative rpm).
std::string with_parameter(const std::string& case_text, const std::string& file, const std::string& path,
                           double value);

}  // namespace rota::io
