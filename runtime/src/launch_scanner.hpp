// Hand-written scanners for the launch config's scalars: names, numbers and `$(var NAME)`
// substitutions. They replace std::regex, whose backtracking recursion overflowed the
// stack on long values; each is one pass over the text with no recursion.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace footfall::runtime::launch_scanner {

/// [A-Za-z_][A-Za-z0-9_]*
bool IsName(const std::string& s);
/// [-+]?[0-9]+
bool IsIntegerText(const std::string& s);
/// A YAML 1.2 core float: [-+]?(digits[.digits*]|.digits)([eE][-+]?digits)?, or [-+]?.inf
/// (any of .inf .Inf .INF).
bool IsFloatText(const std::string& s);

enum class NumberStatus { kOk, kNotANumber, kOutOfRange };
/// Integer text to int64; kOutOfRange beyond [-2^63, 2^63 - 1].
NumberStatus ParseInteger(const std::string& s, std::int64_t* out);
/// Integer or float text to double; kOutOfRange when the magnitude exceeds the largest
/// double (about 1.8e308; ".inf" is infinity on purpose, not out of range).
NumberStatus ParseDouble(const std::string& s, double* out);

/// A scalar cut at its `$(var NAME)` substitutions.
struct Piece {
  bool is_var = false;
  std::string text;    ///< literal text, or the argument name
  std::size_t offset;  ///< where the piece starts in the scalar
};
/// Pieces of `s` in order. Throws std::invalid_argument saying what is malformed (an
/// unclosed `$(`, an unknown substitution, a bad name) and at which offset.
std::vector<Piece> ScanSubstitutions(const std::string& s);

}  // namespace footfall::runtime::launch_scanner
