#include "tools/sweep/experiments.h"

namespace eyehand::sweep {
namespace {

using T = SettingType;

SettingSpec quick() { return {"quick", T::boolean, "--quick", "the subcommand's smaller sizes"}; }

// The Hebbian network's shape and its hyper-parameters (a fixed sigma or eta narrows the
// training-data sweep to that value).
std::vector<SettingSpec> hebbian_training_settings() {
  return {quick(),
          {"neurons", T::integer, "--neurons", "neurons per dimension N"},
          {"sigma", T::real, "--sigma", "tuning width, normalised units"},
          {"eta", T::real, "--eta", "learning rate"}};
}

// Stage 1 and stage 2 of the first paper, with its numbers (SPEC.md section 4).
std::vector<KeyMetric> stage_metrics() {
  auto p = [](double v) { return std::optional<double>(v); };
  return {
      {"stage1_he_j0_deg", "/stage1/he/rmse_deg/0", "deg", p(2.8903)},
      {"stage1_he_j1_deg", "/stage1/he/rmse_deg/1", "deg", p(2.8301)},
      {"stage1_uniform_j0_deg", "/stage1/uniform/rmse_deg/0", "deg", p(4.1514)},
      {"stage1_uniform_j1_deg", "/stage1/uniform/rmse_deg/1", "deg", p(3.4948)},
      {"stage2_he_j0_deg", "/stage2/he/rmse_deg/0", "deg", p(0.85109)},
      {"stage2_he_j1_deg", "/stage2/he/rmse_deg/1", "deg", p(1.1784)},
      {"stage2_uniform_j0_deg", "/stage2/uniform/rmse_deg/0", "deg", p(0.98199)},
      {"stage2_uniform_j1_deg", "/stage2/uniform/rmse_deg/1", "deg", p(1.4055)},
      {"stage2_he_wrong_j0", "/stage2/he/wrong_direction/0", "fraction", p(0.010774)},
      {"stage2_he_wrong_j1", "/stage2/he/wrong_direction/1", "fraction", p(0.015391)},
      {"stage2_uniform_wrong_j0", "/stage2/uniform/wrong_direction/0", "fraction", p(0.025726)},
      {"stage2_uniform_wrong_j1", "/stage2/uniform/wrong_direction/1", "fraction", p(0.047933)},
  };
}

std::vector<KeyMetric> reach_metrics() {
  return {{"reach_j0_deg", "/reach/joint_error_deg/0", "deg", 0.98394},
          {"reach_j1_deg", "/reach/joint_error_deg/1", "deg", 0.9408},
          {"reach_success_rate", "/reach/success_rate", "fraction", std::nullopt}};
}

const std::vector<std::pair<std::string, std::string>> kHeVsUniform = {
    {"stage1_he_j0_deg", "stage1_uniform_j0_deg"},
    {"stage1_he_j1_deg", "stage1_uniform_j1_deg"},
    {"stage2_he_j0_deg", "stage2_uniform_j0_deg"},
    {"stage2_he_j1_deg", "stage2_uniform_j1_deg"}};

std::vector<ExperimentSpec> make_experiments() {
  std::vector<ExperimentSpec> list;
  {
    ExperimentSpec e{"reproduce", {"reproduce"}, hebbian_training_settings(), {}, "metrics.json", stage_metrics(), kHeVsUniform};
    e.settings.push_back({"context_neurons", T::integer, "--context-neurons",
                          "neurons along each arm joint of stage 2 seeing the origin's posture (ours; 0: off)"});
    for (auto& m : reach_metrics()) e.key_metrics.push_back(m);
    // Stage 1 trained on the head as read while it tracks (the paper's reading).
    e.key_metrics.push_back({"stage1_he_as_read_j0_deg", "/stage1/he_as_read/rmse_deg/0", "deg", 2.8903});
    e.key_metrics.push_back({"stage1_he_as_read_j1_deg", "/stage1/he_as_read/rmse_deg/1", "deg", 2.8301});
    // The paper's stage-2 HE network scored on its own training samples, as the paper's text
    // defines the wrong-direction ratio.
    e.key_metrics.push_back({"stage2_he_train_j0_deg", "/stage2/he/on_training/rmse_deg/0", "deg", 0.85109});
    e.key_metrics.push_back({"stage2_he_train_j1_deg", "/stage2/he/on_training/rmse_deg/1", "deg", 1.1784});
    e.key_metrics.push_back({"stage2_he_train_wrong_j0", "/stage2/he/on_training/wrong_direction/0", "fraction", 0.010774});
    e.key_metrics.push_back({"stage2_he_train_wrong_j1", "/stage2/he/on_training/wrong_direction/1", "fraction", 0.015391});
    // Ours beside the paper's stage 2: the network that also sees the origin's arm posture.
    e.key_metrics.push_back({"stage2_he_conditioned_j0_deg", "/stage2/he_conditioned/rmse_deg/0", "deg", std::nullopt});
    e.key_metrics.push_back({"stage2_he_conditioned_j1_deg", "/stage2/he_conditioned/rmse_deg/1", "deg", std::nullopt});
    e.key_metrics.push_back({"stage2_he_conditioned_wrong_j0", "/stage2/he_conditioned/wrong_direction/0", "fraction", std::nullopt});
    e.key_metrics.push_back({"stage2_he_conditioned_wrong_j1", "/stage2/he_conditioned/wrong_direction/1", "fraction", std::nullopt});
    e.key_metrics.push_back({"stage2_he_conditioned_cv", "/stage2/he_conditioned/sweep_score", "normalised", std::nullopt});
    // How stage 2's changes spread and the shape of its errors (the wrong-direction readings).
    e.key_metrics.push_back({"stage2_change_median_j0_deg", "/stage2/changes/median_abs_deg/0", "deg", std::nullopt});
    e.key_metrics.push_back({"stage2_change_median_j1_deg", "/stage2/changes/median_abs_deg/1", "deg", std::nullopt});
    e.key_metrics.push_back({"stage2_he_kurtosis_j0", "/stage2/he/error_tails/kurtosis/0", "1", std::nullopt});
    e.key_metrics.push_back({"stage2_he_kurtosis_j1", "/stage2/he/error_tails/kurtosis/1", "1", std::nullopt});
    e.key_metrics.push_back({"stage2_he_beyond_3rmse_j0", "/stage2/he/error_tails/beyond_3_rmse/0", "fraction", std::nullopt});
    e.key_metrics.push_back({"stage2_he_beyond_3rmse_j1", "/stage2/he/error_tails/beyond_3_rmse/1", "fraction", std::nullopt});
    e.key_metrics.push_back({"stage2_he_train_kurtosis_j0", "/stage2/he/on_training/error_tails/kurtosis/0", "1", std::nullopt});
    e.key_metrics.push_back({"stage2_he_train_kurtosis_j1", "/stage2/he/on_training/error_tails/kurtosis/1", "1", std::nullopt});
    e.key_metrics.push_back({"stage2_uniform_train_wrong_j0", "/stage2/uniform/on_training/wrong_direction/0", "fraction", 0.025726});
    e.key_metrics.push_back({"stage2_uniform_train_wrong_j1", "/stage2/uniform/on_training/wrong_direction/1", "fraction", 0.047933});
    // Ours beside the paper's loop: reaching with the damped stage-2 step.
    e.key_metrics.push_back({"reach_damped_j0_deg", "/reach_damped/joint_error_deg/0", "deg", std::nullopt});
    e.key_metrics.push_back({"reach_damped_j1_deg", "/reach_damped/joint_error_deg/1", "deg", std::nullopt});
    e.key_metrics.push_back({"reach_damped_success_rate", "/reach_damped/success_rate", "fraction", std::nullopt});
    list.push_back(e);
  }
  list.push_back({"train", {"train"}, hebbian_training_settings(), {}, "", {}, {}});
  list.push_back({"evaluate",
                  {"evaluate"},
                  {quick(), {"networks", T::path, "--networks", "folder written by eyehand train"}},
                  {"networks"},
                  "evaluation.json",
                  stage_metrics(),
                  kHeVsUniform});
  list.push_back({"reach",
                  {"reach"},
                  {quick(),
                   {"networks", T::path, "--networks", "folder written by eyehand train"},
                   {"tests", T::integer, "--tests", "number of targets"}},
                  {"networks"},
                  "reach.json",
                  reach_metrics(),
                  {}});
  std::vector<KeyMetric> pointing;
  const struct { const char* name; std::optional<double> hand, point; } learners[] = {
      {"mlp", 2.7921, 6.9372}, {"elm", 2.1096, 5.9311}, {"src", 1.9800, 5.8982}, {"hebbian", {}, {}}};
  for (const auto& l : learners) {
    const std::string n = l.name;
    pointing.push_back({n + "_hand_cm", "/table1/" + n + "/test/hand/mean", "cm", l.hand});
    pointing.push_back({n + "_pointing_cm", "/table1/" + n + "/test/pointing/mean", "cm", l.point});
  }
  // Table 2's depth row: pixels -> ball against the teacher's ball (the paper's 14.07 cm) and
  // against the true ball, and the teacher's own triangulation error.
  pointing.push_back({"pixels_ball_cm", "/table2/pixels/ball/test/mean", "cm", 14.0733});
  pointing.push_back({"pixels_ball_vs_true_cm", "/depth/test/pixels_ball_vs_true_cm", "cm", {}});
  pointing.push_back({"triangulation_vs_true_cm", "/depth/test/triangulation_vs_true_cm", "cm", {}});
  // How far each learner's kept network owes its place to the restart drawn: the standard
  // deviation of the test errors over its restarts.
  for (const char* n : {"mlp", "elm", "src", "hebbian"}) {
    const std::string over = std::string("/over_restarts/table1/") + n;
    pointing.push_back({std::string(n) + "_hand_restart_sd_cm", over + "/test_error_std_cm", "cm", {}});
    pointing.push_back({std::string(n) + "_pointing_restart_sd_cm", over + "/test_pointing_std_cm", "cm", {}});
  }
  list.push_back({"pointing reproduce",
                  {"pointing", "reproduce"},
                  {{"quick", T::boolean, "--quick", "5 restarts per learner"},
                   {"restarts", T::integer, "--restarts", "restarts per learner"},
                   {"data", T::path, "--data", "a data set written by eyehand pointing collect"},
                   {"samples", T::integer, "--samples", "balls collected (without data)"},
                   {"fixate_each", T::boolean, "--fixate-each", "the head fixates every ball"},
                   {"detection_noise", T::real, "--detection-noise", "detection error of the ball's pixels (px)"},
                   {"teacher_own_detection", T::boolean, "--teacher-own-detection",
                    "the teacher triangulates a detection of its own"}},
                  {},
                  "metrics.json",
                  pointing,
                  {}});
  return list;
}

}  // namespace

const SettingSpec* ExperimentSpec::setting(const std::string& n) const {
  for (const auto& s : settings)
    if (s.name == n) return &s;
  return nullptr;
}

const std::vector<ExperimentSpec>& experiments() {
  static const std::vector<ExperimentSpec> list = make_experiments();
  return list;
}

const ExperimentSpec* find_experiment(const std::string& name) {
  for (const auto& e : experiments())
    if (e.name == name) return &e;
  return nullptr;
}

std::string experiment_names() {
  std::string s;
  for (const auto& e : experiments()) s += (s.empty() ? "" : ", ") + e.name;
  return s;
}

const char* type_name(SettingType type) {
  switch (type) {
    case T::boolean: return "a boolean (true/false)";
    case T::integer: return "an integer";
    case T::real: return "a number";
    case T::path: return "a path";
  }
  return "?";
}

}  // namespace eyehand::sweep
