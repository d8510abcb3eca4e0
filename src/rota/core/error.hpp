#pragma once
// Errors that cross module boundaries, and the program's documented exit codes.
#include <stdexcept>
#include <string>

namespace rota {

// Exit codes of the `rota` program (documented in docs/user-guide.md).
enum class ExitCode : int {
  success = 0,
  other = 1,          // anything not covered below (I/O failure, internal error)
  bad_input = 2,      // the case file or the command line is wrong
  not_converged = 3,  // a solver did not converge
};

// Where in an input file something was written. Line and column are 1-based; 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;  // "FILE:LINE:COL" (or less, when unknown)
};

// Bad input: what() is "FILE:LINE:COL: message".
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& message);
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

// A solver that did not reach its tolerance. Never caught silently.
class ConvergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rota
