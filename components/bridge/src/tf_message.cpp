#include "footfall/bridge/tf_message.hpp"

#include <cstring>

namespace footfall::bridge {
namespace {

// XCDR1 as ROS 2 writes it: primitives aligned to their size, counted from the byte after
// the 4-byte encapsulation header.
class CdrWriter {
 public:
  CdrWriter() { out_ = {0x00, 0x01, 0x00, 0x00}; }  // CDR_LE, no options
  void U32(std::uint32_t v) { Put(&v, 4); }
  void I32(std::int32_t v) { Put(&v, 4); }
  void F64(double v) { Put(&v, 8); }
  void Str(const std::string& s) {
    U32(static_cast<std::uint32_t>(s.size() + 1));  // the length counts the terminating NUL
    out_.insert(out_.end(), s.begin(), s.end());
    out_.push_back(0);
  }
  std::vector<std::uint8_t> Take() { return std::move(out_); }

 private:
  void Put(const void* v, std::size_t n) {
    while ((out_.size() - 4) % n) out_.push_back(0);
    const auto* b = static_cast<const std::uint8_t*>(v);  // x86-64 and aarch64 are little-endian
    out_.insert(out_.end(), b, b + n);
  }
  std::vector<std::uint8_t> out_;
};

std::string Section(const std::string& name, const std::string& body) {
  return "================================================================================\nIDL: " + name + "\n" + body;
}

}  // namespace

std::vector<std::uint8_t> TfMessageCdr(const std::vector<StampedTransform>& transforms) {
  CdrWriter w;
  w.U32(static_cast<std::uint32_t>(transforms.size()));
  for (const auto& t : transforms) {
    w.I32(t.sec);
    w.U32(t.nanosec);
    w.Str(t.parent);
    w.Str(t.child);
    for (double v : t.translation) w.F64(v);
    for (double v : t.rotation) w.F64(v);
  }
  return w.Take();
}

const char* TfMessageSchemaName() { return "tf2_msgs/msg/TFMessage"; }

const std::string& TfMessageRos2Idl() {
  static const std::string text =
      Section("tf2_msgs/msg/TFMessage",
              "#include \"geometry_msgs/msg/TransformStamped.idl\"\nmodule tf2_msgs {\n  module msg {\n    struct TFMessage {\n"
              "      sequence<geometry_msgs::msg::TransformStamped> transforms;\n    };\n  };\n};\n") +
      Section("geometry_msgs/msg/TransformStamped",
              "#include \"std_msgs/msg/Header.idl\"\n#include \"geometry_msgs/msg/Transform.idl\"\nmodule geometry_msgs {\n"
              "  module msg {\n    struct TransformStamped {\n      std_msgs::msg::Header header;\n"
              "      string child_frame_id;\n      geometry_msgs::msg::Transform transform;\n    };\n  };\n};\n") +
      Section("std_msgs/msg/Header",
              "#include \"builtin_interfaces/msg/Time.idl\"\nmodule std_msgs {\n  module msg {\n    struct Header {\n"
              "      builtin_interfaces::msg::Time stamp;\n      string frame_id;\n    };\n  };\n};\n") +
      Section("builtin_interfaces/msg/Time",
              "module builtin_interfaces {\n  module msg {\n    struct Time {\n      int32 sec;\n      uint32 nanosec;\n"
              "    };\n  };\n};\n") +
      Section("geometry_msgs/msg/Transform",
              "#include \"geometry_msgs/msg/Vector3.idl\"\n#include \"geometry_msgs/msg/Quaternion.idl\"\n"
              "module geometry_msgs {\n  module msg {\n    struct Transform {\n      geometry_msgs::msg::Vector3 translation;\n"
              "      geometry_msgs::msg::Quaternion rotation;\n    };\n  };\n};\n") +
      Section("geometry_msgs/msg/Vector3",
              "module geometry_msgs {\n  module msg {\n    struct Vector3 {\n      double x;\n      double y;\n      double z;\n"
              "    };\n  };\n};\n") +
      Section("geometry_msgs/msg/Quaternion",
              "module geometry_msgs {\n  module msg {\n    struct Quaternion {\n      double x;\n      double y;\n"
              "      double z;\n      double w;\n    };\n  };\n};\n");
  return text;
}

}  // namespace footfall::bridge
