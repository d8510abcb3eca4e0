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
//   - `*` for every item of a list (or value of a map): sections.spar.walls.top.*.angle is the
//     angle of every ply entry of the top wall.
// The path must exist in the file as written: a key left out (its default applies) cannot be
// swept until it is written in the file.
//
// A parameter is one path or several, comma-separated, each optionally prefixed by `-` (that
// number is set to minus the value): the numbers one design parameter ties together, e.g. the
// horizontal-wall ply angle of a box, top +L and bottom -L:
//   sections.spar.walls.top.*.angle,-sections.spar.walls.bottom.*.angle
// Its value is that of the first number it names (with its sign).
#include <string>

namespace rota::input {

// The value of the parameter PATH of the case text. Throws InputError, located at the deepest node of the path
// that exists, when the path does not exist or does not lead to a number. Does not validate the case.
double parameter_value(const std::string& case_text, const std::string& file, const std::string& path);

// The case text with the numbers of PATH set to `value` (or -value). Only their characters change,
// so comments, layout and line numbers stay as they were. Throws InputError as parameter_value
// does, and when the edited case is invalid (parse_case validates it whole, e.g. a negative rpm).
std::string with_parameter(const std::string& case_text, const std::string& file, const std::string& path,
                           double value);

}  // namespace rota::input
