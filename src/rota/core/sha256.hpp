#pragma once
// SHA-256 (FIPS 180-4), for the input hash recorded in every result document.
#include <string>

namespace rota {

// SHA-256 of `data` as 64 lower-case hex digits.
std::string sha256_hex(const std::string& data);

}  // namespace rota
