#include "app/exec/verbosity.hpp"

#include <iostream>
#include <ostream>
#include <streambuf>

namespace knot::app {

namespace {

Verbosity current = Verbosity::Normal;

class NullBuffer : public std::streambuf {
 protected:
  int overflow(int c) override { return c == traits_type::eof() ? 0 : c; }
  std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

std::ostream& nullStream() {
  static NullBuffer buffer;
  static std::ostream stream(&buffer);
  return stream;
}

}  // namespace

void setVerbosity(Verbosity v) { current = v; }
Verbosity verbosity() { return current; }

std::ostream& noteStream() { return current == Verbosity::Quiet ? nullStream() : std::cerr; }
std::ostream& verboseStream() { return current == Verbosity::Verbose ? std::cerr : nullStream(); }

}  // namespace knot::app
