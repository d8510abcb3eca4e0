#pragma once
// JSON documents as text. Every document the program writes goes through json_text, so that text
// from the case file or the command line (a title, a material name, a file name) that is not valid
// UTF-8 is written with each invalid byte replaced by U+FFFD instead of stopping the output.
#include <nlohmann/json.hpp>

#include <string>

namespace rota::input {

// `doc` serialized with `indent` spaces per level (-1: on one line), invalid UTF-8 replaced.
std::string json_text(const nlohmann::ordered_json& doc, int indent = 2);
std::string json_text(const nlohmann::json& doc, int indent = 2);

}  // namespace rota::input
