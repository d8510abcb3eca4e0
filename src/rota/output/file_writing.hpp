#pragma once
// Writing one output file so that it is either whole or absent, and a failure says why.
#include <filesystem>
#include <string>

namespace rota::output {

// Writes `content` to a temporary file beside `path`, flushes it to the disk and renames it:
// readers never see half a file. Every write is checked; a failure throws std::runtime_error
// "cannot write PATH: REASON" (the system's reason: no space left, a read-only file system, ...)
// and leaves no temporary file behind.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

}  // namespace rota::output
