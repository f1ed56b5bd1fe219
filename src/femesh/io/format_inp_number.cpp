// Numbers of at most 20 characters for Abaqus / CalculiX; see format_inp_number.hpp.
#include "femesh/io/format_inp_number.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <system_error>

namespace femesh {
namespace {

// Rewrites the exponent of [first, last) compactly in place ("e+05" -> "e5",
// "e-05" -> "e-5"); returns the new end.
char* compact_exponent(char* first, char* last) {
  char* e = static_cast<char*>(std::memchr(first, 'e', static_cast<size_t>(last - first)));
  if (e == nullptr) return last;
  char* out = e + 1;
  const char* in = e + 1;
  if (in != last && *in == '+') {
    ++in;
  } else if (in != last && *in == '-') {
    *out++ = *in++;
  }
  while (in + 1 < last && *in == '0') ++in;  // keep at least one digit
  while (in != last) *out++ = *in++;
  return out;
}

// Formats x with `chars` (and precision) into buf; returns its compact length.
template <class... Format>
size_t formatted_length(double x, char (&buf)[64], Format... format) {
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof(buf), x, format...);
  return static_cast<size_t>(compact_exponent(buf, r.ptr) - buf);
}

// Whether [buf, buf + n) is short enough and reads back as a finite double:
// rounding up a number next to the largest double can overflow to infinity.
bool usable(const char* buf, size_t n) {
  if (n > kInpMaxNumberChars) return false;
  double back = 0;
  const std::from_chars_result r = std::from_chars(buf, buf + n, back);
  return r.ec == std::errc() && std::isfinite(back);
}

}  // namespace

char* format_inp_number(double x, char* out) {
  char buf[64];
  size_t n = formatted_length(x, buf);
  if (n > kInpMaxNumberChars) {
    for (int p = 17; p >= 1; --p) {
      n = formatted_length(x, buf, std::chars_format::general, p);
      if (usable(buf, n)) break;
      n = formatted_length(x, buf, std::chars_format::scientific, p - 1);
      if (usable(buf, n)) break;
    }
  }
  std::memcpy(out, buf, n);
  return out + n;
}

}  // namespace femesh
