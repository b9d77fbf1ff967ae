// eyehand.HebbianNetwork: the two-stage paper's network, trained and recalled on NumPy
// arrays (rows = samples, raw units), saved and loaded in the eyehand-hebbian format.
#include "learner/hebbian_io.h"
#include "learner/hebbian_network.h"
#include "tools/python/bindings.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace py = pybind11;

namespace eyehand::python {
namespace {

learner::HebbianNetwork build(const Eigen::MatrixXd& sensory, const Eigen::MatrixXd& motor, int neurons_per_dim,
                              double sigma, double eta, double training_weight, const std::string& sensory_allocation,
                              std::uint64_t seed, int epochs, std::optional<Eigen::VectorXd> motor_min,
                              std::optional<Eigen::VectorXd> motor_max) {
  learner::HebbianConfig config;
  config.neurons_per_dim = neurons_per_dim;
  config.sigma = sigma;
  config.eta = eta;
  config.training_weight = training_weight;
  config.sensory_allocation = learner::allocation_from_string(sensory_allocation);
  config.seed = seed;
  config.epochs = epochs;
  std::optional<learner::LinearScaler> motor_scaler;
  if (motor_min.has_value() != motor_max.has_value()) {
    throw std::invalid_argument("HebbianNetwork: give both motor_min and motor_max, or neither");
  }
  if (motor_min) motor_scaler = learner::LinearScaler::from_range(*motor_min, *motor_max);
  return learner::HebbianNetwork(learner::NetworkShape::fit(config, sensory, motor, motor_scaler));
}

}  // namespace

void bind_learner(py::module_& m) {
  const learner::HebbianConfig defaults;
  py::class_<learner::HebbianNetwork>(m, "HebbianNetwork",
                                      "Hebbian network with population codes (sensory rows -> motor rows)")
      .def(py::init(&build), py::arg("sensory"), py::arg("motor"), py::arg("neurons_per_dim") = defaults.neurons_per_dim,
           py::arg("sigma") = defaults.sigma, py::arg("eta") = defaults.eta,
           py::arg("training_weight") = defaults.training_weight,
           py::arg("sensory_allocation") = learner::to_string(defaults.sensory_allocation),
           py::arg("seed") = defaults.seed, py::arg("epochs") = defaults.epochs, py::arg("motor_min") = py::none(),
           py::arg("motor_max") = py::none(),
           "Builds the shape (scalers, neuron centres) from training samples; weights random from `seed`")
      .def("train", [](learner::HebbianNetwork& n, const Eigen::MatrixXd& s, const Eigen::MatrixXd& mo) { n.train(s, mo); },
           py::arg("sensory"), py::arg("motor"), "One update per row, in row order, `epochs` times")
      .def("predict", &learner::HebbianNetwork::predict_rows, py::arg("sensory"), "Recall: rows of raw motor values")
      .def_property_readonly("updates", &learner::HebbianNetwork::updates)
      .def_property_readonly("weights", [](const learner::HebbianNetwork& n) { return n.weights().dense(); })
      .def("save", [](const learner::HebbianNetwork& n, const std::string& path) { learner::save_hebbian(n, path); },
           py::arg("path"))
      .def_static("load", &learner::load_hebbian, py::arg("path"), "Reads a saved network; errors name the file");
}

}  // namespace eyehand::python
