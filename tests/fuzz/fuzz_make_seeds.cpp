// Writes the binary seeds of the two CDR fuzz targets: well-formed samples, serialized by
// the generated type support, each behind the selector byte its target reads first.
//   fuzz_make_seeds tests/fuzz/corpus
// writes corpus/cdr_decoder/<type> (selector = the type's index in IdlSchema::Names()) and
// corpus/message_validators/<n>_<topic> (selector = the topic's case in
// fuzz_message_validators.cpp). The committed seeds were made with it; run it again when a
// type or the topic table changes.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "footfall/runtime/idl_schema.hpp"
#include "footfall/runtime/message_traits.hpp"

namespace fr = footfall::runtime;
namespace fs = std::filesystem;

namespace {

template <class T>
std::vector<std::uint8_t> Serialize(T msg) {
  typename fr::MessageTraits<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&msg)());
  if (!type.serialize(&msg, &payload)) throw std::runtime_error("cannot serialize a seed");
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

void Write(const fs::path& file, std::uint8_t selector, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(file, std::ios::binary);
  out.put(static_cast<char>(selector));
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

geometry_msgs::msg::Pose Pose(double x, double y, double z) {
  geometry_msgs::msg::Pose p;
  p.position().x(x);
  p.position().y(y);
  p.position().z(z);
  p.orientation().w(1.0);
  return p;
}

void Stamp(std_msgs::msg::Header* h, double t, const std::string& frame) {
  h->stamp().sec(static_cast<std::int32_t>(t));
  h->stamp().nanosec(static_cast<std::uint32_t>((t - std::floor(t)) * 1e9));
  h->frame_id(frame);
}

footfall::msg::Footstep Step(std::uint8_t side, double x, double y) {
  footfall::msg::Footstep s;
  s.side(side);
  s.pose(Pose(x, y, 0.0));
  s.single_support_s(0.5);
  s.double_support_s(0.2);
  s.swing_height(0.05);
  s.region_id(0);
  return s;
}

footfall::msg::FootstepPlan Plan() {
  footfall::msg::FootstepPlan p;
  Stamp(&p.header(), 1.0, "stance_foot");
  p.request_seq(1);
  p.stance(Step(0, 0, 0));
  for (int i = 0; i < 4; ++i) p.steps().push_back(Step(static_cast<std::uint8_t>((i + 1) % 2), 0.15 * (i + 1), i % 2 ? 0.2 : -0.2));
  return p;
}

footfall::msg::RobotState State() {
  footfall::msg::RobotState s;
  Stamp(&s.header(), 1.002, "pelvis");
  s.tick(1);
  s.imu_orientation().w(1.0);
  s.imu_linear_acceleration().z(9.81);
  return s;
}

footfall::msg::TerrainMap Map() {
  footfall::msg::TerrainMap m;
  Stamp(&m.header(), 1.0, "base_level");
  m.frame_seq(1);
  m.base_pose(Pose(0, 0, 0.8));
  footfall::msg::PlanarRegion r;
  r.id(0);
  r.plane({0.0, 0.0, 1.0, 0.0});
  for (auto [x, y] : {std::pair{-0.5, -0.5}, {1.0, -0.5}, {1.0, 0.5}, {-0.5, 0.5}}) {
    geometry_msgs::msg::Point q;
    q.x(x);
    q.y(y);
    r.boundary().push_back(q);
  }
  r.area(1.5);
  m.regions().push_back(r);
  auto& g = m.grid();
  g.origin_x(-0.5);
  g.origin_y(-0.5);
  g.resolution(0.1);
  g.width(15);
  g.height(10);
  g.region().assign(150, 0);
  g.surface_z().assign(150, 0.0f);
  g.edge_distance().assign(150, 0.2f);
  return m;
}

footfall::msg::FootstepRequest Request() {
  footfall::msg::FootstepRequest r;
  Stamp(&r.header(), 1.0, "base_level");
  r.seq(1);
  r.stance(Step(0, 0, 0.1));
  r.swing_target(Step(1, 0.15, -0.1));
  r.command().x(0.3);
  r.time_to_touchdown_s(0.3);
  r.max_steps(4);
  return r;
}

geometry_msgs::msg::PoseStamped PoseIn(const std::string& frame, double t) {
  geometry_msgs::msg::PoseStamped p;
  Stamp(&p.header(), t, frame);
  p.pose(Pose(0.3, 0.0, 0.8));
  return p;
}

sensor_msgs::msg::CameraInfo Info() {
  sensor_msgs::msg::CameraInfo i;
  Stamp(&i.header(), 1.0, "camera_depth_optical");
  i.width(16);
  i.height(12);
  i.distortion_model("plumb_bob");
  i.k({10.0, 0, 8.0, 0, 10.0, 6.0, 0, 0, 1});
  i.p({10.0, 0, 8.0, 0, 0, 10.0, 6.0, 0, 0, 0, 1, 0});
  return i;
}

sensor_msgs::msg::Image Depth() {
  sensor_msgs::msg::Image img;
  Stamp(&img.header(), 1.0, "camera_depth_optical");
  img.width(16);
  img.height(12);
  img.encoding("32FC1");
  img.step(16 * 4);
  img.data().resize(16 * 12 * 4);
  const float one = 1.0f;
  for (std::size_t i = 0; i < 16 * 12; ++i) std::memcpy(&img.data()[4 * i], &one, 4);
  return img;
}

sensor_msgs::msg::PointCloud2 Cloud() {
  sensor_msgs::msg::PointCloud2 c;
  Stamp(&c.header(), 1.0, "base_level");
  c.height(1);
  c.width(4);
  for (auto [name, offset] : {std::pair{"x", 0u}, {"y", 4u}, {"z", 8u}}) {
    sensor_msgs::msg::PointField f;
    f.name(name);
    f.offset(offset);
    f.datatype(7);  // FLOAT32
    f.count(1);
    c.fields().push_back(f);
  }
  c.point_step(12);
  c.row_step(48);
  c.data().assign(48, 0);
  c.is_dense(true);
  return c;
}

footfall::msg::WorldState World() {
  footfall::msg::WorldState w;
  Stamp(&w.header(), 1.0, "world");
  footfall::msg::dds_::TerrainBox_ b;
  b.name("floor");
  b.pose(Pose(0, 0, -0.05));
  b.size().x(4.0);
  b.size().y(2.0);
  b.size().z(0.1);
  w.boxes().push_back(b);
  w.pelvis(Pose(0, 0, 0.8));
  w.outcome("running");
  return w;
}

footfall::msg::WalkCommand Walk() {
  footfall::msg::WalkCommand c;
  Stamp(&c.header(), 1.0, "base_level");
  c.velocity().x(0.3);
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds CORPUS_DIR (tests/fuzz/corpus)\n");
    return 2;
  }
  const fs::path root = argv[1];
  // message_validators: the cases of fuzz_message_validators.cpp.
  const fs::path mv = root / "message_validators";
  fs::create_directories(mv);
  Write(mv / "00_plan", 0, Serialize(Plan()));
  Write(mv / "01_robot_state", 1, Serialize(State()));
  Write(mv / "02_goal_pose", 2, Serialize(PoseIn("start", 1.0)));
  Write(mv / "03_walk", 3, Serialize(Walk()));
  Write(mv / "04_map", 4, Serialize(Map()));
  Write(mv / "05_request", 5, Serialize(Request()));
  Write(mv / "06_vio_pose", 6, Serialize(PoseIn("vio_odom", 1.0)));
  Write(mv / "07_camera_pose", 7, Serialize(PoseIn("vio_odom", 1.0)));
  Write(mv / "08_camera_info", 8, Serialize(Info()));
  Write(mv / "09_depth_image", 9, Serialize(Depth()));
  Write(mv / "10_point_cloud", 10, Serialize(Cloud()));
  Write(mv / "11_world_state", 11, Serialize(World()));
  Write(mv / "12_map_geometry", 12, Serialize(Map()));
  // cdr_decoder: one sample of each type above, under its index in the schema's names.
  const fs::path cd = root / "cdr_decoder";
  fs::create_directories(cd);
  const std::vector<std::string> names = fr::IdlSchema::BuiltIn().Names();
  auto put = [&](const std::string& type, const std::vector<std::uint8_t>& bytes) {
    const auto it = std::find(names.begin(), names.end(), type);
    if (it == names.end()) throw std::runtime_error("no IDL type " + type);
    std::string file = type.substr(type.rfind("::") + 2);
    Write(cd / file, static_cast<std::uint8_t>(it - names.begin()), bytes);
  };
  put(fr::MessageTraits<footfall::msg::FootstepPlan>::kDdsTypeName, Serialize(Plan()));
  put(fr::MessageTraits<footfall::msg::RobotState>::kDdsTypeName, Serialize(State()));
  put(fr::MessageTraits<footfall::msg::TerrainMap>::kDdsTypeName, Serialize(Map()));
  put(fr::MessageTraits<footfall::msg::FootstepRequest>::kDdsTypeName, Serialize(Request()));
  put(fr::MessageTraits<sensor_msgs::msg::CameraInfo>::kDdsTypeName, Serialize(Info()));
  put(fr::MessageTraits<sensor_msgs::msg::Image>::kDdsTypeName, Serialize(Depth()));
  put(fr::MessageTraits<sensor_msgs::msg::PointCloud2>::kDdsTypeName, Serialize(Cloud()));
  put(fr::MessageTraits<footfall::msg::WorldState>::kDdsTypeName, Serialize(World()));
  put(fr::MessageTraits<footfall::msg::WalkCommand>::kDdsTypeName, Serialize(Walk()));
  std::printf("fuzz_make_seeds: wrote %s and %s\n", mv.c_str(), cd.c_str());
  return 0;
}
