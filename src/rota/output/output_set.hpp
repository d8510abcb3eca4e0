#pragma once
// The files of one run (`-o DIR`) as a set: they are written into a fresh directory beside DIR,
// DIR.tmp-<pid>, which replaces DIR whole when the run has succeeded. A run that fails leaves DIR
// as it was and removes its new directory, so DIR never mixes the files of two runs.
#include <filesystem>
#include <string>

namespace rota::output {

class OutputSet {
 public:
  // Checks DIR before anything is computed: a directory that exists must be writable and empty
  // or an output directory of rota (it holds a result.json or a checkpoint.json), since it will
  // be replaced whole; a DIR that exists as a file, or cannot be created, is refused. Creates
  // DIR's parents and the new directory. Throws std::runtime_error naming the path and the reason.
  explicit OutputSet(const std::filesystem::path& dir);
  // Removes the new directory unless the set was committed (or kept, see keep_on_failure).
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Where the run writes its files: the new directory (absolute).
  const std::filesystem::path& path() const { return staging_; }
  // DIR, as given.
  const std::filesystem::path& target() const { return target_; }

  // Swaps the new directory in: DIR renamed aside, the new directory renamed to DIR, the old one
  // removed. Throws std::runtime_error when DIR cannot be replaced (DIR is then as it was).
  void commit();

  // A run whose new directory is worth more than nothing when it fails (the checkpoint of an
  // optimization): it is kept, and named in a warning that gives `why`, instead of removed (a
  // signal that ends the run leaves it too).
  void keep_on_failure(std::string why);

 private:
  std::filesystem::path target_, absolute_, staging_;
  bool committed_ = false;
  std::string keep_;
};

}  // namespace rota::output
