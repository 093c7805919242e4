// The normal suite's side of a fuzz target: every file of its seed corpus and of its
// regressions (inputs that once crashed it, fixed since) goes through the target's
// LLVMFuzzerTestOneInput, in name order. A crash, a sanitizer report or an exception the
// target does not expect fails the case; the asan preset runs it instrumented.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::vector<std::filesystem::path> FilesIn(const std::string& dir) {
  std::vector<std::filesystem::path> files;
  if (!std::filesystem::is_directory(dir)) return files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

void RunAll(const std::string& dir) {
  for (const auto& f : FilesIn(dir)) {
    SCOPED_TRACE(f.string());
    std::ifstream in(f, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0);
  }
}

}  // namespace

TEST(FUZZ_SUITE, EverySeedRunsClean) {
  ASSERT_FALSE(FilesIn(FUZZ_CORPUS_DIR).empty()) << "no seed corpus in " << FUZZ_CORPUS_DIR;
  RunAll(FUZZ_CORPUS_DIR);
}

TEST(FUZZ_SUITE, EveryFixedCrashRunsClean) {
  if (FilesIn(FUZZ_REGRESSIONS_DIR).empty()) GTEST_SKIP() << "no crash found yet: " << FUZZ_REGRESSIONS_DIR << " is empty";
  RunAll(FUZZ_REGRESSIONS_DIR);
}
