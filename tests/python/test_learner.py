# The Hebbian network on NumPy arrays: learns a known map, saves and loads, names bad input.
import numpy as np
import pytest

import eyehand


def samples(n, seed):
    rng = np.random.default_rng(seed)
    motor = rng.uniform(0.0, 1.0, (n, 2))
    sensory = np.column_stack([motor[:, 0] + 0.5 * motor[:, 1], motor[:, 1] - 0.3 * motor[:, 0], motor.sum(1)])
    return sensory, motor


def test_learns_a_linear_map_better_than_the_mean():
    sensory, motor = samples(3000, 1)
    net = eyehand.HebbianNetwork(sensory, motor, seed=2)
    net.train(sensory, motor)
    assert net.updates == 3000
    test_s, test_m = samples(200, 9)
    learned = np.sqrt(np.mean((net.predict(test_s) - test_m) ** 2))
    mean_only = np.sqrt(np.mean((test_m - motor.mean(0)) ** 2))
    assert learned < 0.3 * mean_only


def test_save_load_round_trip(tmp_path):
    sensory, motor = samples(500, 3)
    net = eyehand.HebbianNetwork(sensory, motor, seed=4)
    net.train(sensory, motor)
    path = tmp_path / "net.ehn"
    net.save(str(path))
    again = eyehand.HebbianNetwork.load(str(path))
    np.testing.assert_array_equal(again.weights, net.weights)
    np.testing.assert_array_equal(again.predict(sensory[:20]), net.predict(sensory[:20]))


def test_same_seed_same_weights_other_seed_other_weights():
    sensory, motor = samples(200, 5)
    a, b, c = (eyehand.HebbianNetwork(sensory, motor, seed=s) for s in (1, 1, 2))
    np.testing.assert_array_equal(a.weights, b.weights)
    assert not np.array_equal(a.weights, c.weights)


def test_errors_carry_the_library_message(tmp_path):
    bad = tmp_path / "garbage.ehn"
    bad.write_text("not a network\n")
    with pytest.raises(Exception, match="garbage.ehn"):
        eyehand.HebbianNetwork.load(str(bad))
    sensory, motor = samples(50, 6)
    with pytest.raises(ValueError, match="sensory_allocation|allocation"):
        eyehand.HebbianNetwork(sensory, motor, sensory_allocation="sideways")
    net = eyehand.HebbianNetwork(sensory, motor)
    with pytest.raises(ValueError):
        net.predict(np.zeros((3, 5)))


def test_a_broken_learner_invariant_is_a_python_exception():
    # The learner throws eyehand::learner::InvariantViolation instead of aborting the
    # interpreter; the module gives it a name of its own that `except RuntimeError` catches.
    assert issubclass(eyehand.InvariantError, RuntimeError)
    assert eyehand.InvariantError is not RuntimeError
