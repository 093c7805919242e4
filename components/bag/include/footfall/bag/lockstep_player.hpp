// Plays a bag into a graph in lock step, in this process: the graph of a launch config
// (the mapper and the planner of launch_configs/replay.yaml) is built as `footfall
// scenario` builds one in lock step (simulated clock, a manual executor: every callback on
// this thread, FIFO), and the player stands in for the rest of the recorded run. It reads
// the bag in file order and, for each message:
// - /clock: runs the graph until idle (the recorded control period is over), then sets
//   the simulated clock to the recorded time (its timers fire as they did);
// - an input (a topic the graph subscribes to and none of its components published in
//   the recording): publishes it in the process, as its recorded publisher did;
// - an output (a topic a component of this graph published in the recording): runs the
//   graph's callbacks one at a time until the graph has published as many samples on it
//   as the recording had by then. So each output is made between the same two inputs as
//   in the recorded run, and every component sees its inputs in the recorded order.
// What the graph's components publish is recorded (optionally) and compared, per topic
// and in order, with the recorded outputs (replay_compare.hpp: byte for byte, but for the
// wall-clock durations).
//
// Exact for a lock-step recording (LockstepRecorder: publication order, simulated
// timestamps, each channel's publishing component). A bag recorded over DDS has neither:
// it plays with --topics naming the inputs, in file order, each followed by running the
// graph until idle, and nothing is compared.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "footfall/bag/mcap_writer.hpp"

namespace footfall::bag {

struct LockstepPlayOptions {
  std::string graph_path;                    ///< launch config with the components to feed
  std::map<std::string, std::string> args;   ///< its launch arguments (NAME:=VALUE)
  /// Topics to deliver; empty = every recorded topic the graph subscribes to that none of
  /// its components published in the recording.
  std::vector<std::string> topics;
  std::string output_path;                   ///< record what the graph publishes here ("" = do not)
  McapWriterOptions writer;                  ///< of output_path
};

struct LockstepOutputReport {
  std::string topic;
  std::string ros_type;
  std::uint64_t recorded = 0;   ///< samples on it in the bag
  std::uint64_t replayed = 0;   ///< samples the graph published on it
  std::uint64_t identical = 0;  ///< of the pairs (i-th recorded, i-th replayed), equal but for wall-clock fields
  std::string first_mismatch;   ///< the first unequal pair: which, and the byte where it differs
};

struct LockstepPlayResult {
  bool exact = false;                         ///< a lock-step recording, played with its order and outputs
  std::vector<std::string> inputs;            ///< topics delivered
  std::uint64_t delivered = 0;                ///< messages delivered
  std::uint64_t clock_steps = 0;              ///< /clock samples (control periods)
  std::uint64_t clock_resets = 0;             ///< /clock went back (a new trial in the same bag)
  std::vector<LockstepOutputReport> outputs;  ///< by topic
  std::vector<std::string> warnings;
  double wall_s = 0;
  double sim_s = 0;                           ///< simulated time played
};

/// Plays `path` into the graph of `options.graph_path`. Throws McapError for a corrupt
/// bag, runtime::LaunchConfigError for a bad graph, std::invalid_argument for a topic the
/// bag lacks, a type the graph disagrees with, or a DDS-recorded bag without --topics.
LockstepPlayResult PlayBagLockstep(const std::string& path, const LockstepPlayOptions& options,
                                   const std::atomic<bool>* stop = nullptr);

/// The result as `footfall bag play --lockstep` prints it: one line per output topic.
std::string FormatLockstepResult(const LockstepPlayResult& r);

}  // namespace footfall::bag
