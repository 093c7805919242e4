// ReadMostly: readers never see a freed or half-built value while a writer replaces it,
// and replaced values are freed once no reader can hold them.
#include "footfall/runtime/read_mostly.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <numeric>
#include <thread>
#include <vector>

namespace fr = footfall::runtime;

namespace {

// A value that knows whether it is intact: n copies of n, checked by every reader.
struct Value {
  explicit Value(int n) : items(static_cast<std::size_t>(n), n), alive(0x5afe) {}
  ~Value() { alive = 0; }
  bool intact() const {
    if (alive != 0x5afe) return false;
    for (int v : items)
      if (v != static_cast<int>(items.size())) return false;
    return true;
  }
  std::vector<int> items;
  int alive;
};

}  // namespace

TEST(ReadMostly, ReadersSeeIntactValuesWhileAWriterReplacesThem) {
  fr::ReadMostly<Value> v(std::make_unique<const Value>(1));
  std::mutex writer;
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> reads{0}, broken{0};
  std::vector<std::thread> readers;
  for (int r = 0; r < 3; ++r)
    readers.emplace_back([&] {
      while (!stop.load()) {
        const auto g = v.Read();
        if (!g->intact()) broken.fetch_add(1);
        reads.fetch_add(1);
      }
    });
  // At least 3000 replacements, and on until the readers have read 30000 times among them.
  for (int i = 2; i < 3000 || reads.load() < 30000; ++i) {
    std::lock_guard<std::mutex> lock(writer);
    v.Replace(std::make_unique<const Value>(1 + i % 50));
  }
  stop.store(true);
  for (auto& t : readers) t.join();
  EXPECT_EQ(broken.load(), 0u);
  EXPECT_GT(reads.load(), 0u);
}

TEST(ReadMostly, AValueStillReadIsKeptAndFreedByALaterReplace) {
  fr::ReadMostly<Value> v(std::make_unique<const Value>(3));
  {
    const auto held = v.Read();            // a reader inside, as a callback in a fan-out
    v.Replace(std::make_unique<const Value>(4));  // from inside the read, as Remove() from a callback
    EXPECT_EQ(v.retired(), 1u) << "freed while a reader held it";
    EXPECT_TRUE(held->intact());
    EXPECT_EQ(held->items.size(), 3u);
    EXPECT_EQ(v.Read()->items.size(), 4u);
  }
  v.Replace(std::make_unique<const Value>(5));  // no reader now: both replaced values go
  EXPECT_EQ(v.retired(), 0u);
  EXPECT_EQ(v.writer_view().items.size(), 5u);
}
