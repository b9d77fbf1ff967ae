#include "tools/sweep/experiments.h"

#include "tools/protocols/paper_figures.h"

namespace eyehand::sweep {
namespace {

using T = SettingType;
using namespace protocols;  // the papers' figures, kPaper...

SettingSpec quick() { return {"quick", T::boolean, "--quick", "the subcommand's smaller sizes"}; }

// The Hebbian network's shape and its hyper-parameters (a fixed sigma or eta narrows the
// training-data sweep to that value).
std::vector<SettingSpec> hebbian_training_settings() {
  return {quick(),
          {"neurons", T::integer, "--neurons", "neurons per dimension N"},
          {"sigma", T::real, "--sigma", "tuning width, normalised units"},
          {"eta", T::real, "--eta", "learning rate"}};
}

// One metric a joint: column <name>_j<joint><suffix>, pointer <pointer>/<joint>, beside the
// paper's figure for that joint.
void add_per_joint(std::vector<KeyMetric>& list, const std::string& name, const std::string& suffix,
                   const std::string& pointer, const std::string& unit, const double (&paper)[2]) {
  for (int j = 0; j < 2; ++j)
    list.push_back({name + "_j" + std::to_string(j) + suffix, pointer + "/" + std::to_string(j), unit, paper[j]});
}

// The same for metrics of ours, which the paper has no number for.
void add_per_joint(std::vector<KeyMetric>& list, const std::string& name, const std::string& suffix,
                   const std::string& pointer, const std::string& unit) {
  for (int j = 0; j < 2; ++j)
    list.push_back({name + "_j" + std::to_string(j) + suffix, pointer + "/" + std::to_string(j), unit, std::nullopt});
}

// Stage 1 and stage 2 of the first paper, with its numbers (SPEC.md section 4).
std::vector<KeyMetric> stage_metrics() {
  std::vector<KeyMetric> m;
  add_per_joint(m, "stage1_he", "_deg", "/stage1/he/rmse_deg", "deg", kPaperStage1HeRmseDeg);
  add_per_joint(m, "stage1_uniform", "_deg", "/stage1/uniform/rmse_deg", "deg", kPaperStage1UniformRmseDeg);
  add_per_joint(m, "stage2_he", "_deg", "/stage2/he/rmse_deg", "deg", kPaperStage2RmseDeg);
  add_per_joint(m, "stage2_uniform", "_deg", "/stage2/uniform/rmse_deg", "deg", kPaperStage2UniformRmseDeg);
  add_per_joint(m, "stage2_he_wrong", "", "/stage2/he/wrong_direction", "fraction", kPaperStage2WrongDirection);
  add_per_joint(m, "stage2_uniform_wrong", "", "/stage2/uniform/wrong_direction", "fraction",
                kPaperStage2UniformWrongDirection);
  return m;
}

std::vector<KeyMetric> reach_metrics() {
  std::vector<KeyMetric> m;
  add_per_joint(m, "reach", "_deg", "/reach/joint_error_deg", "deg", kPaperReachJointErrorDeg);
  m.push_back({"reach_success_rate", "/reach/success_rate", "fraction", std::nullopt});
  return m;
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
    add_per_joint(e.key_metrics, "stage1_he_as_read", "_deg", "/stage1/he_as_read/rmse_deg", "deg", kPaperStage1HeRmseDeg);
    // The paper's stage-2 HE network scored on its own training samples, as the paper's text
    // defines the wrong-direction ratio.
    add_per_joint(e.key_metrics, "stage2_he_train", "_deg", "/stage2/he/on_training/rmse_deg", "deg", kPaperStage2RmseDeg);
    add_per_joint(e.key_metrics, "stage2_he_train_wrong", "", "/stage2/he/on_training/wrong_direction", "fraction",
                  kPaperStage2WrongDirection);
    // Ours beside the paper's stage 2: the network that also sees the origin's arm posture.
    add_per_joint(e.key_metrics, "stage2_he_conditioned", "_deg", "/stage2/he_conditioned/rmse_deg", "deg");
    add_per_joint(e.key_metrics, "stage2_he_conditioned_wrong", "", "/stage2/he_conditioned/wrong_direction", "fraction");
    e.key_metrics.push_back({"stage2_he_conditioned_cv", "/stage2/he_conditioned/sweep_score", "normalised", std::nullopt});
    // How stage 2's changes spread and the shape of its errors (the wrong-direction readings).
    add_per_joint(e.key_metrics, "stage2_change_median", "_deg", "/stage2/changes/median_abs_deg", "deg");
    add_per_joint(e.key_metrics, "stage2_he_kurtosis", "", "/stage2/he/error_tails/kurtosis", "1");
    add_per_joint(e.key_metrics, "stage2_he_beyond_3rmse", "", "/stage2/he/error_tails/beyond_3_rmse", "fraction");
    add_per_joint(e.key_metrics, "stage2_he_train_kurtosis", "", "/stage2/he/on_training/error_tails/kurtosis", "1");
    add_per_joint(e.key_metrics, "stage2_uniform_train_wrong", "", "/stage2/uniform/on_training/wrong_direction", "fraction",
                  kPaperStage2UniformWrongDirection);
    // Ours beside the paper's loop: reaching with the damped stage-2 step.
    add_per_joint(e.key_metrics, "reach_damped", "_deg", "/reach_damped/joint_error_deg", "deg");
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
      {"mlp", kPaperTable1Mlp.hand.test.mean, kPaperTable1Mlp.pointing.test.mean},
      {"elm", kPaperTable1Elm.hand.test.mean, kPaperTable1Elm.pointing.test.mean},
      {"src", kPaperTable1Src.hand.test.mean, kPaperTable1Src.pointing.test.mean},
      {"hebbian", {}, {}}};
  for (const auto& l : learners) {
    const std::string n = l.name;
    pointing.push_back({n + "_hand_cm", "/table1/" + n + "/test/hand/mean", "cm", l.hand});
    pointing.push_back({n + "_pointing_cm", "/table1/" + n + "/test/pointing/mean", "cm", l.point});
  }
  // Table 2's depth row: pixels -> ball against the teacher's ball (the paper's) and
  // against the true ball, and the teacher's own triangulation error.
  pointing.push_back({"pixels_ball_cm", "/table2/pixels/ball/test/mean", "cm", kPaperTable2PixelsBall.test.mean});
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
