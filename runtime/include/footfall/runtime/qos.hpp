// Quality of service per topic, with ROS 2's names and meanings. The in-process transport
// honours history depth (per-subscription queues) and durability (late joiners get the
// last sample); Fast DDS honours all of it across processes.
#pragma once

#include <cstdint>
#include <string>

namespace footfall::runtime {

enum class Reliability { kReliable, kBestEffort };
enum class Durability { kVolatile, kTransientLocal };

struct QosProfile {
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  int depth = 10;                  ///< keep-last history depth, >= 1
  double deadline_s = 0.0;         ///< expected max period between samples; 0 = none
  double liveliness_lease_s = 0.0; ///< automatic liveliness lease; 0 = infinite
  /// false: the topic never leaves the process (no DDS entities at all), for the control
  /// loop's 500 Hz topics when nothing outside needs them.
  bool cross_process = true;

  static QosProfile Reliable(int depth = 10) { return QosProfile{}.WithDepth(depth); }
  static QosProfile BestEffort(int depth = 1) {
    QosProfile q;
    q.reliability = Reliability::kBestEffort;
    q.depth = depth;
    return q;
  }
  /// The latest value is kept for late joiners (ROS 2's "latched").
  static QosProfile Latched() {
    QosProfile q;
    q.durability = Durability::kTransientLocal;
    q.depth = 1;
    return q;
  }
  QosProfile WithDepth(int d) const { QosProfile q = *this; q.depth = d; return q; }
  QosProfile IntraProcessOnly() const { QosProfile q = *this; q.cross_process = false; return q; }

  /// "" when valid, otherwise what is wrong.
  std::string Validate() const;
  std::string ToString() const;
};

}  // namespace footfall::runtime
