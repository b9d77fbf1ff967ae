#include "tools/protocols/hebbian_report.h"

#include "learner/hebbian_io.h"
#include "learner/neuron_allocation.h"
#include "tools/protocols/completion.h"
#include "tools/protocols/paper_figures.h"
#include "tools/protocols/plot.h"
#include "tools/protocols/verdicts.h"
#include "model/core/units.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <tuple>

namespace eyehand::protocols {
namespace {

namespace fs = std::filesystem;

std::vector<double> column(const Eigen::MatrixXd& m, int c, double scale = 1.0) {
  std::vector<double> v(m.rows());
  for (Eigen::Index r = 0; r < m.rows(); ++r) v[r] = m(r, c) * scale;
  return v;
}

std::vector<double> iota(std::size_t n, double step = 1.0) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<double>(i) * step;
  return v;
}

void write_stage_files(const StageResult& stage, const fs::path& dir) {
  fs::create_directories(dir);
  learner::save_hebbian(*stage.he.network, (dir / "network_he.ehn").string());
  learner::save_hebbian(*stage.uniform.network, (dir / "network_uniform.ehn").string());
  learner::write_training_samples_csv((dir / "training_samples_he.csv").string(), stage.he.network->shape(),
                                      stage.train.sensory, stage.train.motor);
  learner::write_training_samples_csv((dir / "training_samples_uniform.csv").string(),
                                      stage.uniform.network->shape(), stage.train.sensory, stage.train.motor);
  write_samples_csv(dir / "train_raw.csv", stage.train);
  write_samples_csv(dir / "test_raw.csv", stage.test);
  std::ostringstream predictions;
  predictions.precision(10);
  predictions << "actual0,actual1,he0,he1,uniform0,uniform1\n";
  for (int r = 0; r < stage.test.size(); ++r)
    predictions << stage.test.motor(r, 0) << ',' << stage.test.motor(r, 1) << ',' << stage.he.predicted(r, 0) << ','
                << stage.he.predicted(r, 1) << ',' << stage.uniform.predicted(r, 0) << ','
                << stage.uniform.predicted(r, 1) << '\n';
  write_file_atomically(dir / "test_predictions.csv", predictions.str());
  std::ostringstream sweep;
  sweep << "allocation,sigma,eta,training_weight,rmse0,rmse1,score\n";
  for (const auto* alloc : {&stage.he, &stage.uniform})
    for (const auto& row : alloc->sweep.rows)
      sweep << (alloc == &stage.he ? "he" : "uniform") << ',' << row.sigma << ',' << row.eta << ','
            << row.training_weight << ',' << row.rmse_raw.at(0) << ',' << row.rmse_raw.at(1) << ',' << row.score
            << '\n';
  write_file_atomically(dir / "sweep.csv", sweep.str());
}

void trajectory_figure(const HebbianExperimentResult& r, const fs::path& png) {
  Figure f;
  f.title = "Training trajectories (paper Fig. 5 and 6)";
  f.columns = 2;
  f.width_px = 1100;
  f.height_px = 700;
  const auto& s1 = r.stage1.train;
  std::vector<double> t1 = iota(s1.size(), 0.04);
  Panel p0{"stage 1: joint 0", "time (s)", "joint 0 (deg)", {{"joint 0", t1, column(s1.motor, 0, kDegPerRad)}}};
  Panel p1{"stage 1: joint 1", "time (s)", "joint 1 (deg)", {{"joint 1", t1, column(s1.motor, 1, kDegPerRad)}}};
  Panel p2{"stage 1: joint space covered", "joint 0 (deg)", "joint 1 (deg)",
           {{"samples", column(s1.motor, 0, kDegPerRad), column(s1.motor, 1, kDegPerRad), "points"}}};
  const auto& s2 = r.stage2.train;
  Panel p3{"stage 2: joint changes from the origin", "change of joint 0 (deg)", "change of joint 1 (deg)",
           {{"samples", column(s2.motor, 0, kDegPerRad), column(s2.motor, 1, kDegPerRad), "points"}}};
  p3.equal_axes = true;
  f.panels = {p0, p1, p2, p3};
  save_png(f, png);
}

// Data histogram with the equalised centres; samples per neuron for both allocations.
void histogram_figure(const StageResult& stage, const std::string& title, const fs::path& png) {
  Figure f;
  f.title = title;
  f.columns = 3;
  f.width_px = 1300;
  f.height_px = 750;
  const auto& he_shape = stage.he.network->shape();
  const auto& uni_shape = stage.uniform.network->shape();
  const Eigen::MatrixXd normalised = he_shape.sensory_scaler.transform_rows(stage.train.sensory);
  const int n = he_shape.config.neurons_per_dim;
  std::vector<Panel> after;
  for (int d = 0; d < 3; ++d) {
    const std::vector<double> values = column(normalised, d);
    Panel before{stage.train.sensory_names[d] + ": training samples (normalised)", "normalised value", "samples",
                 {histogram_series("samples", values, 10 * n, 0.0, 1.0)}};
    const auto& centres = he_shape.sensory.centres(d);
    double peak = 0;
    for (double y : before.series[0].y) peak = std::max(peak, y);
    before.series.push_back({"equalised centres", centres, std::vector<double>(centres.size(), peak), "impulses", "red"});
    f.panels.push_back(before);
    // Samples per neuron: each sample counted at its nearest centre.
    Panel counts{stage.train.sensory_names[d] + ": samples per neuron", "neuron", "samples", {}};
    for (const auto* shape : {&uni_shape, &he_shape}) {
      const auto& c = shape->sensory.centres(d);
      std::vector<double> count(c.size(), 0.0);
      for (double v : values) {
        std::size_t best = 0;
        for (std::size_t j = 1; j < c.size(); ++j)
          if (std::abs(c[j] - v) < std::abs(c[best] - v)) best = j;
        count[best] += 1;
      }
      counts.series.push_back({shape == &he_shape ? "histogram equalised" : "uniform", iota(c.size()), count,
                               "linespoints"});
    }
    after.push_back(counts);
  }
  f.panels.insert(f.panels.end(), after.begin(), after.end());
  save_png(f, png);
}

void actual_vs_generated_figure(const StageResult& stage, const std::string& title, double unit_scale,
                                const std::string& unit, const fs::path& png) {
  Figure f;
  f.title = title;
  f.columns = 2;
  f.width_px = 1000;
  f.height_px = 950;
  for (const auto* alloc : {&stage.he, &stage.uniform}) {
    for (int j = 0; j < 2; ++j) {
      Panel p{std::string(alloc == &stage.he ? "histogram equalised" : "uniform") + ", joint " + std::to_string(j),
              "actual " + unit, "generated " + unit,
              {{"test samples", column(stage.test.motor, j, unit_scale), column(alloc->predicted, j, unit_scale),
                "points"}}};
      p.diagonal = true;
      p.equal_axes = true;
      f.panels.push_back(p);
    }
  }
  save_png(f, png);
}

// Stage 2's HE error at each origin against where the origin is (paper Fig. 9 tests one).
void stage2_origins_figure(const HebbianExperimentResult& r, const fs::path& png) {
  Figure f;
  f.title = "Stage 2 (histogram equalisation): RMSE at each test origin";
  f.columns = 2;
  f.width_px = 1100;
  f.height_px = 450;
  for (int j = 0; j < 2; ++j) {
    Panel p{"joint " + std::to_string(j), "origin joint 0 (deg)", "RMSE (deg)", {}};
    for (const auto& [set, title, color] :
         {std::tuple{&r.stage2_origins, "all-range test origins (100 frames)", "#1f77b4"},
          std::tuple{&r.stage2_paper_origins, "the paper's protocol (200 frames)", "#d62728"}}) {
      Series s{title, {}, {}, "points", color};
      for (const Stage2OriginResult& o : *set) {
        s.x.push_back(o.joints[0] * kDegPerRad);
        s.y.push_back(o.rmse[j] * kDegPerRad);
      }
      if (!s.x.empty()) p.series.push_back(s);
    }
    f.panels.push_back(p);
  }
  save_png(f, png);
}

// Stage 2's training changes beside the HE network's test errors, per joint: how the walk
// spreads the changes, and the shape of the errors they give.
// A histogram panel whose count axis starts at zero, so that bars compare by height.
Panel histogram_panel(const std::string& title, const std::string& xlabel, const std::vector<double>& values, double lo,
                      double hi) {
  Panel p{title, xlabel, "samples", {histogram_series(title, values, 48, lo, hi)}};
  const std::vector<double>& counts = p.series.front().y;
  p.ymax = 1.1 * std::max(1.0, counts.empty() ? 1.0 : *std::max_element(counts.begin(), counts.end()));
  p.xmin = lo;
  p.xmax = hi;
  return p;
}

// Stage 2's training changes beside the HE network's test errors, per joint: how the walk
// spreads the changes, and the shape of the errors they give (every error inside the axis).
void stage2_changes_figure(const StageResult& stage, double max_offset, const fs::path& png) {
  Figure f;
  f.title = "Stage 2: the training changes and the histogram-equalised network's test errors";
  f.columns = 2;
  f.width_px = 1100;
  f.height_px = 700;
  const double range = max_offset * kDegPerRad;
  for (int j = 0; j < 2; ++j)
    f.panels.push_back(histogram_panel("training changes, joint " + std::to_string(j), "change (deg)",
                                       column(stage.train.motor, j, kDegPerRad), -range, range));
  if (stage.he.predicted.rows() == stage.test.size() && stage.test.size() > 0) {
    const Eigen::MatrixXd error = (stage.he.predicted - stage.test.motor) * kDegPerRad;
    const double widest = std::max(1e-3, error.cwiseAbs().maxCoeff()) * 1.02;
    for (int j = 0; j < 2; ++j)
      f.panels.push_back(histogram_panel("test errors, joint " + std::to_string(j), "predicted - actual (deg)",
                                         column(error, j), -widest, widest));
  }
  save_png(f, png);
}

void reach_figure(const std::vector<ReachTrial>& trials, const std::string& title, const fs::path& png) {
  Figure f;
  f.title = title;
  f.columns = 2;
  f.width_px = 1100;
  f.height_px = 450;
  Panel norms{"all tests: |(dy, dx_left, dx_right)|", "stage-2 tick", "pixels", {}};
  Panel first{"first test with the hand in view", "stage-2 tick", "pixels", {}};
  bool first_done = false;
  for (const ReachTrial& t : trials) {
    if (t.pixel_history.empty()) continue;
    std::vector<double> norm;
    for (const auto& d : t.pixel_history) norm.push_back(d.norm());
    norms.series.push_back({"", iota(norm.size()), norm, "lines"});
    if (!first_done) {
      const char* names[] = {"dy", "dx_left", "dx_right"};
      for (int c = 0; c < 3; ++c) {
        std::vector<double> v;
        for (const auto& d : t.pixel_history) v.push_back(d[c]);
        first.series.push_back({names[c], iota(v.size()), v, "linespoints"});
      }
      first_done = true;
    }
  }
  for (auto& s : norms.series) s.title = "";
  if (!first_done) {
    // No test had the hand in view (every target lost, say): gnuplot cannot autoscale
    // nothing, so the panels get fixed ranges and say why they are empty.
    for (Panel* p : {&norms, &first}) {
      p->series = {{"no test saw the hand", {}, {}, "lines"}};
      p->xmin = 0, p->xmax = 1, p->ymin = 0, p->ymax = 1;
    }
  }
  f.panels = {norms, first};
  save_png(f, png);
}

std::string fmt(double v, int precision = 3) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(precision) << v;
  return o.str();
}

std::string pair(const nlohmann::json& j, double scale = 1.0, int precision = 3) {
  return fmt(j.at(0).get<double>() * scale, precision) + " / " + fmt(j.at(1).get<double>() * scale, precision);
}

// A pair of the paper's figures as it prints them (the stream's default precision keeps its digits).
std::string paper_pair(const double (&figure)[2], double scale = 1.0) {
  std::ostringstream o;
  o << figure[0] * scale << " / " << figure[1] * scale;
  return o.str();
}

// Each of the paper's wrong-direction ratios with its count of scored samples: "<ratio> % is <count>, ...".
std::string wrong_direction_counts() {
  const double ratios[4] = {kPaperStage2WrongDirection[0], kPaperStage2WrongDirection[1],
                            kPaperStage2UniformWrongDirection[0], kPaperStage2UniformWrongDirection[1]};
  std::ostringstream o;
  for (int i = 0; i < 4; ++i)
    o << (i ? ", " : "") << 100 * ratios[i] << (i ? " % " : " % is ")
      << std::lround(ratios[i] * kPaperStage2ScoredSamples);
  return o.str();
}

// The paper's wrong-direction ratios, closed: what it publishes does not decide how its
// RMSE and ratios fit together; three readings do, and this run's errors speak to one.
std::string tails_paragraph(const nlohmann::json& stage2) {
  std::ostringstream o;
  o << "The paper's wrong-direction ratios are not reproducible from what it publishes. Its RMSE and ratios fit "
       "together under any of three readings, which predict different things: (1) errors that shrink with the change "
       "(fewer small changes turned round than the rule above gives at the same RMSE); (2) heavy-tailed errors, most "
       "small and a few large (tracking glitches on a real robot; a kurtosis well above a Gaussian's 3 and more than "
       "0.27 % of errors beyond 3 RMSE), for example 98 % N(0, 0.48 deg) + 2 % N(0, 5 deg), RMSE 0.851 deg, turns "
       "1.08 % of even changes round; (3) the RMSE and the ratio scored on different samples ("
    << 100 * kPaperStage2WrongDirection[0]
    << " % of the 200 frames the paper plots is not a whole number), which predicts nothing about the errors' shape.";
  if (stage2.contains("he") && stage2["he"].contains("error_tails")) {
    const auto& t = stage2["he"]["error_tails"];
    o << " This run's histogram-equalised errors have kurtosis " << pair(t["kurtosis"], 1, 1) << " with "
      << pair(t["beyond_3_rmse"], 100, 2) << " % beyond 3 RMSE on the test samples";
    if (stage2["he"].contains("on_training") && stage2["he"]["on_training"].contains("error_tails")) {
      const auto& tt = stage2["he"]["on_training"]["error_tails"];
      o << ", " << pair(tt["kurtosis"], 1, 1) << " and " << pair(tt["beyond_3_rmse"], 100, 2)
        << " % on the training samples";
    }
    const Verdict heavy =
        errors_heavier_tailed_than_gaussian(t["kurtosis"][0].get<double>(), t["kurtosis"][1].get<double>());
    o << (heavy.holds ? ": heavier-tailed than a Gaussian on both joints, as reading (2) has it."
                      : ": not heavier-tailed than a Gaussian on both joints (" + heavy.reason + ").");
  }
  o << " The simulator has no tracking glitches, so its tails come from the geometry (one map for every origin); "
       "they do not tell which reading holds for the paper's robot.\n\n";
  if (stage2.contains("changes")) {
    const auto& c = stage2["changes"];
    o << "Stage 2's walk: `" << stage2["walk"].get<std::string>() << "`. The training changes' median size is "
      << pair(c["median_abs_deg"], 1, 2) << " deg, " << pair(c["share_below_0_5_deg"], 100, 1)
      << " % of them under 0.5 deg (changes spread evenly over +-6 deg: 3 deg and 8.3 %); "
         "`figures/stage2_changes.png` shows them beside the errors.\n\n";
  }
  return o.str();
}

std::string report_text(const HebbianExperimentResult& r, const HebbianExperimentConfig& config,
                        const std::string& rig_label) {
  const nlohmann::json& m = r.metrics;
  std::ostringstream o;
  o << "# The two-stage Hebbian hand-eye experiments, reproduced in simulation\n\n";
  o << "Rig: `" << rig_label << "`. Every number below comes from this run's `metrics.json`. Errors are RMSE in "
       "degrees per joint (joint 0 / joint 1), as SPEC section 4 reads the paper's \"mean square error\".\n\n";
  o << "## Our numbers beside the paper's\n\n";
  o << "| experiment | ours | paper (real robot) |\n|---|---|---|\n";
  o << "| stage 1, histogram equalisation, RMSE (deg) | " << pair(m["stage1"]["he"]["rmse_deg"]) << " | "
    << paper_pair(kPaperStage1HeRmseDeg) << " |\n";
  o << "| stage 1, uniform neurons, RMSE (deg) | " << pair(m["stage1"]["uniform"]["rmse_deg"]) << " | "
    << paper_pair(kPaperStage1UniformRmseDeg) << " |\n";
  if (m["stage1"].contains("he_as_read"))
    o << "| stage 1, histogram equalisation, the head as read (the paper's reading), RMSE (deg) | "
      << pair(m["stage1"]["he_as_read"]["rmse_deg"]) << " | " << paper_pair(kPaperStage1HeRmseDeg) << " |\n";
  o << "| stage 2, histogram equalisation, RMSE (deg) | " << pair(m["stage2"]["he"]["rmse_deg"]) << " | "
    << paper_pair(kPaperStage2RmseDeg) << " |\n";
  o << "| stage 2, histogram equalisation, wrong direction (%) | " << pair(m["stage2"]["he"]["wrong_direction"], 100, 2)
    << " | " << paper_pair(kPaperStage2WrongDirection, 100) << " |\n";
  o << "| stage 2, uniform neurons, RMSE (deg) | " << pair(m["stage2"]["uniform"]["rmse_deg"]) << " | "
    << paper_pair(kPaperStage2UniformRmseDeg) << " |\n";
  o << "| stage 2, uniform neurons, wrong direction (%) | " << pair(m["stage2"]["uniform"]["wrong_direction"], 100, 2)
    << " | " << paper_pair(kPaperStage2UniformWrongDirection, 100) << " |\n";
  if (m["stage2"]["he"].contains("on_training")) {
    const auto& he = m["stage2"]["he"]["on_training"];
    const auto& uniform = m["stage2"]["uniform"]["on_training"];
    o << "| stage 2, histogram equalisation, on its training samples: RMSE (deg) | " << pair(he["rmse_deg"])
      << " | " << paper_pair(kPaperStage2RmseDeg) << " |\n";
    o << "| stage 2, histogram equalisation, on its training samples: wrong direction (%) | "
      << pair(he["wrong_direction"], 100, 2) << " | " << paper_pair(kPaperStage2WrongDirection, 100) << " |\n";
    o << "| stage 2, uniform neurons, on its training samples: wrong direction (%) | "
      << pair(uniform["wrong_direction"], 100, 2) << " | " << paper_pair(kPaperStage2UniformWrongDirection, 100)
      << " |\n";
  }
  if (m["stage2"].contains("he_conditioned")) {
    const auto& c = m["stage2"]["he_conditioned"];
    o << "| stage 2 seeing the arm's posture at the origin (ours), RMSE (deg) | " << pair(c["rmse_deg"]) << " | - |\n";
    o << "| stage 2 seeing the arm's posture at the origin (ours), wrong direction (%) | "
      << pair(c["wrong_direction"], 100, 2) << " | - |\n";
  }
  if (m["reach"].contains("joint_error_deg"))
    o << "| merged reaching, final joint error RMS (deg) | " << pair(m["reach"]["joint_error_deg"]) << " | "
      << paper_pair(kPaperReachJointErrorDeg) << " |\n";
  if (m["reach"].contains("final_pixel_error_px")) {
    const auto& p = m["reach"]["final_pixel_error_px"];
    o << "| merged reaching, final pixel differences RMS dy / dx_left / dx_right (px) | " << fmt(p["dy"].get<double>(), 2)
      << " / " << fmt(p["dx_left"].get<double>(), 2) << " / " << fmt(p["dx_right"].get<double>(), 2)
      << " | " << fmt(kPaperReachFirstTestPx[0], 2) << " / " << fmt(kPaperReachFirstTestPx[1], 2) << " (first test); "
      << fmt(kPaperReachSecondTestPx[0], 2) << " / " << fmt(kPaperReachSecondTestPx[1], 2) << " / "
      << fmt(kPaperReachSecondTestPx[2], 2) << " (second) |\n";
  }
  o << "| merged reaching, success (all differences within " << config.reach.success_px << " px) | "
    << fmt(100.0 * m["reach"]["success_rate"].get<double>(), 1) << " % of " << m["reach"]["tests"] << " | "
    << "\"within 10 pixels\" (2 tests shown) |\n";
  if (m.contains("reach_damped")) {
    const auto& d = m["reach_damped"];
    const std::string label = "merged reaching, damped step (ours, gain " + fmt(d["stage2_gain"].get<double>(), 2) + ")";
    o << "| " << label << ", success | " << fmt(100.0 * d["success_rate"].get<double>(), 1) << " % of " << d["tests"]
      << " | - |\n";
    if (d.contains("joint_error_deg"))
      o << "| " << label << ", final joint error RMS (deg) | " << pair(d["joint_error_deg"]) << " | - |\n";
  }
  o << "\n";
  if (m["stage2"]["he"].contains("on_training")) {
    o << "The stage-2 rows score the network on test origins it was not trained at (SPEC section 4). The paper's text "
         "defines its wrong-direction ratio \"over total number of training set\"; the rows \"on its training samples\" "
         "score the same network on the samples it was trained on, as that sentence reads. Both are the paper's method; "
         "only the samples scored differ. All four of the paper's ratios are whole numbers of wrong directions out of "
      << kPaperStage2ScoredSamples
      << " samples (" << wrong_direction_counts() << "; no smaller count fits all four), close to its "
      << kPaperStage2TrainingUpdates << " training updates, which bears that reading out.\n\n";
  }
  if (m["stage2"].contains("change_independent_wrong_direction")) {
    const auto& c = m["stage2"]["change_independent_wrong_direction"];
    o << "Can one network have both the paper's RMSE and its wrong directions? If a prediction's error had the paper's "
         "RMSE ("
      << kPaperStage2RmseDeg[0] << " / " << kPaperStage2RmseDeg[1]
      << " deg) and did not depend on the change (Gaussian, the same for small and large changes), it would turn "
      << pair(c["paper_rmse_on_training_changes"], 100, 2) << " % of these training changes around, and "
      << pair(c["paper_rmse_on_even_changes"], 100, 2)
      << " % of changes spread evenly over the training range, against the paper's "
      << 100 * kPaperStage2WrongDirection[0] << " / " << 100 * kPaperStage2WrongDirection[1] << " %.";
    if (c.contains("our_rmse_on_training_changes") && m["stage2"]["he"].contains("on_training"))
      o << " At our RMSE on the training samples the same rule gives " << pair(c["our_rmse_on_training_changes"], 100, 2)
        << " %; we measure " << pair(m["stage2"]["he"]["on_training"]["wrong_direction"], 100, 2) << " %.";
    o << "\n\n";
    o << tails_paragraph(m["stage2"]);
  }

  if (m["stage2"]["he"].contains("error_by_change")) {
    const auto& e = m["stage2"]["he"]["error_by_change"];
    const std::vector<double> edges = e["edges_deg"].get<std::vector<double>>();
    o << "Where stage 2's error grows: the histogram-equalised network's RMSE (deg) on the test samples, by the size "
         "of a joint's own change and of the other joint's change:\n\n| error of | by the size of |";
    for (std::size_t b = 0; b + 1 < edges.size(); ++b)
      o << ' ' << fmt(edges[b], 1) << (b + 2 < edges.size() ? " to " + fmt(edges[b + 1], 1) + " deg" : " deg and more")
        << " |";
    o << "\n|---|---|";
    for (std::size_t b = 0; b + 1 < edges.size(); ++b) o << "---|";
    o << "\n";
    for (int joint = 0; joint < 2; ++joint) {
      for (const char* by : {"by_own_change", "by_other_change"}) {
        const bool own = std::string(by) == "by_own_change";
        o << "| joint " << joint << " | " << (own ? "its own change" : "joint " + std::to_string(1 - joint) + "'s change")
          << " |";
        for (const auto& v : e[by][joint]) o << ' ' << (v.is_number() ? fmt(v.get<double>(), 2) : std::string("-")) << " |";
        o << "\n";
      }
    }
    o << "\nWhere a joint's error grows with the other joint's change more than with its own, part of the other's "
         "image motion is read as its own: the one map from pixel differences cannot tell them apart everywhere in "
         "the range.\n\n";
  }
  if (m["stage1"].contains("he_minus_uniform_rmse_deg")) {
    o << "Is histogram equalisation better? The RMSE of HE minus that of uniform neurons on the same test samples, with "
         "a 95 % paired bootstrap interval ("
      << config.bootstrap_resamples << " resamples; stage 2 resamples whole origins, whose samples are not independent):\n\n";
    o << "| stage | joint 0 (deg) | joint 1 (deg) |\n|---|---|---|\n";
    for (const char* stage : {"stage1", "stage2"}) {
      const auto& d = m[stage]["he_minus_uniform_rmse_deg"];
      o << "| " << (std::string(stage) == "stage1" ? "stage 1" : "stage 2");
      for (int j = 0; j < 2; ++j) {
        const Verdict shown = he_uniform_difference_shown(d["ci95_lo"][j].get<double>(), d["ci95_hi"][j].get<double>());
        o << " | " << fmt(d["observed"][j].get<double>()) << " [" << fmt(d["ci95_lo"][j].get<double>()) << ", "
          << fmt(d["ci95_hi"][j].get<double>()) << "]" << (shown.holds ? "" : ", " + shown.reason);
      }
      o << " |\n";
    }
    o << "\nNegative is HE better. An interval that contains 0 does not show a difference.\n\n";
  }
  if (m["stage2"]["he"].contains("per_origin") && m["stage2"]["he"]["per_origin"].contains("rmse_deg_mean")) {
    const auto& a = m["stage2"]["he"]["per_origin"];
    o << "## Stage 2 one origin at a time\n\n";
    o << "The paper tests stage 2 \"after moving the arm randomly to one location\" (its Fig. 9: about 200 frames around "
         "one origin). The table above averages all test origins over the whole range. One origin at a time, the "
         "histogram-equalised network's RMSE over the "
      << a["origins"].size() << " all-range test origins is " << fmt(a["rmse_deg_mean"][0].get<double>()) << " +- "
      << fmt(a["rmse_deg_sd"][0].get<double>()) << " / " << fmt(a["rmse_deg_mean"][1].get<double>()) << " +- "
      << fmt(a["rmse_deg_sd"][1].get<double>()) << " deg (mean +- sd over origins)";
    if (m["stage2"]["he"].contains("paper_protocol") && m["stage2"]["he"]["paper_protocol"].contains("rmse_deg_mean")) {
      const auto& p = m["stage2"]["he"]["paper_protocol"];
      o << "; with the paper's protocol (" << p["origins"].size()
        << " random origins drawn apart, 200 frames each) " << fmt(p["rmse_deg_mean"][0].get<double>()) << " +- "
        << fmt(p["rmse_deg_sd"][0].get<double>()) << " / " << fmt(p["rmse_deg_mean"][1].get<double>()) << " +- "
        << fmt(p["rmse_deg_sd"][1].get<double>()) << " deg, wrong direction "
        << fmt(100 * p["wrong_direction_mean"][0].get<double>(), 2) << " / "
        << fmt(100 * p["wrong_direction_mean"][1].get<double>(), 2) << " %";
    }
    o << ". The paper's single origin is one draw from this spread.\n\n";
    o << "| set | origin | joints at the origin (deg) | frames | RMSE (deg) | wrong direction (%) |\n|---|---|---|---|---|---|\n";
    for (const char* set : {"per_origin", "paper_protocol"}) {
      if (!m["stage2"]["he"].contains(set)) continue;
      for (const auto& row : m["stage2"]["he"][set]["origins"])
        o << "| " << (std::string(set) == "per_origin" ? "all-range test" : "paper's protocol") << " | " << row["origin"]
          << " | " << pair(row["joints_deg"], 1.0, 1) << " | " << row["samples"] << " | " << pair(row["rmse_deg"]) << " | "
          << pair(row["wrong_direction"], 100, 1) << " |\n";
    }
    o << "\n![stage 2 per origin](figures/stage2_per_origin.png)\n\n";
  }
  o << "Samples: stage 1 " << m["stage1"]["train_samples"] << " training updates, " << m["stage1"]["test_samples"]
    << " test poses; stage 2 " << m["stage2"]["train_samples"] << " training updates, " << m["stage2"]["test_samples"]
    << " test samples.\n\n";
  o << "Network parameters (sigma in normalised units, chosen by " << (config.sweep ? "the sweep below" : "hand")
    << "; N = " << config.network.neurons_per_dim << " neurons per dimension):\n\n";
  o << "| network | sigma | eta | C |\n|---|---|---|---|\n";
  for (const char* stage : {"stage1", "stage2"})
    for (const char* alloc : {"he", "uniform"}) {
      const auto& p = m[stage][alloc]["params"];
      o << "| " << stage << " " << alloc << " | " << p["sigma"] << " | " << p["eta"] << " | " << p["training_weight"] << " |\n";
    }
  o << "\n## Figures\n\n";
  o << "![training trajectories](figures/trajectories.png)\n\n";
  o << "![stage 1 histograms](figures/stage1_histograms.png)\n\n";
  o << "![stage 2 histograms](figures/stage2_histograms.png)\n\n";
  o << "![stage 1 actual against generated](figures/stage1_actual_vs_generated.png)\n\n";
  o << "![stage 2 actual against generated](figures/stage2_actual_vs_generated.png)\n\n";
  o << "![stage 2 changes and errors](figures/stage2_changes.png)\n\n";
  o << "![reaching pixel differences](figures/reach_pixels.png)\n\n";
  if (m.contains("reach_damped")) {
    o << "![reaching pixel differences, damped step](figures/reach_pixels_damped.png)\n\n";
    o << "## The damped stage-2 step (ours)\n\n";
    o << "The paper adds stage 2's whole predicted change every tick and gives no step size. Where stage 2 "
         "overestimates the change, the whole step overshoots and the pixel differences alternate in sign. Ours commands a "
         "fraction (the gain) of the predicted change. The gain was chosen on "
      << m["reach_damped"]["gain_choice_trials"]
      << " targets of a validation draw, never a test target (tools/protocols/draws.h): most successes; among those, "
         "gains within " << fmt(kReachGainTiePx, 1) << " px of the smallest mean final pixel difference are tied, and the "
         "tie goes to the largest gain, the step nearest the paper's whole step. The test targets were reached with it "
         "only afterwards.\n\n";
    o << "| gain | successes | mean final pixel difference (px) |\n|---|---|---|\n";
    for (const auto& g : m["reach_damped"]["gain_choice"])
      o << "| " << fmt(g["gain"].get<double>(), 2) << " | " << g["successes"] << " | "
        << (g["mean_final_px"].is_number() ? fmt(g["mean_final_px"].get<double>(), 2) : std::string("hand never seen"))
        << " |\n";
    o << "\n";
  }
  o << "## The sweep (training data only)\n\n";
  o << "sigma, eta and C are not given by the paper. Each was chosen per stage and allocation by "
    << config.sweep_options.folds << "-fold cross-validation over blocks of " << config.sweep_options.block_length
    << " consecutive training samples, never touching the test samples. Full tables: `stage1/sweep.csv`, "
       "`stage2/sweep.csv`. The five best rows for stage 1 with histogram equalisation:\n\n";
  if (r.stage1.he.sweep.rows.size() > 0) {
    std::vector<learner::SweepRow> rows = r.stage1.he.sweep.rows;
    std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.score < b.score; });
    o << "| sigma | eta | C | validation RMSE (deg) | score |\n|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < std::min<std::size_t>(5, rows.size()); ++i)
      o << "| " << rows[i].sigma << " | " << rows[i].eta << " | " << rows[i].training_weight << " | "
        << fmt(rows[i].rmse_raw[0] * kDegPerRad) << " / " << fmt(rows[i].rmse_raw[1] * kDegPerRad) << " | " << fmt(rows[i].score, 4)
        << " |\n";
  }
  o << "\n## Timing and memory\n\n";
  o << "- " << m["timing"]["control_ticks"] << " control ticks of " << config.hand_eye.fixation.tick_s * 1000
    << " ms in " << fmt(m["timing"]["wall_s"].get<double>(), 1) << " s wall time: **"
    << fmt(m["timing"]["realtime_factor"].get<double>(), 2) << "x** the robot's real time, rendering (640x480 stereo) "
       "and vision in the loop every tick. "
    << m["timing"]["region_frames"] << " frames were rendered as the LED search windows only (the camera's regions of "
       "interest) and " << m["timing"]["whole_rereads"] << " read again whole because the search needed more; the "
       "detections are those of whole frames to the bit.\n";
  o << "- Peak resident memory: " << fmt(m["memory"]["peak_rss_mb"].get<double>(), 1) << " MB.\n\n";
  o << "## What differs from the paper, and why\n\n";
  o << "- Simulation is easier than the real robot: the camera is an ideal pinhole with no lens distortion, the LEDs are "
       "perfect emissive spheres with no blur or blooming, joint encoders are exact, and the target sits exactly where the "
       "hand was at a known joint pair, so the joint error is exact rather than estimated.\n";
  o << "- Ours: the sensory signal of stage 1 is the posture that fixates the LED at that tick: the measured pan and "
       "tilt plus the remaining fixation correction, and the vergence at the LED's range. The paper reads the head while "
       "it tracks; with the head a tick behind a moving hand, that reading lags by up to a few tenths of a degree.";
  if (m["stage1"].contains("he_as_read"))
    o << " Trained on that reading instead (the same ticks, the same sweep) the histogram-equalised network's RMSE is "
      << pair(m["stage1"]["he_as_read"]["rmse_deg"]) << " deg, against " << pair(m["stage1"]["he"]["rmse_deg"])
      << " deg with ours (both tested on the same fixated static poses).";
  o << "\n";
  if (m["stage2"].contains("affine_residual_deg") && m["stage2"]["affine_residual_deg"].contains("map_per_origin")) {
    const auto& a = m["stage2"]["affine_residual_deg"];
    o << "- Stage 2 maps pixel differences to joint changes with one map for every origin, but how a joint change moves "
         "the hand in the image depends on where the arm is (the elbow angle turns the shoulder's lever arm) and how far "
         "the hand is from the head. On our training samples the best single affine map keeps an RMSE of "
      << pair(a["one_map"]) << " deg, one affine map per origin only " << pair(a["map_per_origin"])
      << " deg: most of stage 2's error is this ambiguity of its inputs, not the network. How large it is depends on where "
         "the head stands and how the arm holds its other joints: `eyehand geometry` measures the floor and this network "
         "by exact kinematics for other placements, and on some the floor is far lower (docs/experiments.md, \"Rig geometry\").\n";
  }
  if (m["stage2"].contains("he_conditioned")) {
    const auto& c = m["stage2"]["he_conditioned"];
    o << "- Ours: the same Hebbian network, learning by the same local rule, with the arm's two joint angles at the "
         "origin as two more sensory dimensions (" << c["params"]["sensory_neurons"].dump() << " neurons along "
         "dy, dx_left, dx_right, joint 0, joint 1; histogram-equalised; sigma, eta and C from the same sweep). So it can "
         "learn a different map for each region of the arm's range, which a single map cannot: RMSE "
      << pair(c["rmse_deg"]) << " deg against the paper's network's " << pair(m["stage2"]["he"]["rmse_deg"])
      << " deg, wrong direction " << pair(c["wrong_direction"], 100, 2) << " % against "
      << pair(m["stage2"]["he"]["wrong_direction"], 100, 2) << " %. The reaching runs use the paper's network.\n";
  }
  o << "- The paper does not give sigma, eta or C; they come from the sweep above. Joint 1's random speed is redrawn "
       "once a second in [1, 8] deg/s, joint 0 moves at 5 deg/s (the paper gives neither).\n";
  o << "- Stage 2 runs every tick as in the paper: the network's joint change for the current pixel differences is "
       "added to the measured joints and sent. It stops when the differences have not shrunk for "
    << config.reach.stage2_patience << " ticks, and the arm returns to the best posture seen. The target's image position "
       "is taken when the head has fixated it (the head then stays still).\n";
  return o.str();
}

}  // namespace

void write_reach_trials_csv(const fs::path& file, const std::vector<ReachTrial>& trials_in) {
  std::ostringstream trials;
  trials.precision(10);
  trials << "target0,target1,stage1_0,stage1_1,final0,final1,dy,dx_left,dx_right,stage2_ticks,target_fixated,hand_seen,success\n";
  for (const ReachTrial& t : trials_in)
    trials << t.target_joints[0] << ',' << t.target_joints[1] << ',' << t.stage1_joints[0] << ',' << t.stage1_joints[1]
           << ',' << t.final_joints[0] << ',' << t.final_joints[1] << ',' << t.final_pixels[0] << ','
           << t.final_pixels[1] << ',' << t.final_pixels[2] << ',' << t.stage2_ticks << ',' << t.target_fixated << ','
           << t.hand_seen << ',' << t.success << '\n';
  write_file_atomically(file, trials.str());
}

void write_hebbian_outputs(const HebbianExperimentResult& result, const HebbianExperimentConfig& config,
                           const fs::path& out, const std::string& rig_label) {
  fs::create_directories(out / "figures");
  write_stage_files(result.stage1, out / "stage1");
  if (result.stage1_as_read.size() > 0)
    write_samples_csv(out / "stage1" / "train_as_read_raw.csv", result.stage1_as_read);
  write_stage_files(result.stage2, out / "stage2");
  write_reach_trials_csv(out / "reach" / "trials.csv", result.reach);

  trajectory_figure(result, out / "figures" / "trajectories.png");
  histogram_figure(result.stage1, "Stage 1 sensory signals: histograms and neurons (paper Fig. 3)",
                   out / "figures" / "stage1_histograms.png");
  histogram_figure(result.stage2, "Stage 2 sensory signals: histograms and neurons (paper Fig. 4)",
                   out / "figures" / "stage2_histograms.png");
  actual_vs_generated_figure(result.stage1, "Stage 1: actual against generated joints (paper Fig. 7)", kDegPerRad, "(deg)",
                             out / "figures" / "stage1_actual_vs_generated.png");
  actual_vs_generated_figure(result.stage2, "Stage 2: actual against generated joint changes (paper Fig. 9)", kDegPerRad,
                             "(deg)", out / "figures" / "stage2_actual_vs_generated.png");
  stage2_changes_figure(result.stage2, config.stage2.motion.max_offset, out / "figures" / "stage2_changes.png");
  if (!result.stage2_origins.empty()) stage2_origins_figure(result, out / "figures" / "stage2_per_origin.png");
  if (result.stage2_paper_test.size() > 0) write_samples_csv(out / "stage2" / "paper_test_raw.csv", result.stage2_paper_test);
  reach_figure(result.reach, "Merged reaching: target - hand pixel differences during stage 2",
               out / "figures" / "reach_pixels.png");
  if (!result.reach_damped.empty()) {
    write_reach_trials_csv(out / "reach" / "trials_damped.csv", result.reach_damped);
    reach_figure(result.reach_damped,
                 "Merged reaching, damped step (gain " + fmt(result.reach_gain, 2) + "): target - hand pixel differences",
                 out / "figures" / "reach_pixels_damped.png");
  }

  write_file_atomically(out / "metrics.json", result.metrics.dump(2) + "\n");
  write_file_atomically(out / "report.md", report_text(result, config, rig_label));
  write_completion_manifest(out, "reproduce");  // last: the folder is complete
}

}  // namespace eyehand::protocols
