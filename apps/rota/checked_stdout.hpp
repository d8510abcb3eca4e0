#pragma once
// The standard output as the results' channel: every write to std::cout is checked, so that a
// full disk or a closed pipe ends the run with an error instead of a silent success.
namespace rota::app {

// Sends std::cout through a buffer that writes to file descriptor 1 and keeps the first error.
// Called once, before anything is printed.
void install_checked_stdout();

// Flushes std::cout; throws std::runtime_error "writing the standard output: REASON" when any
// write to it has failed.
void check_stdout();

}  // namespace rota::app
