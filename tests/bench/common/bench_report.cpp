#include "bench_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <stdexcept>

namespace footfall::bench {

Summary Summarize(std::vector<double> samples) {
  Summary s;
  s.n = samples.size();
  if (samples.empty()) return s;
  std::sort(samples.begin(), samples.end());
  auto rank = [&](double q) {
    // Nearest-rank percentile: the smallest sample with at least q of the data at or below.
    std::size_t k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(s.n)));
    return samples[std::min(s.n - 1, k == 0 ? 0 : k - 1)];
  };
  s.median = (s.n % 2 == 1) ? samples[s.n / 2]
                            : 0.5 * (samples[s.n / 2 - 1] + samples[s.n / 2]);
  s.p99 = rank(0.99);
  s.min = samples.front();
  s.max = samples.back();
  s.mean = std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(s.n);
  return s;
}

BenchArgs ParseBenchArgs(int argc, char** argv, const std::string& description) {
  BenchArgs args;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--json" && i + 1 < argc) {
      args.json_path = argv[++i];
    } else if (a == "--quick") {
      args.quick = true;
    } else if (a == "--help" || a == "-h") {
      fmt::print("{}\n\nusage: {} [--json FILE] [--quick]\n"
                 "  --json FILE  also write {{\"metric\": {{\"median\", \"p99\", \"unit\", \"n\"}}}} to FILE\n"
                 "  --quick      fewer repetitions (a smoke run, not for reporting)\n",
                 description, argv[0]);
      std::exit(0);
    } else {
      fmt::print(stderr, "{}: unknown argument '{}' (try --help)\n", argv[0], a);
      std::exit(2);
    }
  }
  return args;
}

BenchReport::BenchReport(std::string title) : title_(std::move(title)) {}

void BenchReport::Add(const std::string& metric, const std::vector<double>& samples,
                      const std::string& unit, const std::string& setting) {
  rows_.push_back({metric, Summarize(samples), unit, setting});
}

void BenchReport::AddSummary(const std::string& metric, const Summary& summary, const std::string& unit,
                             const std::string& setting) {
  rows_.push_back({metric, summary, unit, setting});
}

void BenchReport::AddValue(const std::string& metric, double value, const std::string& unit,
                           std::size_t n, const std::string& setting) {
  Summary s;
  s.median = s.p99 = s.min = s.max = s.mean = value;
  s.n = n;
  rows_.push_back({metric, s, unit, setting});
}

void BenchReport::AddRatio(const std::string& name, const std::string& metric,
                           const std::string& reference) {
  Get(metric);
  Get(reference);
  ratios_.push_back({name, metric, reference});
}

const Summary& BenchReport::Get(const std::string& metric) const {
  for (const auto& r : rows_)
    if (r.metric == metric) return r.summary;
  throw std::out_of_range("BenchReport: no metric named '" + metric + "'");
}

void BenchReport::Print() const {
  std::size_t w = 6;
  for (const auto& r : rows_) w = std::max(w, r.metric.size());
  fmt::print("\n{}\n", title_);
  fmt::print("{:<{}}  {:>10}  {:>10}  {:>10}  {:>5}  {:>7}  {}\n", "metric", w, "median", "p99",
             "max", "unit", "n", "setting");
  for (const auto& r : rows_) {
    fmt::print("{:<{}}  {:>10.3f}  {:>10.3f}  {:>10.3f}  {:>5}  {:>7}  {}\n", r.metric, w,
               r.summary.median, r.summary.p99, r.summary.max, r.unit, r.summary.n, r.setting);
  }
  for (const auto& q : ratios_) {
    const double a = Get(q.metric).median, b = Get(q.reference).median;
    fmt::print("ratio {}: {} / {} = {:.3f} (medians)\n", q.name, q.metric, q.reference,
               b != 0.0 ? a / b : NAN);
  }
  std::fflush(stdout);
}

void BenchReport::WriteJson(const std::string& path) const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& r : rows_) {
    j[r.metric] = {{"median", r.summary.median}, {"p99", r.summary.p99}, {"unit", r.unit},
                   {"n", r.summary.n},           {"max", r.summary.max}, {"setting", r.setting}};
  }
  for (const auto& q : ratios_) {
    const double a = Get(q.metric).median, b = Get(q.reference).median;
    const double ratio = b != 0.0 ? a / b : 0.0;
    j["ratio_" + q.name] = {{"median", ratio}, {"p99", ratio}, {"unit", "x"}, {"n", 1},
                            {"setting", q.metric + " / " + q.reference}};
  }
  std::ofstream out(path);
  if (!out) throw std::runtime_error("BenchReport: cannot write '" + path + "'");
  out << j.dump(2) << "\n";
}

int BenchReport::Finish(const BenchArgs& args) const {
  Print();
  if (!args.json_path.empty()) {
    WriteJson(args.json_path);
    fmt::print("wrote {}\n", args.json_path);
  }
  return 0;
}

double NowUs() {
  using namespace std::chrono;
  return duration<double, std::micro>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace footfall::bench
