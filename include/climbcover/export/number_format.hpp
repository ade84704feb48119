// Fixed-decimal numbers for the text outputs (path.csv, path.ply): the same
// value always gives the same characters, whatever the locale, and -0 is
// written as 0, so identical plans give byte-identical files.
#pragma once
#include <cstddef>
#include <string>

namespace climbcover::io {

// Appends `value` with exactly `decimals` digits after the point: the
// characters of std::to_chars(fixed, decimals), "-0.000" written "0.000".
void appendFixed(std::string& out, double value, int decimals);
// The same characters written at `dst`, which has room for kFixedMaxChars;
// returns their end. For writers that fill a line at a time.
constexpr std::size_t kFixedMaxChars = 64;
char* formatFixed(char* dst, double value, int decimals);
// The same through std::to_chars alone (the reference of the tests).
void appendFixedExact(std::string& out, double value, int decimals);
std::string fixed(double value, int decimals);

}  // namespace climbcover::io
