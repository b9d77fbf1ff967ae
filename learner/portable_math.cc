#include "learner/portable_math.h"

#include <sleef.h>

namespace eyehand::learner {

double portable_exp(double x) { return Sleef_cinz_expd1_u10purec(x); }
double portable_log(double x) { return Sleef_cinz_logd1_u10purec(x); }

}  // namespace eyehand::learner
