// A std::cout that remembers why a write failed.
#include "checked_stdout.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <streambuf>
#include <string>

namespace rota::app {
namespace {

class FdBuffer : public std::streambuf {
 public:
  FdBuffer() { setp(buffer_, buffer_ + sizeof buffer_); }
  int error() const { return error_; }

 protected:
  int overflow(int c) override {
    if (!drain()) return traits_type::eof();
    if (c != traits_type::eof()) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  // Writes the buffered bytes; false, with the reason kept, once a write has failed (what
  // follows is dropped: the output is incomplete either way).
  bool drain() {
    if (error_ != 0) return false;
    const char* p = pbase();
    while (p < pptr()) {
      const ssize_t n = ::write(STDOUT_FILENO, p, std::size_t(pptr() - p));
      if (n < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        return false;
      }
      p += n;
    }
    setp(buffer_, buffer_ + sizeof buffer_);
    return true;
  }

  char buffer_[1 << 16];
  int error_ = 0;
};

FdBuffer& stdout_buffer() {
  static FdBuffer* b = new FdBuffer;  // never destroyed: std::cout is flushed at exit, after statics go
  return *b;
}

bool g_reported = false;  // the failure is reported once, by the first check that finds it

}  // namespace

void install_checked_stdout() {
  std::cout.rdbuf(&stdout_buffer());
  if (::isatty(STDOUT_FILENO) == 1) std::cout << std::unitbuf;  // a terminal sees each line at once
}

void check_stdout() {
  std::cout.flush();
  if (g_reported) return;
  const int err = stdout_buffer().error();
  if (err == 0 && std::cout) return;
  g_reported = true;
  throw std::runtime_error(std::string("writing the standard output: ") +
                           (err != 0 ? std::strerror(err) : "the stream failed"));
}

}  // namespace rota::app
