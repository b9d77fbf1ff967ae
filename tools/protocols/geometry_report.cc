#include "tools/protocols/geometry_report.h"

#include "model/core/number_text.h"
#include "model/core/units.h"
#include "tools/protocols/hebbian_samples.h"
#include "tools/protocols/plot.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

namespace eyehand::protocols {
namespace {

namespace fs = std::filesystem;

std::string held_text(const HeldJoints& held) {
  if (held.empty()) return "home";
  std::string s;
  for (const auto& [name, angle] : held) s += (s.empty() ? "" : ", ") + name + " " + fixed_number(angle * kDegPerRad, 0) + " deg";
  return s;
}

// Azimuth (deg) of the head seen from the arm's base column, in the world's xy plane.
double azimuth_deg(const GeometryResult& r) { return std::atan2(r.candidate.head.y(), r.candidate.head.x()) * kDegPerRad; }

// The score on each validation seed, "1.02 1.10 0.98".
std::string per_seed_text(const GeometryResult& r) {
  std::string s;
  for (double v : r.score_per_seed) s += (s.empty() ? "" : " ") + fixed_number(v, 3);
  return s;
}

// Mean +- sd over the validation seeds of joint j's RMSE (deg).
std::string rmse_text(const GeometryResult& r, int j) {
  const std::size_t n = r.rmse_per_seed.size();
  if (n < 2) return fixed_number(r.rmse[j] * kDegPerRad, 2);
  double sq = 0;
  for (const auto& e : r.rmse_per_seed) sq += std::pow((e[j] - r.rmse[j]) * kDegPerRad, 2);
  return fixed_number(r.rmse[j] * kDegPerRad, 2) + " +- " + fixed_number(std::sqrt(sq / static_cast<double>(n - 1)), 2);
}

void write_csv(const fs::path& file, const std::vector<GeometryResult>& results) {
  std::ostringstream o;
  o << "index,head_x_m,head_y_m,head_z_m,head_yaw_deg,held,usable,problem,floor0_deg,floor1_deg,"
       "floor_per_origin0_deg,floor_per_origin1_deg,rmse0_deg,rmse1_deg,wrong0,wrong1,paper_ratio,score_sd,score_worst,"
       "scores_per_seed,sigma,eta,training_weight,min_led_height_m,min_hand_distance_m,max_tilt_deg,max_image_offset_px\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const GeometryResult& r = results[i];
    std::string problem = r.problem;
    std::replace(problem.begin(), problem.end(), ',', ';');
    o << i << ',' << fixed_number(r.candidate.head.x(), 3) << ',' << fixed_number(r.candidate.head.y(), 3) << ',' << fixed_number(r.candidate.head.z(), 3)
      << ',' << fixed_number(r.head_yaw * kDegPerRad, 2) << ",\"" << held_text(r.candidate.held) << "\"," << (r.usable() ? 1 : 0) << ",\""
      << problem << "\"," << fixed_number(r.floor[0] * kDegPerRad, 4) << ',' << fixed_number(r.floor[1] * kDegPerRad, 4) << ','
      << fixed_number(r.floor_per_origin[0] * kDegPerRad, 4) << ',' << fixed_number(r.floor_per_origin[1] * kDegPerRad, 4) << ','
      << fixed_number(r.rmse[0] * kDegPerRad, 4) << ',' << fixed_number(r.rmse[1] * kDegPerRad, 4) << ',' << fixed_number(r.wrong_direction[0], 4) << ','
      << fixed_number(r.wrong_direction[1], 4) << ',' << fixed_number(paper_ratio(r), 4) << ',' << fixed_number(score_sd(r), 4) << ','
      << fixed_number(worst_score(r), 4) << ",\"" << per_seed_text(r) << "\"," << r.sigma << ',' << r.eta << ','
      << r.training_weight << ',' << fixed_number(r.min_led_height_m, 3) << ',' << fixed_number(r.min_hand_distance_m, 3) << ',' << fixed_number(r.max_tilt * kDegPerRad, 2) << ','
      << fixed_number(r.max_image_offset_px, 1) << '\n';
  }
  write_file_atomically(file, o.str());
}

std::string row(int index, const GeometryResult& r) {
  std::ostringstream o;
  o << "| " << index << " | (" << fixed_number(r.candidate.head.x(), 2) << ", " << fixed_number(r.candidate.head.y(), 2) << ", "
    << fixed_number(r.candidate.head.z(), 2) << ") | " << held_text(r.candidate.held) << " | " << fixed_number(r.floor[0] * kDegPerRad, 2) << " / "
    << fixed_number(r.floor[1] * kDegPerRad, 2) << " | " << rmse_text(r, 0) << " / " << rmse_text(r, 1) << " | "
    << fixed_number(100 * r.wrong_direction[0], 1) << " / " << fixed_number(100 * r.wrong_direction[1], 1) << " % | "
    << fixed_number(paper_ratio(r), 3) << " +- " << fixed_number(score_sd(r), 3) << " | " << fixed_number(worst_score(r), 3) << " | " << fixed_number(r.min_led_height_m * 100, 0) << " cm | " << fixed_number(r.min_hand_distance_m, 2) << " m | " << fixed_number(r.max_tilt * kDegPerRad, 0) << " deg |";
  if (!r.usable()) o << " " << r.problem;
  o << "\n";
  return o.str();
}

void write_figure(const fs::path& png, const std::vector<GeometryResult>& results) {
  std::map<std::string, std::vector<const GeometryResult*>> by_hold;
  for (const auto& r : results)
    if (r.usable()) by_hold[held_text(r.candidate.held)].push_back(&r);
  Figure fig;
  fig.title = "Stage 2 by rig geometry (exact kinematics, the paper's HE network)";
  fig.columns = 2;
  fig.width_px = 1200;
  fig.height_px = 850;
  Panel a{"joint 0 test RMSE by the head's azimuth", "head azimuth from the arm base (deg)", "RMSE joint 0 (deg)", {}};
  Panel b{"joint 1 test RMSE by the head's azimuth", "head azimuth from the arm base (deg)", "RMSE joint 1 (deg)", {}};
  Panel c{"the network against the single-affine-map floor", "floor (deg)", "network test RMSE (deg)", {}};
  c.diagonal = true;
  Panel d{"both joints, the paper's figure as a cross", "RMSE joint 0 (deg)", "RMSE joint 1 (deg)", {}};
  for (const auto& [hold, rows] : by_hold) {
    Series sa{hold, {}, {}, "points"}, sb = sa, c0{hold + ", joint 0", {}, {}, "points"}, c1{hold + ", joint 1", {}, {}, "points"},
        sd = sa;
    for (const GeometryResult* r : rows) {
      sa.x.push_back(azimuth_deg(*r));
      sa.y.push_back(r->rmse[0] * kDegPerRad);
      sb.x.push_back(azimuth_deg(*r));
      sb.y.push_back(r->rmse[1] * kDegPerRad);
      c0.x.push_back(r->floor[0] * kDegPerRad);
      c0.y.push_back(r->rmse[0] * kDegPerRad);
      c1.x.push_back(r->floor[1] * kDegPerRad);
      c1.y.push_back(r->rmse[1] * kDegPerRad);
      sd.x.push_back(r->rmse[0] * kDegPerRad);
      sd.y.push_back(r->rmse[1] * kDegPerRad);
    }
    a.series.push_back(sa);
    b.series.push_back(sb);
    c.series.push_back(c0);
    c.series.push_back(c1);
    d.series.push_back(sd);
  }
  const GeometryResult& own = results.front();
  if (own.usable()) {
    a.series.push_back({"this rig", {azimuth_deg(own)}, {own.rmse[0] * kDegPerRad}, "points", "black"});
    b.series.push_back({"this rig", {azimuth_deg(own)}, {own.rmse[1] * kDegPerRad}, "points", "black"});
    d.series.push_back({"this rig", {own.rmse[0] * kDegPerRad}, {own.rmse[1] * kDegPerRad}, "points", "black"});
  }
  d.series.push_back({"paper", {kPaperStage2RmseDeg[0]}, {kPaperStage2RmseDeg[1]}, "points", "red"});
  fig.panels = {a, b, c, d};
  save_png(fig, png);
}

}  // namespace

double paper_ratio(const GeometryResult& r) {
  if (!r.usable() || r.score_per_seed.empty()) return std::numeric_limits<double>::infinity();
  return std::accumulate(r.score_per_seed.begin(), r.score_per_seed.end(), 0.0) / static_cast<double>(r.score_per_seed.size());
}

double score_sd(const GeometryResult& r) {
  const double mean = paper_ratio(r);
  if (!std::isfinite(mean)) return std::numeric_limits<double>::infinity();
  const std::size_t n = r.score_per_seed.size();
  if (n < 2) return 0.0;
  double sq = 0;
  for (double v : r.score_per_seed) sq += (v - mean) * (v - mean);
  return std::sqrt(sq / static_cast<double>(n - 1));
}

double score_se(const GeometryResult& r) {
  const double sd = score_sd(r);
  return std::isfinite(sd) ? sd / std::sqrt(static_cast<double>(r.score_per_seed.size())) : sd;
}

double worst_score(const GeometryResult& r) {
  if (!std::isfinite(paper_ratio(r))) return std::numeric_limits<double>::infinity();
  return *std::max_element(r.score_per_seed.begin(), r.score_per_seed.end());
}

const char* const kGeometryTieRule =
    "every usable candidate whose mean score over the validation seeds is within one standard error of the best "
    "mean (the best candidate's standard error) is tied with it; among the tied, the one with the lowest worst-seed "
    "score is picked";

GeometryChoice choose_geometry(const std::vector<GeometryResult>& results) {
  GeometryChoice c;
  const std::vector<int> order = rank_geometries(results);
  if (order.empty() || !std::isfinite(paper_ratio(results[order.front()]))) return c;
  c.best = order.front();
  c.tie_limit = paper_ratio(results[c.best]) + score_se(results[c.best]);
  for (int i : order)
    if (paper_ratio(results[i]) <= c.tie_limit) c.tied.push_back(i);
  std::stable_sort(c.tied.begin(), c.tied.end(), [&](int a, int b) {
    const double wa = worst_score(results[a]), wb = worst_score(results[b]);
    return wa < wb || (wa == wb && a < b);
  });
  c.picked = c.tied.front();
  c.preference = c.tied;
  for (int i : order)
    if (std::isfinite(paper_ratio(results[i])) && paper_ratio(results[i]) > c.tie_limit) c.preference.push_back(i);
  return c;
}

int chosen_geometry(const GeometryChoice& choice, const std::vector<VisibilityCheck>& checks) {
  for (int i : choice.preference)
    for (const VisibilityCheck& c : checks)
      if (c.index == i && c.passed()) return i;
  return -1;
}

std::vector<int> rank_geometries(const std::vector<GeometryResult>& results) {
  std::vector<int> order(results.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return paper_ratio(results[a]) < paper_ratio(results[b]); });
  return order;
}

void write_geometry_report(const fs::path& dir, const GeometrySearchConfig& config,
                           const std::vector<GeometryResult>& results, const std::vector<VisibilityCheck>& checks) {
  write_csv(dir / "candidates.csv", results);
  write_figure(dir / "geometry.png", results);
  const std::vector<int> order = rank_geometries(results);
  const GeometryChoice choice = choose_geometry(results);
  const int chosen_index = chosen_geometry(choice, checks);
  const long usable = std::count_if(results.begin(), results.end(), [](const auto& r) { return r.usable(); });

  std::ostringstream o;
  o << "# Rig geometry search\n\n"
    << "Stage 2 of the first paper for " << results.size() << " head placements and held arm postures (" << usable
    << " usable), by exact kinematics and an ideal pinhole: at each origin the head fixates the hand exactly, then "
       "stays still while the arm makes the protocol's random walk (" << config.train.origins << " origins x "
    << config.train.samples_per_origin << " samples to train, " << config.validation.origins << " x "
    << config.validation.samples_per_origin << " to score, offsets within +-" << fixed_number(config.train.motion.max_offset * kDegPerRad, 0)
    << " deg). No physics, no rendering, no detection noise: what the geometry alone allows.\n\n"
    << "Every candidate is trained and scored " << config.replicates() << " times: replicate k trains on seed "
    << config.train.seed << " + k and is scored on the k-th validation draw (seeds " << [&] {
         std::string t;
         for (std::uint64_t v : config.validation_seeds) t += (t.empty() ? "" : ", ") + std::to_string(v);
         return t;
       }()
    << "). Validation draws come from a seed space disjoint from every test set's (tools/protocols/draws.h): the "
       "choice reads none of the draws `reproduce` reports. Scores are mean +- standard deviation over the "
    << config.replicates() << " validation seeds.\n\n"
    << "- **floor**: RMSE of the best single affine map from (dy, dx_left, dx_right) to the joint change on the "
       "training samples. Stage 2 has one map for every origin, so this is what the geometry costs any map of that "
       "form; the network can beat it only by its non-linearity.\n"
    << "- **network**: the paper's histogram-equalised network, " << config.network.neurons_per_dim
    << " neurons per dimension, " << (config.sweep ? "sigma, eta and C swept on the training samples" : "fixed sigma and eta")
    << ", on the validation samples (mean +- sd over the seeds); wrong direction as in the paper (actual change over "
       "0.5 deg, predicted sign opposite), mean over the seeds.\n"
    << "- **vs paper** (the score): on each validation seed the larger of the two joints' RMSE over the paper's ("
    << kPaperStage2RmseDeg[0] << " / " << kPaperStage2RmseDeg[1]
    << " deg), at most 1 meets it on both; mean +- sd over the seeds. **worst seed**: its largest value.\n"
    << "- **The rule** that picks among candidates within the seeds' noise: " << kGeometryTieRule << ".\n"
    << "- A candidate is unusable when the hand LED comes within " << fixed_number(config.led_clearance_m * 100, 0)
    << " cm of the table top (z = " << fixed_number(config.table_top_m, 2) << " m), leaves an image or comes within "
    << fixed_number(config.min_hand_distance_m, 1) << " m of the cameras, when the head's post would stand on the table, or when "
       "the head cannot fixate the hand within its limits.\n\n"
    << "Head: the cyclopean optical centre at pan = tilt = 0 (m, world); the head post turned to face the hand at the "
       "middle of the range. Held: arm joints held differently from the home posture.\n\n";
  const std::string header =
      "| # | head (m) | held | floor (deg) | network (deg) | wrong direction | vs paper | worst seed | LED above table | "
      "nearest hand | max tilt |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  o << "## This rig\n\n" << header << row(0, results.front()) << "\n";
  o << "## Best candidates\n\nBy mean score over the validation seeds.\n\n" << header;
  for (std::size_t k = 0; k < order.size() && k < 10; ++k) o << row(order[k], results[order[k]]);
  o << "\n";
  if (choice.picked >= 0) {
    o << "## Tied within the seeds' noise\n\nThe best mean score is " << fixed_number(paper_ratio(results[choice.best]), 3)
      << " (#" << choice.best << "), its standard error over the " << config.replicates() << " validation seeds "
      << fixed_number(score_se(results[choice.best]), 3) << ": " << choice.tied.size()
      << " candidate(s) score at most " << fixed_number(choice.tie_limit, 3)
      << " on average and are tied. By the rule (lowest worst-seed score among the tied) it picks #" << choice.picked
      << ". In the rule's order:\n\n" << header;
    for (int i : choice.tied) o << row(i, results[i]);
    o << "\n";
  }
  if (chosen_index >= 0) {
    o << "## Chosen\n\n"
      << (chosen_index == choice.picked ? std::string("The rule's pick; the renderer finds its hand LED in both eyes in at least "
                                                      "95 % of the checked frames:")
                                        : "The rule's pick (#" + std::to_string(choice.picked) +
                                              ") failed the renderer's check; the first candidate after it in the rule's order whose "
                                              "hand LED the renderer finds in both eyes in at least 95 % of the checked frames:")
      << "\n\n" << header << row(chosen_index, results[chosen_index]) << "\n";
  } else if (!checks.empty()) {
    o << "## Chosen\n\nNo checked candidate passed the renderer's check (95 % of the frames).\n\n";
  }
  if (!checks.empty()) {
    o << "## Checked in the renderer\n\n"
         "Each candidate drawn by the simulator's renderer at test origins and offsets (the head fixating as above), "
         "and the hand LED looked for with the experiments' detector in both images: a frame counts when both eyes "
         "find it within the tolerance of where the kinematics project it, so an occluded or partly hidden LED "
         "fails.\n\n"
         "| # | head (m) | held | frames | LED found in both eyes | largest error |\n|---|---|---|---|---|---|\n";
    for (const VisibilityCheck& c : checks) {
      const GeometryResult& r = results[c.index];
      o << "| " << c.index << " | (" << fixed_number(r.candidate.head.x(), 2) << ", " << fixed_number(r.candidate.head.y(), 2) << ", "
        << fixed_number(r.candidate.head.z(), 2) << ") | " << held_text(r.candidate.held) << " | " << c.frames << " | " << c.seen
        << " (within " << fixed_number(c.tolerance_px, 1) << " px) | " << fixed_number(c.max_error_px, 2) << " px |\n";
    }
    o << "\n";
  }
  o << "![geometry](geometry.png)\n\nEvery candidate: candidates.csv.\n";
  write_file_atomically(dir / "summary.md", o.str());

  nlohmann::json m;
  m["candidates"] = results.size();
  m["usable"] = usable;
  auto result_json = [&](int i) {
    const GeometryResult& r = results[i];
    nlohmann::json j;
    j["index"] = i;
    j["head_m"] = {r.candidate.head.x(), r.candidate.head.y(), r.candidate.head.z()};
    j["head_yaw_deg"] = r.head_yaw * kDegPerRad;
    j["held"] = held_text(r.candidate.held);
    j["usable"] = r.usable();
    if (!r.usable()) j["problem"] = r.problem;
    j["floor_deg"] = {r.floor[0] * kDegPerRad, r.floor[1] * kDegPerRad};
    j["rmse_deg"] = {r.rmse[0] * kDegPerRad, r.rmse[1] * kDegPerRad};
    j["wrong_direction"] = {r.wrong_direction[0], r.wrong_direction[1]};
    if (r.usable()) {
      j["paper_ratio"] = paper_ratio(r);
      j["score_sd"] = score_sd(r);
      j["score_worst"] = worst_score(r);
      j["score_per_seed"] = r.score_per_seed;
      nlohmann::json per_seed = nlohmann::json::array();
      for (const auto& e : r.rmse_per_seed) per_seed.push_back({e[0] * kDegPerRad, e[1] * kDegPerRad});
      j["rmse_deg_per_seed"] = per_seed;
    }
    return j;
  };
  m["validation_seeds"] = config.validation_seeds;
  m["training_seeds"] = nlohmann::json::array();
  for (int k = 0; k < config.replicates(); ++k) m["training_seeds"].push_back(config.train_protocol(k).seed);
  m["rule"] = kGeometryTieRule;
  m["this_rig"] = result_json(0);
  m["best"] = result_json(order.front());
  if (choice.picked >= 0) {
    m["tie_limit"] = choice.tie_limit;
    m["tied"] = nlohmann::json::array();
    for (int i : choice.tied) m["tied"].push_back(result_json(i));
    m["rule_pick"] = result_json(choice.picked);
  }
  if (chosen_index >= 0) m["chosen"] = result_json(chosen_index);
  for (const VisibilityCheck& c : checks)
    m["checks"].push_back({{"index", c.index}, {"frames", c.frames}, {"seen", c.seen}, {"max_error_px", c.max_error_px}});
  write_file_atomically(dir / "metrics.json", m.dump(2) + "\n");
}

}  // namespace eyehand::protocols
