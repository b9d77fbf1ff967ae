#include "tools/protocols/pointing_experiment.h"

#include "learner/restarts.h"
#include "tools/protocols/pointing_geometry.h"
#include "tools/protocols/progress.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace eyehand::protocols {

namespace {

constexpr double kCm = 100.0;

MeanVar in_cm(const Eigen::VectorXd& metres) {
  MeanVar mv = mean_var(metres);
  return {mv.mean * kCm, mv.var * kCm * kCm};
}

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

nlohmann::ordered_json mean_var_json(const MeanVar& mv) { return {{"mean", mv.mean}, {"var", mv.var}}; }

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}

double sample_std(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  const double m = mean_of(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

// Trains a Regressor task with restarts, choosing the restart with the lowest mean
// training error of the task's own measure.
TaskRun run_regressor_task(const learner::RegressorFactory& factory, const std::string& learner_name,
                           const std::string& input, const std::string& output, const PointingDataset& data,
                           const PointingTeacher& teacher, int restarts, std::uint64_t base_seed, ProgressBar* bar,
                           std::int64_t* done) {
  const std::vector<int> train = data.train_rows(), test = data.test_rows();
  const Eigen::MatrixXd x_train = pointing_inputs(input, data, train), x_test = pointing_inputs(input, data, test);
  const Eigen::MatrixXd y_train = pointing_targets(output, data, train);
  TaskRun run;
  run.learner = learner_name;
  run.input = input;
  run.output = output;
  const double start = now_s();
  learner::TrainingScore score = [&](const learner::Regressor& model, const Eigen::MatrixXd& x, const Eigen::MatrixXd&) {
    return pointing_task_errors(output, model.predict(x), data, train, teacher).error.mean();
  };
  learner::RestartObserver observer = [&](int, std::uint64_t, const learner::Regressor& model, double train_score) {
    const SampleErrors e = pointing_task_errors(output, model.predict(x_test), data, test, teacher);
    run.restart_test_error.push_back(e.error.mean() * kCm);
    run.restart_test_pointing.push_back(e.pointing.size() ? e.pointing.mean() * kCm : 0.0);
    run.restart_train_error.push_back(train_score * kCm);
    if (bar) bar->update(++*done, learner_name + " " + input + "->" + output);
  };
  learner::RestartConfig rc;
  rc.restarts = restarts;
  rc.base_seed = base_seed;
  learner::RestartResult result = learner::train_with_restarts(factory, x_train, y_train, rc, score, observer);
  run.seconds = now_s() - start;
  run.best_restart = result.summary.best_index;
  run.train_output = result.best->predict(x_train);
  run.test_output = result.best->predict(x_test);
  const SampleErrors tr = pointing_task_errors(output, run.train_output, data, train, teacher);
  const SampleErrors te = pointing_task_errors(output, run.test_output, data, test, teacher);
  run.error = {in_cm(tr.error), in_cm(te.error)};
  if (tr.pointing.size()) run.pointing = {in_cm(tr.pointing), in_cm(te.pointing)};
  run.notes["best_seed"] = result.summary.seeds[result.summary.best_index];
  run.notes["non_finite_restarts"] = result.summary.non_finite;
  if (const auto* mlp = dynamic_cast<const learner::Mlp*>(result.best.get())) {
    run.notes["epochs"] = mlp->training_summary().epochs;
    run.notes["stabilised"] = mlp->training_summary().stabilised;
    run.notes["diverged"] = mlp->training_summary().diverged;
  }
  if (const auto* src = dynamic_cast<const learner::StaticReservoir*>(result.best.get())) {
    const learner::SettleStats& s = src->training_settle_stats();
    run.notes["settle_mean_iterations"] = s.mean_iterations;
    run.notes["settle_not_converged"] = s.not_converged;
    run.notes["spectral_radius"] = src->measured_spectral_radius();
  }
  return run;
}

// Seven 3 -> 1 Hebbian networks, one per joint, trained on the same rows.
struct HebbianSeven {
  std::vector<learner::HebbianNetwork> nets;
  Eigen::MatrixXd predict(const Eigen::MatrixXd& sensory) const {
    Eigen::MatrixXd out(sensory.rows(), static_cast<Eigen::Index>(nets.size()));
    for (std::size_t j = 0; j < nets.size(); ++j) out.col(static_cast<Eigen::Index>(j)) = nets[j].predict_rows(sensory).col(0);
    return out;
  }
};

HebbianSeven fit_seven(const learner::HebbianConfig& config, const Eigen::MatrixXd& sensory, const Eigen::MatrixXd& joints) {
  HebbianSeven h;
  for (Eigen::Index j = 0; j < joints.cols(); ++j) {
    learner::HebbianConfig c = config;
    c.seed = learner::restart_seed(config.seed, static_cast<int>(j));
    h.nets.push_back(learner::fit_hebbian(c, sensory, joints.col(j)));
  }
  return h;
}

TaskRun run_hebbian_task(const PointingDataset& data, const PointingTeacher& teacher, const PointingExperimentConfig& config,
                         ProgressBar* bar, std::int64_t* done) {
  const std::vector<int> train = data.train_rows(), test = data.test_rows();
  TaskRun run;
  run.learner = "hebbian";
  run.input = "fixation";
  run.output = "joints";
  const double start = now_s();
  // Choose sigma, epochs and read-out on a validation split of the training rows.
  const int n_val = std::min<int>(config.hebbian_validation, static_cast<int>(train.size()) / 2);
  const std::vector<int> fit_rows(train.begin(), train.end() - n_val), val_rows(train.end() - n_val, train.end());
  const Eigen::MatrixXd s_fit = pointing_inputs("fixation", data, fit_rows), s_val = pointing_inputs("fixation", data, val_rows);
  const Eigen::MatrixXd q_fit = pointing_targets("joints", data, fit_rows);
  learner::HebbianConfig best = config.hebbian;
  double best_error = std::numeric_limits<double>::infinity();
  nlohmann::ordered_json grid = nlohmann::ordered_json::array();
  for (learner::Readout readout : {learner::Readout::population_vector, learner::Readout::local_peak}) {
    for (double sigma : config.hebbian_sigmas) {
      for (int epochs : config.hebbian_epochs) {
        learner::HebbianConfig c = config.hebbian;
        c.sigma = sigma;
        c.epochs = epochs;
        c.readout = readout;
        const HebbianSeven h = fit_seven(c, s_fit, q_fit);
        const double e = pointing_task_errors("joints", h.predict(s_val), data, val_rows, teacher).error.mean() * kCm;
        grid.push_back({{"readout", learner::to_string(readout)}, {"sigma", sigma}, {"epochs", epochs}, {"validation_hand_cm", e}});
        if (e < best_error) {
          best_error = e;
          best = c;
        }
      }
    }
  }
  const Eigen::MatrixXd s_train = pointing_inputs("fixation", data, train), s_test = pointing_inputs("fixation", data, test);
  const Eigen::MatrixXd q_train = pointing_targets("joints", data, train);
  double best_score = std::numeric_limits<double>::infinity();
  for (int r = 0; r < config.restarts; ++r) {
    learner::HebbianConfig c = best;
    c.seed = learner::restart_seed(config.seed + 3, r);
    const HebbianSeven h = fit_seven(c, s_train, q_train);
    const Eigen::MatrixXd p_train = h.predict(s_train), p_test = h.predict(s_test);
    const SampleErrors tr = pointing_task_errors("joints", p_train, data, train, teacher);
    const SampleErrors te = pointing_task_errors("joints", p_test, data, test, teacher);
    run.restart_train_error.push_back(tr.error.mean() * kCm);
    run.restart_test_error.push_back(te.error.mean() * kCm);
    run.restart_test_pointing.push_back(te.pointing.mean() * kCm);
    if (tr.error.mean() < best_score) {
      best_score = tr.error.mean();
      run.best_restart = r;
      run.train_output = p_train;
      run.test_output = p_test;
      run.error = {in_cm(tr.error), in_cm(te.error)};
      run.pointing = {in_cm(tr.pointing), in_cm(te.pointing)};
    }
    if (bar) bar->update(++*done, "hebbian fixation->joints");
  }
  run.seconds = now_s() - start;
  run.notes["layout"] = "seven 3->1 networks (one per joint), N = 10 per dimension: 1000 sensory, 10 motor neurons each";
  run.notes["chosen_sigma"] = best.sigma;
  run.notes["chosen_epochs"] = best.epochs;
  run.notes["chosen_readout"] = learner::to_string(best.readout);
  run.notes["validation_rows"] = n_val;
  run.notes["validation_hand_cm"] = best_error;
  run.notes["grid"] = grid;
  return run;
}

// How far the reservoir's pixels -> ball estimates of the test balls are from the ball it
// was taught (the teacher's triangulation) and from the true ball where it is known, in
// all and in their distance from the head alone (depth); and how far the teacher's
// triangulation itself is from the true ball. cm.
nlohmann::ordered_json depth_metrics(const TaskRun& ball, const PointingDataset& data, const PointingTeacher& teacher) {
  const std::vector<int> test = data.test_rows();
  const Eigen::Vector3d head = teacher.head_centre();
  auto range = [&](const Eigen::RowVectorXd& p) { return (p.transpose() - head).norm(); };
  double depth_tri = 0, all_true = 0, depth_true = 0, tri_true = 0, tri_depth_true = 0;
  for (std::size_t i = 0; i < test.size(); ++i) {
    const Eigen::RowVectorXd predicted = ball.test_output.row(static_cast<Eigen::Index>(i));
    const Eigen::RowVectorXd tri = data.ball_triangulated.row(test[i]);
    depth_tri += std::abs(range(predicted) - range(tri));
    if (!data.has_ball_truth()) continue;
    const Eigen::RowVectorXd truth = data.ball_true.row(test[i]);
    all_true += (predicted - truth).norm();
    depth_true += std::abs(range(predicted) - range(truth));
    tri_true += (tri - truth).norm();
    tri_depth_true += std::abs(range(tri) - range(truth));
  }
  const double k = 100.0 / static_cast<double>(test.size());
  nlohmann::ordered_json j;
  j["pixels_ball_depth_cm"] = depth_tri * k;
  if (data.has_ball_truth()) {
    j["pixels_ball_vs_true_cm"] = all_true * k;
    j["pixels_ball_depth_vs_true_cm"] = depth_true * k;
    j["triangulation_vs_true_cm"] = tri_true * k;
    j["triangulation_depth_vs_true_cm"] = tri_depth_true * k;
  }
  return j;
}

}  // namespace

PointingExperimentConfig PointingExperimentConfig::full() { return {}; }

PointingExperimentConfig PointingExperimentConfig::quick() {
  PointingExperimentConfig c;
  c.restarts = 5;
  return c;
}

void PointingExperimentConfig::validate() const {
  if (restarts < 1) throw std::invalid_argument("pointing experiment: restarts = " + std::to_string(restarts) + " must be >= 1");
  if (hebbian_validation < 1)
    throw std::invalid_argument("pointing experiment: hebbian_validation = " + std::to_string(hebbian_validation) + " must be >= 1");
  if (hebbian_sigmas.empty()) throw std::invalid_argument("pointing experiment: hebbian_sigmas is empty");
  if (hebbian_epochs.empty()) throw std::invalid_argument("pointing experiment: hebbian_epochs is empty");
  mlp.validate();
  elm.validate();
  src.validate();
  hebbian.validate();
}

Eigen::MatrixXd pointing_inputs(const std::string& input, const PointingDataset& data, const std::vector<int>& rows) {
  if (input == "pixels") return select_rows(data.pixels, rows);
  if (input == "coords") return select_rows(data.ball_triangulated, rows);
  if (input == "fixation") return select_rows(data.fixation, rows);
  throw std::invalid_argument("pointing experiment: unknown input '" + input + "' (pixels, coords, fixation)");
}

Eigen::MatrixXd pointing_targets(const std::string& output, const PointingDataset& data, const std::vector<int>& rows) {
  if (output == "joints") return select_rows(data.joints, rows);
  if (output == "hand") return select_rows(data.hand, rows);
  if (output == "ball") return select_rows(data.ball_triangulated, rows);
  throw std::invalid_argument("pointing experiment: unknown output '" + output + "' (joints, hand, ball)");
}

SampleErrors pointing_task_errors(const std::string& output, const Eigen::MatrixXd& predicted, const PointingDataset& data,
                                  const std::vector<int>& rows, const PointingTeacher& teacher) {
  if (predicted.rows() != static_cast<Eigen::Index>(rows.size()))
    throw std::invalid_argument("pointing_task_errors: " + std::to_string(predicted.rows()) + " predictions for " +
                                std::to_string(rows.size()) + " rows");
  SampleErrors e;
  const Eigen::MatrixXd balls = select_rows(data.reference_balls(), rows);
  if (output == "joints") {
    const Eigen::MatrixXd teacher_hand = teacher.hand_positions(select_rows(data.joints, rows));
    const Eigen::MatrixXd hand = teacher.hand_positions(predicted);
    e.error = row_distances(hand, teacher_hand);
    e.pointing = pointing_distances(teacher.shoulder(), teacher_hand, hand, balls);
  } else if (output == "hand") {
    const Eigen::MatrixXd teacher_hand = select_rows(data.hand, rows);
    e.error = row_distances(predicted, teacher_hand);
    e.pointing = pointing_distances(teacher.shoulder(), teacher_hand, predicted, balls);
  } else if (output == "ball") {
    e.error = row_distances(predicted, select_rows(data.ball_triangulated, rows));
  } else {
    throw std::invalid_argument("pointing_task_errors: unknown output '" + output + "'");
  }
  return e;
}

PointingResults run_pointing_experiment(const PointingDataset& data, const PointingTeacher& teacher,
                                        const PointingExperimentConfig& config) {
  config.validate();
  if (data.train_rows().size() < 10 || data.test_rows().empty())
    throw std::invalid_argument("pointing experiment: the data set has " + std::to_string(data.train_rows().size()) +
                                " training and " + std::to_string(data.test_rows().size()) +
                                " test samples (need >= 10 and >= 1)");
  const int k = config.restarts;
  const std::int64_t total = 3LL * k + k + 4LL * k;
  ProgressBar bar("pointing: training", total);
  ProgressBar* b = config.progress ? &bar : nullptr;
  std::int64_t done = 0;
  PointingResults r;
  using learner::factory_for;
  r.table1["mlp"] = run_regressor_task(factory_for<learner::Mlp>(config.mlp), "mlp", "pixels", "joints", data, teacher, k,
                                       config.seed, b, &done);
  r.table1["elm"] = run_regressor_task(factory_for<learner::Elm>(config.elm), "elm", "pixels", "joints", data, teacher, k,
                                       config.seed + 1, b, &done);
  const auto src = factory_for<learner::StaticReservoir>(config.src);
  r.table1["src"] = run_regressor_task(src, "src", "pixels", "joints", data, teacher, k, config.seed + 2, b, &done);
  r.table1["hebbian"] = run_hebbian_task(data, teacher, config, b, &done);
  r.table2["pixels.joints"] = r.table1["src"];
  r.table2["pixels.hand"] = run_regressor_task(src, "src", "pixels", "hand", data, teacher, k, config.seed + 2, b, &done);
  r.table2["pixels.ball"] = run_regressor_task(src, "src", "pixels", "ball", data, teacher, k, config.seed + 2, b, &done);
  r.table2["coords.joints"] = run_regressor_task(src, "src", "coords", "joints", data, teacher, k, config.seed + 2, b, &done);
  r.table2["coords.hand"] = run_regressor_task(src, "src", "coords", "hand", data, teacher, k, config.seed + 2, b, &done);
  if (b) bar.finish();

  nlohmann::ordered_json& m = r.metrics;
  for (const char* name : {"mlp", "elm", "src", "hebbian"}) {
    const TaskRun& t = r.table1.at(name);
    m["table1"][name]["train"]["hand"] = mean_var_json(t.error.train);
    m["table1"][name]["train"]["pointing"] = mean_var_json(t.pointing.train);
    m["table1"][name]["test"]["hand"] = mean_var_json(t.error.test);
    m["table1"][name]["test"]["pointing"] = mean_var_json(t.pointing.test);
  }
  for (const auto& [key, t] : r.table2) {
    m["table2"][t.input][t.output]["train"] = mean_var_json(t.error.train);
    m["table2"][t.input][t.output]["test"] = mean_var_json(t.error.test);
  }
  m["depth"]["test"] = depth_metrics(r.table2.at("pixels.ball"), data, teacher);
  // Beyond the required keys: spread over restarts and what each learner did.
  auto restarts_json = [](const TaskRun& t) {
    nlohmann::ordered_json j;
    j["restarts"] = t.restart_test_error.size();
    j["best_restart"] = t.best_restart;
    j["test_error_mean_cm"] = mean_of(t.restart_test_error);
    j["test_error_std_cm"] = sample_std(t.restart_test_error);
    j["test_pointing_mean_cm"] = mean_of(t.restart_test_pointing);
    j["test_pointing_std_cm"] = sample_std(t.restart_test_pointing);
    j["train_error_mean_cm"] = mean_of(t.restart_train_error);
    j["train_error_std_cm"] = sample_std(t.restart_train_error);
    j["seconds"] = t.seconds;
    j["notes"] = t.notes;
    return j;
  };
  for (const auto& [name, t] : r.table1) m["over_restarts"]["table1"][name] = restarts_json(t);
  for (const auto& [key, t] : r.table2) m["over_restarts"]["table2"][key] = restarts_json(t);
  for (const auto& [key, t] : r.table2)
    if (t.output == "hand") {
      m["table2_pointing"][t.input]["hand"]["train"] = mean_var_json(t.pointing.train);
      m["table2_pointing"][t.input]["hand"]["test"] = mean_var_json(t.pointing.test);
    }
  return r;
}

}  // namespace eyehand::protocols
