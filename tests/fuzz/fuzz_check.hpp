// What every fuzz target does when its input's contract is broken: say which call, what
// escaped and how long the input was, then abort, so libFuzzer keeps the input as a crash
// and the corpus replay test (fuzz_corpus_test.cpp) fails on it.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace footfall::fuzz {

[[noreturn]] inline void UnexpectedException(const std::string& call, const std::string& input) {
  std::string what = "an exception not derived from std::exception";
  try {
    throw;
  } catch (const std::exception& e) {
    what = e.what();
  } catch (...) {
  }
  std::fprintf(stderr, "fuzz: %s let an unexpected exception escape: %s (input of %zu bytes)\n", call.c_str(),
               what.c_str(), input.size());
  std::abort();
}

}  // namespace footfall::fuzz
