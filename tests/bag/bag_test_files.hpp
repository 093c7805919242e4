// Deterministic bag contents for the bag tests: messages whose bytes, times and channels
// all follow from their index, so a reader's output can be checked message by message.
#pragma once

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "footfall/bag/mcap_writer.hpp"

namespace footfall::test {

struct BagMessage {
  std::uint16_t channel;  // 1-based, as the writer numbers them
  std::uint32_t sequence;
  std::uint64_t log_time, publish_time;
  std::vector<std::uint8_t> data;
};

/// `n` messages over 3 channels; sizes 4..2000 bytes drawn from `seed`; the bytes start
/// with a CDR little-endian encapsulation header.
inline std::vector<BagMessage> MakeBagMessages(int n, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::vector<BagMessage> out;
  for (int i = 0; i < n; ++i) {
    BagMessage m;
    m.channel = static_cast<std::uint16_t>(1 + i % 3);
    m.sequence = static_cast<std::uint32_t>(i / 3);
    m.log_time = 1'000'000'000ull + static_cast<std::uint64_t>(i) * 2'000'000ull;
    m.publish_time = m.log_time - 1000;
    m.data.resize(4 + rng() % 2000);
    m.data[0] = 0;
    m.data[1] = 1;
    for (std::size_t k = 4; k < m.data.size(); ++k) m.data[k] = static_cast<std::uint8_t>((k * 31 + i) & 0xFF);
    out.push_back(std::move(m));
  }
  return out;
}

/// Writes `messages` to `path` on channels /a, /b, /c (schemas A and B).
inline void WriteBag(const std::string& path, const std::vector<BagMessage>& messages,
                     footfall::bag::McapWriterOptions options) {
  footfall::bag::McapWriter w(path, options);
  const auto a = w.AddSchema("test/msg/A", "ros2idl", "module test { module msg { struct A { uint8 x; }; }; };");
  const auto b = w.AddSchema("test/msg/B", "ros2idl", "module test { module msg { struct B { uint8 y; }; }; };");
  w.AddChannel(a, "/a", "cdr", {{"offered_qos_profiles", ""}});
  w.AddChannel(b, "/b", "cdr");
  w.AddChannel(a, "/c", "cdr");
  for (const auto& m : messages)
    w.Write(m.channel, m.sequence, m.log_time, m.publish_time, m.data.data(), m.data.size());
  w.Close();
}

inline std::string TempBagDir(const std::string& name) {
  const std::string dir = "/tmp/footfall_bag_test_" + name + "_" + std::to_string(getpid());
  std::string cmd = "rm -rf " + dir + " && mkdir -p " + dir;
  if (std::system(cmd.c_str()) != 0) return "/tmp";
  return dir;
}

inline std::vector<std::uint8_t> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline void WriteBytes(const std::string& path, const std::vector<std::uint8_t>& bytes, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(size));
}

}  // namespace footfall::test
