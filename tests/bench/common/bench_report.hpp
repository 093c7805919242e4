// The one output format every bench_<area> shares: a readable table on stdout and, with
// `--json FILE`, {"metric": {"median": x, "p99": y, "unit": "us", "n": N}, ...}.
//
// Benchmarks here measure latency distributions (median and tail), which Google Benchmark's
// per-iteration mean does not report, so the samples are collected by the benchmark itself
// and summarised here.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace footfall::bench {

/// Order statistics of one metric's samples.
struct Summary {
  double median = 0.0;
  double p99 = 0.0;
  double min = 0.0;
  double max = 0.0;
  double mean = 0.0;
  std::size_t n = 0;
};

/// Median, p99 (nearest rank), min, max and mean of `samples`. Empty input gives n = 0.
Summary Summarize(std::vector<double> samples);

/// Options every benchmark understands.
struct BenchArgs {
  std::string json_path;  ///< --json FILE: where to write the JSON summary ("" = none)
  bool quick = false;     ///< --quick: fewer repetitions, for a smoke run in CI
};

/// Parses --json FILE, --quick and --help. Prints usage and exits on --help or bad input.
BenchArgs ParseBenchArgs(int argc, char** argv, const std::string& description);

/// Collects metrics, prints them as a table and writes them as JSON.
class BenchReport {
 public:
  explicit BenchReport(std::string title);

  /// Adds a metric from raw samples (already in `unit`). `setting` says exactly what was
  /// measured (sizes, rates, resolutions), and is printed beside the numbers.
  void Add(const std::string& metric, const std::vector<double>& samples,
           const std::string& unit, const std::string& setting = "");

  /// Adds a metric summarised elsewhere (a histogram of every sample, too many to keep).
  void AddSummary(const std::string& metric, const Summary& summary, const std::string& unit,
                  const std::string& setting = "");

  /// Adds a ratio line: `metric`'s median over `reference`'s median (both already added).
  void AddRatio(const std::string& name, const std::string& metric,
                const std::string& reference);

  /// Adds a plain value (a success rate, a distance), reported with median = p99 = value.
  void AddValue(const std::string& metric, double value, const std::string& unit,
                std::size_t n, const std::string& setting = "");

  /// Prints the table to stdout.
  void Print() const;

  /// Writes the JSON file; throws std::runtime_error if it cannot be written.
  void WriteJson(const std::string& path) const;

  /// Print(), then WriteJson() when args.json_path is set. Returns 0, for main().
  int Finish(const BenchArgs& args) const;

  const Summary& Get(const std::string& metric) const;

 private:
  struct Row {
    std::string metric;
    Summary summary;
    std::string unit;
    std::string setting;
  };
  struct Ratio {
    std::string name, metric, reference;
  };
  std::string title_;
  std::vector<Row> rows_;
  std::vector<Ratio> ratios_;
};

/// Monotonic time in microseconds, for timing one sample.
double NowUs();

}  // namespace footfall::bench
