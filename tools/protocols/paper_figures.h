// The first paper's stage-2 figures (histogram equalisation, real robot), which reports and
// the geometry search measure against.
#pragma once

namespace eyehand::protocols {

inline constexpr double kPaperStage2RmseDeg[2] = {0.85109, 1.1784};
// Each is a whole number of wrong directions out of 4548 samples (49 and 70; uniform
// neurons' 2.5726 / 4.7933 % are 117 and 218): the paper scored its training set, as its
// definition ("over total number of training set") says.
inline constexpr double kPaperStage2WrongDirection[2] = {0.010774, 0.015391};
inline constexpr int kPaperStage2ScoredSamples = 4548;

}  // namespace eyehand::protocols
