// The pointing paper's learning experiments (SPEC 5) on a collected data set: MLP, ELM and
// static reservoir from the ball's pixel coordinates to the 7 joints, each trained from
// `restarts` seeds with the best on the training set kept (Table 1); the two-stage
// Hebbian network as a fourth column; the reservoir on other input/output pairs (Table 2).
// Errors are in centimetres at this interface (the tables' unit), metres inside.
#pragma once

#include "learner/elm.h"
#include "learner/hebbian_network.h"
#include "learner/mlp.h"
#include "learner/static_reservoir.h"
#include "tools/protocols/metrics.h"
#include "tools/protocols/pointing_data.h"
#include "tools/protocols/pointing_teacher.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace eyehand::protocols {

struct PointingExperimentConfig {
  int restarts = 50;       // the paper's 50
  std::uint64_t seed = 1;  // restart i of every learner uses learner::restart_seed(seed + k, i)
  learner::MlpConfig mlp;  // library defaults = SPEC 5 settings
  learner::ElmConfig elm;
  learner::StaticReservoirConfig src;
  // The Hebbian column: seven 3 -> 1 networks (one per joint) from the fixating head posture
  // (pan, tilt, vergence). sigma, epochs and read-out are chosen on a validation split of the
  // training set (the last `hebbian_validation` training rows), then the network is retrained
  // on the whole training set.
  learner::HebbianConfig hebbian;
  std::vector<double> hebbian_sigmas{0.035, 0.05, 0.07, 0.1, 0.15};
  std::vector<int> hebbian_epochs{1, 5, 20};
  int hebbian_validation = 80;
  bool progress = true;

  static PointingExperimentConfig full();   // 50 restarts
  static PointingExperimentConfig quick();  // 5 restarts
  // Throws std::invalid_argument naming the bad field and value.
  void validate() const;
};

// Mean and population variance (cm, cm^2) of one error on one split.
struct SplitError {
  MeanVar train, test;
};

// One learner on one task.
struct TaskRun {
  std::string learner;  // "mlp", "elm", "src", "hebbian"
  std::string input;    // "pixels", "coords", "fixation"
  std::string output;   // "joints", "hand", "ball"
  SplitError error;     // hand position error (joints, hand outputs) or ball error (ball output), cm
  SplitError pointing;  // pointing accuracy, cm (joints and hand outputs only)
  // Over restarts: each restart's mean test error (cm), the training score that chose the best.
  std::vector<double> restart_test_error, restart_test_pointing, restart_train_error;
  int best_restart = 0;
  Eigen::MatrixXd train_output, test_output;  // the best restart's predictions (raw units)
  double seconds = 0;                          // wall time of all restarts
  nlohmann::ordered_json notes;                // learner-specific facts (epochs, settling, grid)
};

struct PointingResults {
  std::map<std::string, TaskRun> table1;  // "mlp", "elm", "src", "hebbian": pixels -> joints
  std::map<std::string, TaskRun> table2;  // "pixels.joints", "pixels.hand", "pixels.ball", "coords.joints", "coords.hand"
  nlohmann::ordered_json metrics;         // what metrics.json holds
};

// Per-sample errors (m) of predicted outputs against the data set's rows:
// joints (N x 7): |FK(predicted) - FK(teacher joints)|; hand (N x 3): |predicted - hand|;
// ball (N x 3): |predicted - triangulated ball|. Pointing (joints and hand outputs): the
// distance between the true ball's projections onto the teacher's ray (shoulder through
// FK(teacher joints), resp. the recorded hand) and onto the predicted one.
struct SampleErrors {
  Eigen::VectorXd error, pointing;  // pointing empty for the ball output
};
SampleErrors pointing_task_errors(const std::string& output, const Eigen::MatrixXd& predicted,
                                  const PointingDataset& data, const std::vector<int>& rows,
                                  const PointingTeacher& teacher);

// Inputs and targets of a task for the given rows. input: "pixels" (i_L, j_L, i_R, j_R),
// "coords" (triangulated ball), "fixation" (pan, tilt, vergence); output: "joints", "hand",
// "ball". Throws std::invalid_argument naming an unknown name.
Eigen::MatrixXd pointing_inputs(const std::string& input, const PointingDataset& data, const std::vector<int>& rows);
Eigen::MatrixXd pointing_targets(const std::string& output, const PointingDataset& data, const std::vector<int>& rows);

// Runs Table 1 and Table 2. Throws std::invalid_argument for a bad config or a data set
// with too few training samples; exceptions from the learners propagate.
PointingResults run_pointing_experiment(const PointingDataset& data, const PointingTeacher& teacher,
                                        const PointingExperimentConfig& config);

}  // namespace eyehand::protocols
