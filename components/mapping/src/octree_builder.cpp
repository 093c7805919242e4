#include "footfall/mapping/octree_builder.hpp"

#include <octomap/OcTree.h>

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
