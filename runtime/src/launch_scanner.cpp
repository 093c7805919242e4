#include "launch_scanner.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace footfall::runtime::launch_scanner {

namespace {

bool Digit(char c) { return c >= '0' && c <= '9'; }
bool Alpha(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }

// Digits from `i`; returns how many.
std::size_t Digits(const std::string& s, std::size_t i) {
  std::size_t n = 0;
  while (i + n < s.size() && Digit(s[i + n])) ++n;
  return n;
}

}  // namespace

bool IsName(const std::string& s) {
  if (s.empty() || !Alpha(s[0])) return false;
  for (char c : s)
    if (!Alpha(c) && !Digit(c)) return false;
  return true;
}

bool IsIntegerText(const std::string& s) {
  std::size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  return i < s.size() && Digits(s, i) == s.size() - i;
}

bool IsFloatText(const std::string& s) {
  std::size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  const std::string rest = s.substr(i);
  if (rest == ".inf" || rest == ".Inf" || rest == ".INF") return true;
  const std::size_t whole = Digits(s, i);
  i += whole;
  std::size_t frac = 0;
  if (i < s.size() && s[i] == '.') {
    frac = Digits(s, i + 1);
    i += 1 + frac;
  }
  if (whole == 0 && frac == 0) return false;  // "", ".", "-"
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
    const std::size_t exp = Digits(s, i);
    if (exp == 0) return false;
    i += exp;
  }
  return i == s.size();
}

NumberStatus ParseInteger(const std::string& s, std::int64_t* out) {
  if (!IsIntegerText(s)) return NumberStatus::kNotANumber;
  const char* begin = s.data() + (s[0] == '+' ? 1 : 0);
  const auto r = std::from_chars(begin, s.data() + s.size(), *out);
  if (r.ec == std::errc::result_out_of_range) return NumberStatus::kOutOfRange;
  return r.ec == std::errc() ? NumberStatus::kOk : NumberStatus::kNotANumber;
}

NumberStatus ParseDouble(const std::string& s, double* out) {
  if (!IsIntegerText(s) && !IsFloatText(s)) return NumberStatus::kNotANumber;
  const std::size_t sign = (s[0] == '-' || s[0] == '+') ? 1 : 0;
  if (s[sign] == '.' && (s[sign + 1] == 'i' || s[sign + 1] == 'I')) {
    *out = s[0] == '-' ? -HUGE_VAL : HUGE_VAL;
    return NumberStatus::kOk;
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return NumberStatus::kNotANumber;
  // ERANGE with an infinite result is overflow; with a tiny one it is underflow, whose
  // nearest double (0 or a subnormal) is a fine value.
  if (errno == ERANGE && std::isinf(v)) return NumberStatus::kOutOfRange;
  *out = v;
  return NumberStatus::kOk;
}

std::vector<Piece> ScanSubstitutions(const std::string& s) {
  std::vector<Piece> pieces;
  std::size_t literal_start = 0, i = 0;
  while (i < s.size()) {
    if (s[i] != '$' || i + 1 >= s.size() || s[i + 1] != '(') {
      ++i;
      continue;
    }
    const std::size_t close = s.find(')', i + 2);
    if (close == std::string::npos)
      throw std::invalid_argument(fmt::format("unclosed '$(' at offset {} (write $(var NAME))", i));
    const std::string body = s.substr(i + 2, close - i - 2);
    // body: "var" spaces NAME spaces
    std::size_t b = 0;
    while (b < body.size() && body[b] == ' ') ++b;
    std::size_t w = b;
    while (w < body.size() && body[w] != ' ') ++w;
    const std::string kind = body.substr(b, w - b);
    std::size_t n = w;
    while (n < body.size() && body[n] == ' ') ++n;
    std::size_t e = n;
    while (e < body.size() && body[e] != ' ') ++e;
    const std::string name = body.substr(n, e - n);
    std::size_t tail = e;
    while (tail < body.size() && body[tail] == ' ') ++tail;
    const std::string whole = s.substr(i, close - i + 1);
    if (kind != "var")
      throw std::invalid_argument(
          fmt::format("'{}' at offset {}: unsupported substitution (only $(var NAME))", whole, i));
    if (name.empty() || tail != body.size() || !IsName(name))
      throw std::invalid_argument(fmt::format(
          "'{}' at offset {}: malformed (write $(var NAME), NAME of letters, digits, _)", whole, i));
    if (i > literal_start) pieces.push_back({false, s.substr(literal_start, i - literal_start), literal_start});
    pieces.push_back({true, name, i});
    i = close + 1;
    literal_start = i;
  }
  if (literal_start < s.size() || pieces.empty())
    pieces.push_back({false, s.substr(literal_start), literal_start});
  return pieces;
}

}  // namespace footfall::runtime::launch_scanner
