#include "footfall/mapping/octree_builder.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <istream>
#include <ostream>
#include <sstream>
#include <streambuf>

namespace footfall::mapping {
namespace {

// An ostream target that appends to a byte vector, so serialising reuses its capacity
// instead of building a std::string per frame.
class ByteVectorBuf : public std::streambuf {
 public:
  explicit ByteVectorBuf(std::vector<std::int8_t>* v) : v_(v) {}

 protected:
  int_type overflow(int_type c) override {
    if (c != traits_type::eof()) v_->push_back(static_cast<std::int8_t>(c));
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    const auto* b = reinterpret_cast<const std::int8_t*>(s);
    v_->insert(v_->end(), b, b + n);
    return n;
  }

 private:
  std::vector<std::int8_t>* v_;
};

// Reads from a byte vector without copying it.
class ByteViewBuf : public std::streambuf {
 public:
  ByteViewBuf(const std::vector<std::int8_t>& v) {
    char* b = const_cast<char*>(reinterpret_cast<const char*>(v.data()));
    setg(b, b, b + v.size());
  }
};

}  // namespace

OctreeBuilder::OctreeBuilder() : tree_(std::make_unique<octomap::OcTree>(0.01)) {}
OctreeBuilder::~OctreeBuilder() = default;

void OctreeBuilder::Build(const PointSet& points, double resolution_m) {
  tree_->clear();
  if (tree_->getResolution() != resolution_m) tree_->setResolution(resolution_m);
  octomap::OcTreeKey key;
  for (std::size_t i = 0; i < points.size; ++i) {
    if (!tree_->coordToKeyChecked(points.x[i], points.y[i], points.z[i], key)) continue;
    tree_->updateNode(key, true, /*lazy_eval=*/true);
  }
  tree_->updateInnerOccupancy();
}

void OctreeBuilder::Serialize(std::vector<std::int8_t>* out) const {
  out->clear();
  ByteVectorBuf buf(out);
  std::ostream os(&buf);
  tree_->writeBinaryData(os);
}

namespace {

// Spreads the 16 bits of v to every third bit (bit b -> bit 3 b).
std::uint64_t Spread3(std::uint64_t v) {
  v &= 0xFFFF;
  v = (v | (v << 32)) & 0x1F00000000FFFFull;
  v = (v | (v << 16)) & 0x1F0000FF0000FFull;
  v = (v | (v << 8)) & 0x100F00F00F00F00Full;
  v = (v | (v << 4)) & 0x10C30C30C30C30C3ull;
  v = (v | (v << 2)) & 0x1249249249249249ull;
  return v;
}

constexpr int kTreeDepth = 16;  // octomap::OcTree's fixed depth

}  // namespace

void OctreeBuilder::Encode(const PointSet& points, double resolution_m,
                           std::vector<std::int8_t>* out) {
  out->clear();
  if (tree_->getResolution() != resolution_m) tree_->setResolution(resolution_m);
  codes_.resize(points.size);
  std::size_t n = 0;
  octomap::OcTreeKey key;
  for (std::size_t i = 0; i < points.size; ++i) {
    if (!tree_->coordToKeyChecked(points.x[i], points.y[i], points.z[i], key)) continue;
    codes_[n++] = Spread3(key.k[0]) | (Spread3(key.k[1]) << 1) | (Spread3(key.k[2]) << 2);
  }
  codes_.resize(n);
  // LSD radix sort on the 48 bits, 8 at a time, then drop duplicate leaves.
  scratch_.resize(n);
  for (int pass = 0; pass < 6; ++pass) {
    const int shift = 8 * pass;
    std::size_t count[257] = {0};
    for (std::size_t i = 0; i < n; ++i) ++count[((codes_[i] >> shift) & 0xFF) + 1];
    for (int b = 0; b < 256; ++b) count[b + 1] += count[b];
    for (std::size_t i = 0; i < n; ++i) scratch_[count[(codes_[i] >> shift) & 0xFF]++] = codes_[i];
    codes_.swap(scratch_);
  }
  codes_.erase(std::unique(codes_.begin(), codes_.end()), codes_.end());
  if (codes_.empty()) return;  // an empty tree writes nothing
  EncodeNode(0, codes_.size(), 0, out);
}

void OctreeBuilder::EncodeNode(std::size_t begin, std::size_t end, int level,
                               std::vector<std::int8_t>* out) const {
  // The node at `level` (root 0) holds codes [begin, end); its children are told apart by
  // the 3 bits at 3 (15 - level).
  const int shift = 3 * (kTreeDepth - 1 - level);
  const bool leaves = level == kTreeDepth - 1;
  std::size_t child_begin[9];
  int np = 0;
  std::uint8_t lo = 0, hi = 0;
  for (std::size_t i = begin; i < end;) {
    const int c = static_cast<int>((codes_[i] >> shift) & 7);
    std::size_t j = i + 1;
    while (j < end && static_cast<int>((codes_[j] >> shift) & 7) == c) ++j;
    // Bits 2 (c % 4) and 2 (c % 4) + 1 of byte c / 4: 11 = inner node, 01 = occupied leaf.
    const std::uint8_t bits = leaves ? 0x2 : 0x3;
    (c < 4 ? lo : hi) |= static_cast<std::uint8_t>(bits << (2 * (c % 4)));
    child_begin[np++] = i;
    i = j;
  }
  child_begin[np] = end;
  out->push_back(static_cast<std::int8_t>(lo));
  out->push_back(static_cast<std::int8_t>(hi));
  if (leaves) return;
  for (int k = 0; k < np; ++k) EncodeNode(child_begin[k], child_begin[k + 1], level + 1, out);
}

bool OctreeBuilder::WriteFile(const std::string& path) const {
  return tree_->writeBinaryConst(path);
}

std::unique_ptr<octomap::OcTree> OctreeBuilder::Deserialize(const std::vector<std::int8_t>& data,
                                                            double resolution_m) {
  auto tree = std::make_unique<octomap::OcTree>(resolution_m);
  if (data.empty()) return tree;  // an empty tree writes no bytes (octomap_msgs does the same)
  ByteViewBuf buf(data);
  std::istream is(&buf);
  tree->readBinaryData(is);
  return tree;
}

}  // namespace footfall::mapping
