// Formatting a double for an Abaqus / CalculiX input file.
//
// CalculiX reads each number of a data line with the Fortran format f20.0 from
// the first 20 characters of its field, so a number must fit in 20 characters.
// format_inp_number(x, out) writes x into out[0, 20) and returns the end:
//   1. the shortest decimal that reads back as exactly x (std::to_chars), if it
//      fits in 20 characters: always so for 0.1 <= |x| < 1e16 and for every x
//      with at most 13 significant digits;
//   2. otherwise the most precise form that fits and reads back finite: for
//      p = 17, 16, ... the general (%g) and then the scientific form with p
//      significant digits, the first that fits.
// Exponents are written compactly ("1.5e-5", "2e17": no '+', no leading zero),
// which Fortran (f20.0), strtod, Python and Abaqus all read.
// Precision of case 2: relative error <= 0.5 * 10^(1-p); p >= 16 (relative
// error < 1e-15) for 0.01 <= |x| < 1e16, p >= 13 (relative error < 5e-13)
// always; the worst case is a negative x with a 3-digit exponent. A tighter
// bound for all doubles is impossible: "-1.234567890123457e-5" (16 digits)
// already has 21 characters.
// Precondition: x is finite (callers reject NaN and infinities).
// Cost: O(1), no allocation.
#pragma once

#include <cstddef>

namespace femesh {

inline constexpr std::size_t kInpMaxNumberChars = 20;

// out must have room for kInpMaxNumberChars characters; no terminating NUL.
char* format_inp_number(double x, char* out);

}  // namespace femesh
