#include "footfall/msg_conversion/point_cloud.hpp"

#include <fmt/format.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstring>

namespace footfall::msg_conversion {

void ToMsg(const pcl::PointCloud<pcl::PointXYZ>& cloud, sensor_msgs::msg::PointCloud2* msg) {
  constexpr std::uint32_t kStep = 12;
  const std::uint32_t width = cloud.width, height = cloud.height;
  const std::size_t n = cloud.size();
  // An unorganised cloud whose width was not kept up to date is sent as one row.
  const bool organised = static_cast<std::size_t>(width) * height == n;
  msg->height(organised ? height : 1);
  msg->width(organised ? width : static_cast<std::uint32_t>(n));
  msg->fields().clear();
  const char* names[3] = {"x", "y", "z"};
  for (std::uint32_t k = 0; k < 3; ++k) {
    sensor_msgs::msg::PointField f;
    f.name(names[k]);
    f.offset(4 * k);
    f.datatype(kFloat32);
    f.count(1);
    msg->fields().push_back(f);
  }
  msg->is_bigendian(false);
  msg->point_step(kStep);
  msg->row_step(kStep * msg->width());
  msg->is_dense(cloud.is_dense);
  msg->data().resize(kStep * n);
  std::uint8_t* out = msg->data().data();
  for (std::size_t i = 0; i < n; ++i) std::memcpy(out + kStep * i, cloud[i].data, kStep);
}

std::string FromMsg(const sensor_msgs::msg::PointCloud2& msg, pcl::PointCloud<pcl::PointXYZ>* cloud) {
  cloud->clear();
  if (msg.is_bigendian()) return "PointCloud2: big-endian data (little-endian expected)";
  const std::uint64_t step = msg.point_step(), width = msg.width(), height = msg.height();
  std::uint32_t offset[3];
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    const sensor_msgs::msg::PointField* field = nullptr;
    for (const auto& f : msg.fields())
      if (f.name() == names[k]) field = &f;
    if (!field) {
      std::string have;
      for (const auto& f : msg.fields()) have += (have.empty() ? "" : ", ") + f.name();
      return fmt::format("PointCloud2: no field '{}' (fields: {})", names[k], have.empty() ? "none" : have);
    }
    if (field->datatype() != kFloat32 || field->count() != 1)
      return fmt::format("PointCloud2: field '{}' has datatype {} count {} (FLOAT32 = 7, count 1 expected)", names[k],
                         static_cast<int>(field->datatype()), field->count());
    if (static_cast<std::uint64_t>(field->offset()) + 4 > step)
      return fmt::format("PointCloud2: field '{}' at offset {} does not fit in point_step {}", names[k], field->offset(), step);
    offset[k] = field->offset();
  }
  if (msg.row_step() < width * step)
    return fmt::format("PointCloud2: row_step {} < width {} x point_step {}", msg.row_step(), width, step);
  const std::uint64_t need = height * msg.row_step();
  if (msg.data().size() < need)
    return fmt::format("PointCloud2: {} bytes of data, height {} x row_step {} = {} expected (truncated)",
                       msg.data().size(), height, msg.row_step(), need);
  cloud->resize(static_cast<pcl::uindex_t>(width), static_cast<pcl::uindex_t>(height));  // organised when height > 1
  const std::uint8_t* data = msg.data().data();
  bool dense = true;
  for (std::uint64_t r = 0; r < height; ++r) {
    for (std::uint64_t c = 0; c < width; ++c) {
      const std::uint8_t* p = data + r * msg.row_step() + c * step;
      pcl::PointXYZ& q = (*cloud)[r * width + c];
      std::memcpy(&q.x, p + offset[0], 4);
      std::memcpy(&q.y, p + offset[1], 4);
      std::memcpy(&q.z, p + offset[2], 4);
      dense = dense && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
    }
  }
  cloud->is_dense = dense;
  return "";
}

}  // namespace footfall::msg_conversion
