#include "scenario_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace footfall::sim {

namespace {

nlohmann::json Stats(std::vector<double> v) {
  if (v.empty()) return {{"median", nullptr}, {"p99", nullptr}, {"n", 0}};
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  const double median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  const double p99 = v[std::min(n - 1, static_cast<std::size_t>(std::ceil(0.99 * n)) - 1)];
  return {{"median", median}, {"p99", p99}, {"n", n}};
}

std::vector<double> Concat(const std::vector<ScenarioRunResult>& runs, std::vector<double> ScenarioRunResult::*f, double scale) {
  std::vector<double> out;
  for (const auto& r : runs)
    for (double x : r.*f) out.push_back(x * scale);
  return out;
}

// Top-down picture: 1 px = 5 mm, x to the right, y up.
void DrawFootsteps(const ScenarioRunResult& r, const std::string& path) {
  double x0 = -0.6, x1 = 1.0, y0 = -0.6, y1 = 0.6;
  for (const auto& b : r.boxes) {
    if (b.name == "floor") continue;
    const double hx = 0.5 * std::hypot(b.size.x(), b.size.y());
    x0 = std::min(x0, b.pose.translation().x() - hx);
    x1 = std::max(x1, b.pose.translation().x() + hx);
    y0 = std::min(y0, b.pose.translation().y() - hx);
    y1 = std::max(y1, b.pose.translation().y() + hx);
  }
  auto grow = [&](const Eigen::Vector3d& c) {
    x0 = std::min(x0, c.x() - 0.2);
    x1 = std::max(x1, c.x() + 0.2);
    y0 = std::min(y0, c.y() - 0.2);
    y1 = std::max(y1, c.y() + 0.2);
  };
  for (const auto& t : r.touchdowns) grow(t.sole);
  for (const auto& p : r.planned) grow(p.world);
  const double s = 200.0;  // px per m
  const int W = static_cast<int>((x1 - x0) * s) + 20, H = static_cast<int>((y1 - y0) * s) + 60;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(245, 245, 245));
  auto px = [&](double x, double y) { return cv::Point2f(static_cast<float>(10 + (x - x0) * s), static_cast<float>(H - 50 - (y - y0) * s)); };
  auto rect = [&](const Eigen::Vector3d& c, double yaw, double lx, double ly, const cv::Scalar& col, int thick) {
    cv::Point2f pts[4];
    const double cy = std::cos(yaw), sy = std::sin(yaw);
    const double dx[4] = {1, 1, -1, -1}, dy[4] = {1, -1, -1, 1};
    for (int k = 0; k < 4; ++k) {
      const double ax = 0.5 * lx * dx[k], ay = 0.5 * ly * dy[k];
      pts[k] = px(c.x() + cy * ax - sy * ay, c.y() + sy * ax + cy * ay);
    }
    std::vector<cv::Point> poly(pts, pts + 4);
    if (thick < 0)
      cv::fillConvexPoly(img, poly, col, cv::LINE_AA);
    else
      cv::polylines(img, poly, true, col, thick, cv::LINE_AA);
  };
  for (const auto& b : r.boxes) {
    if (b.name == "floor") continue;
    const double yaw = std::atan2(b.pose.linear()(1, 0), b.pose.linear()(0, 0));
    const int shade = 200 - static_cast<int>(std::clamp(b.pose.translation().z() + 0.5 * b.size.z(), 0.0, 0.4) * 300);
    rect(b.pose.translation(), yaw, b.size.x(), b.size.y(), cv::Scalar(shade, shade, shade), -1);
  }
  // A stone an event moved: its start outline, thin and dark.
  for (std::size_t i = 0; i < r.boxes_start.size() && i < r.boxes.size(); ++i) {
    const auto& b0 = r.boxes_start[i];
    if (b0.name == "floor" || (b0.pose.translation() - r.boxes[i].pose.translation()).norm() < 1e-3) continue;
    rect(b0.pose.translation(), std::atan2(b0.pose.linear()(1, 0), b0.pose.linear()(0, 0)), b0.size.x(), b0.size.y(),
         cv::Scalar(90, 90, 90), 1);
  }
  // Planned steps: thin outlines, blue for answers to requests, orange for revisions.
  for (const auto& p : r.planned)
    rect(p.world, p.yaw, 0.22, 0.12, p.unsolicited ? cv::Scalar(0, 140, 255) : cv::Scalar(200, 120, 40), 1);
  // Executed footsteps: filled, green left, red right; a forbidden landing in black.
  for (const auto& t : r.touchdowns)
    rect(t.sole, t.yaw, 0.22, 0.12,
         t.forbidden ? cv::Scalar(0, 0, 0) : (t.side == 0 ? cv::Scalar(60, 170, 60) : cv::Scalar(60, 60, 200)), 2);
  cv::putText(img, fmt::format("{} seed {}: {} ({}), {} steps, {} replans", r.scenario, r.seed, r.outcome, r.reason, r.steps, r.replans),
              cv::Point(10, H - 28), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, "planned (blue), revised (orange), executed left (green) right (red), 1 px = 5 mm",
              cv::Point(10, H - 10), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  if (!cv::imwrite(path, img)) throw std::runtime_error("cannot write " + path);
}

// CoM and ZMP against their references over time, x and y stacked.
void DrawComZmp(const ScenarioRunResult& r, const std::string& path) {
  const int W = 1000, Hp = 260, H = 2 * Hp + 40;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto& s = r.series;
  if (s.t.size() < 2) {
    cv::imwrite(path, img);
    return;
  }
  const double t0 = s.t.front(), t1 = s.t.back();
  for (int axis = 0; axis < 2; ++axis) {
    double lo = 1e9, hi = -1e9;
    for (const auto* v : {&s.com, &s.com_ref, &s.zmp, &s.zmp_ref})
      for (const auto& p : *v) {
        lo = std::min(lo, p[axis]);
        hi = std::max(hi, p[axis]);
      }
    if (hi - lo < 1e-3) hi = lo + 1e-3;
    const int top = 20 + axis * Hp;
    auto px = [&](double t, double v) {
      return cv::Point(static_cast<int>(50 + (t - t0) / (t1 - t0) * (W - 70)), static_cast<int>(top + Hp - 20 - (v - lo) / (hi - lo) * (Hp - 40)));
    };
    cv::rectangle(img, cv::Point(50, top), cv::Point(W - 20, top + Hp - 20), cv::Scalar(200, 200, 200), 1);
    auto plot = [&](const std::vector<Eigen::Vector2d>& v, const cv::Scalar& col, int thick) {
      for (std::size_t i = 1; i < v.size(); ++i) cv::line(img, px(s.t[i - 1], v[i - 1][axis]), px(s.t[i], v[i][axis]), col, thick, cv::LINE_AA);
    };
    plot(s.zmp, cv::Scalar(180, 180, 255), 1);
    plot(s.zmp_ref, cv::Scalar(0, 0, 200), 2);
    plot(s.com, cv::Scalar(160, 220, 160), 1);
    plot(s.com_ref, cv::Scalar(0, 130, 0), 2);
    cv::putText(img, fmt::format("{}: {:.2f} .. {:.2f} m   CoM ref (dark green), CoM (light), ZMP ref (dark red), ZMP (light)",
                                 axis == 0 ? "x" : "y", lo, hi),
                cv::Point(55, top + 14), cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  cv::putText(img, fmt::format("t {:.1f} .. {:.1f} s", t0, t1), cv::Point(55, H - 8), cv::FONT_HERSHEY_SIMPLEX, 0.42,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  if (!cv::imwrite(path, img)) throw std::runtime_error("cannot write " + path);
}

// The scenarios of the runs, in first-seen order (a folder run has one per course).
std::vector<std::string> ScenarioNames(const std::vector<ScenarioRunResult>& runs) {
  std::vector<std::string> names;
  for (const auto& r : runs)
    if (std::find(names.begin(), names.end(), r.scenario) == names.end()) names.push_back(r.scenario);
  return names;
}

// Pictures are per trial; with several courses their names carry the course too.
std::string PicturePrefix(const ScenarioRunResult& r, bool many) {
  return many ? r.scenario + "_trial_" + std::to_string(r.seed) : "trial_" + std::to_string(r.seed);
}

}  // namespace

std::string ScenarioReportJson(const std::vector<ScenarioRunResult>& runs) {
  nlohmann::json j;
  const std::vector<std::string> names = ScenarioNames(runs);
  j["scenario"] = names.size() == 1 ? names.front() : fmt::format("{} courses", names.size());
  j["trials"] = runs.size();
  j["successes"] = std::count_if(runs.begin(), runs.end(), [](const auto& r) { return r.outcome == "success"; });
  j["runs"] = nlohmann::json::array();
  for (const auto& r : runs) {
    double zx = 0, zy = 0;
    for (std::size_t i = 0; i < r.series.zmp.size(); ++i) {
      zx += std::pow(r.series.zmp[i].x() - r.series.zmp_ref[i].x(), 2);
      zy += std::pow(r.series.zmp[i].y() - r.series.zmp_ref[i].y(), 2);
    }
    const double n = std::max<std::size_t>(1, r.series.zmp.size());
    j["runs"].push_back({{"scenario", r.scenario},
                         {"seed", r.seed},
                         {"outcome", r.outcome},
                         {"reason", r.reason},
                         {"distance_m", r.distance_m},
                         {"mean_speed_mps", r.mean_speed_mps},
                         {"speed_from_first_step_mps", r.speed_from_first_step_mps},
                         {"steps", r.steps},
                         {"replans", r.replans},
                         {"revisions_per_step", r.steps > 0 ? static_cast<double>(r.replans) / r.steps : 0.0},
                         {"plans", r.plans},
                         {"plans_failed", r.plans_failed},
                         {"plans_refused_by_controller", r.plans_refused},
                         {"plans_ignored_by_controller", r.plans_ignored},
                         {"swing_retargets", r.swing_retargets},
                         {"planner_lost_at_end", r.planner_lost},
                         {"mode", r.mode},
                         {"sim_time_s", r.sim_time_s},
                         {"wall_time_s", r.wall_time_s},
                         {"zmp_rms_m", {std::sqrt(zx / n), std::sqrt(zy / n)}},
                         // Per trial, so variants can be compared seed by seed (simulated time).
                         {"terrain_change_s", r.terrain_change_s},
                         {"terrain_change_to_swing_ms", r.terrain_change_to_swing_ms},
                         {"terrain_change_to_regenerated_swing_ms", r.terrain_change_to_retarget_ms}});
    if (!r.video_path.empty())
      j["runs"].back()["video"] = {{"file", std::filesystem::path(r.video_path).filename().string()},
                                   {"frames", r.video_frames},
                                   {"codec", r.video_codec},
                                   {"render_s", r.video_s}};
  }
  // One entry per course (scenario): trials, successes and each outcome.
  j["courses"] = nlohmann::json::array();
  for (const auto& name : names) {
    nlohmann::json c = {{"scenario", name}, {"trials", 0}, {"successes", 0}, {"outcomes", nlohmann::json::array()}};
    for (const auto& r : runs) {
      if (r.scenario != name) continue;
      c["trials"] = c["trials"].get<int>() + 1;
      if (r.outcome == "success") c["successes"] = c["successes"].get<int>() + 1;
      c["outcomes"].push_back({{"seed", r.seed}, {"outcome", r.outcome}, {"reason", r.reason}});
    }
    j["courses"].push_back(c);
  }
  j["latency_ms"] = {{"mapping", Stats(Concat(runs, &ScenarioRunResult::mapping_us, 1e-3))},
                     {"planning", Stats(Concat(runs, &ScenarioRunResult::planning_us, 1e-3))},
                     {"footstep_update", Stats(Concat(runs, &ScenarioRunResult::footstep_update_ms, 1.0))},
                     {"terrain_change_to_swing", Stats(Concat(runs, &ScenarioRunResult::terrain_change_to_swing_ms, 1.0))},
                     {"terrain_change_to_regenerated_swing",
                      Stats(Concat(runs, &ScenarioRunResult::terrain_change_to_retarget_ms, 1.0))}};
  std::vector<double> rps;
  for (const auto& r : runs) rps.push_back(r.steps > 0 ? static_cast<double>(r.replans) / r.steps : 0.0);
  j["revisions_per_step"] = Stats(rps);
  if (!runs.empty()) {
    j["mode"] = runs.front().mode;
    nlohmann::json a = nlohmann::json::object();
    for (const auto& g : runs.front().graph_args) a[g.name] = {{"value", g.value}, {"why", g.why}};
    j["graph_args_trial_1"] = a;
  }
  j["latency_notes"] = "mapping and planning: compute time per frame and per plan (wall clock); footstep_update: "
                       "request to plan received (wall clock, lock step); terrain_change_to_swing: scripted stone move "
                       "to the revised plan reaching the controller (simulated time); terrain_change_to_regenerated_swing: the same "
                       "move to the controller regenerating the swing (simulated time)";
  return j.dump(2);
}

void WriteScenarioReport(const std::string& dir, const std::vector<ScenarioRunResult>& runs) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/report.json") << ScenarioReportJson(runs) << "\n";
  const bool many = ScenarioNames(runs).size() > 1;
  for (const auto& r : runs) {
    DrawFootsteps(r, fmt::format("{}/{}_footsteps.png", dir, PicturePrefix(r, many)));
    DrawComZmp(r, fmt::format("{}/{}_com_zmp.png", dir, PicturePrefix(r, many)));
  }
}

}  // namespace footfall::sim
