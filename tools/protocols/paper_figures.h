// Every figure of both papers, in one place, so that every report, sweep and verdict
// measures against the same numbers (SPEC sections 4 and 5 list them too).
#pragma once

namespace eyehand::protocols {

// The first paper: the two-stage Hebbian hand-eye network on the real robot. Pairs are
// (joint 0, joint 1); errors are the "Error:" its figures print, in degrees, which SPEC
// section 4 reads as RMSE; wrong directions are fractions.

// Fig. 7: stage 1 with histogram-equalised (HE) neurons.
inline constexpr double kPaperStage1HeRmseDeg[2] = {2.8903, 2.8301};
// Fig. 8: stage 1 with uniformly spaced neurons.
inline constexpr double kPaperStage1UniformRmseDeg[2] = {4.1514, 3.4948};
// Fig. 9: stage 2 with HE neurons.
inline constexpr double kPaperStage2RmseDeg[2] = {0.85109, 1.1784};
// Each is a whole number of wrong directions out of 4548 samples (49 and 70; uniform
// neurons' 117 and 218): the paper scored its training set, as its definition ("over
// total number of training set") says.
inline constexpr double kPaperStage2WrongDirection[2] = {0.010774, 0.015391};
inline constexpr int kPaperStage2ScoredSamples = 4548;
// Section V: 45 origins of 100 weight updates each.
inline constexpr int kPaperStage2TrainingUpdates = 4500;
// Fig. 10: stage 2 with uniformly spaced neurons.
inline constexpr double kPaperStage2UniformRmseDeg[2] = {0.98199, 1.4055};
inline constexpr double kPaperStage2UniformWrongDirection[2] = {0.025726, 0.047933};
// Fig. 13: the merged networks' final joint error when reaching (its "Joint 1" and "Joint 2").
inline constexpr double kPaperReachJointErrorDeg[2] = {0.98394, 0.9408};

// Final target-minus-hand pixel differences when reaching (px): Fig. 11, the first test,
// shows (dy, dx_left) only; Fig. 12, the second, (dy, dx_left, dx_right).
inline constexpr double kPaperReachFirstTestPx[2] = {1.2566, 5.3298};
inline constexpr double kPaperReachSecondTestPx[3] = {2.0054, 10.8464, 10.8464};

// The second paper: pointing without depth on the iCub. Mean and population variance over
// samples, cm and cm^2.
struct PaperMeanVar {
  double mean, var;
};
struct PaperSplits {
  PaperMeanVar train, test;
};

// Tab. 1: pixels -> 7 joints, per learner: hand position error and pointing accuracy.
struct PaperPointingLearner {
  PaperSplits hand, pointing;
};
inline constexpr PaperPointingLearner kPaperTable1Mlp{{{2.5367, 2.5752}, {2.7921, 2.6407}},
                                                      {{7.3904, 20.5445}, {6.9372, 14.0923}}};
inline constexpr PaperPointingLearner kPaperTable1Elm{{{1.7476, 1.6445}, {2.1096, 2.3962}},
                                                      {{6.3959, 18.0396}, {5.9311, 8.0128}}};
inline constexpr PaperPointingLearner kPaperTable1Src{{{1.5409, 1.4692}, {1.9800, 2.4007}},
                                                      {{5.9961, 16.4145}, {5.8982, 8.9411}}};

// Tab. 2: the reservoir (SRC) on other mappings, input -> output; joints and hand scored by
// the hand position error, the ball by its distance to the recorded ball.
inline constexpr PaperSplits kPaperTable2PixelsJoints{{1.5409, 1.4692}, {1.98, 2.4007}};
inline constexpr PaperSplits kPaperTable2PixelsHand{{1.592, 1.3945}, {2.0171, 2.1365}};
inline constexpr PaperSplits kPaperTable2PixelsBall{{11.1818, 50.4705}, {14.0733, 68.1853}};
inline constexpr PaperSplits kPaperTable2CoordsJoints{{0.73254, 0.28297}, {0.89349, 0.46479}};
inline constexpr PaperSplits kPaperTable2CoordsHand{{0.55604, 0.12806}, {0.73071, 0.21302}};

}  // namespace eyehand::protocols
