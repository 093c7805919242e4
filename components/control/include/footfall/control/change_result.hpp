// Accept/refuse answer of a Step Data Buffer change, with a reason that needs no heap.
#pragma once

#include <cstdarg>
#include <cstdio>
#include <string>

namespace footfall::control {

/// Whether a plan or a step change was accepted; if not, why (field and value named).
/// The reason lives in a fixed buffer so refusing never allocates (the control thread may
/// call ModifyStep).
struct ChangeResult {
  bool accepted = true;
  char reason[200] = {0};

  static ChangeResult Accept() { return ChangeResult{}; }
#if defined(__GNUC__)
  __attribute__((format(printf, 1, 2)))
#endif
  static ChangeResult Refuse(const char* fmt, ...) {
    ChangeResult r;
    r.accepted = false;
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(r.reason, sizeof(r.reason), fmt, args);
    va_end(args);
    return r;
  }
  explicit operator bool() const { return accepted; }
  std::string Reason() const { return reason; }
};

}  // namespace footfall::control
