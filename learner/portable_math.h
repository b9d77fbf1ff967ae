// exp and log that give the same bits on every x86-64 CPU. The C library's std::exp picks an
// implementation by CPU at load time (glibc 2.36 has separate FMA and non-FMA versions whose
// results differ in the last bit for some inputs), so population activities, and every weight
// trained from them, would depend on the machine. SLEEF's "cinz" functions are plain C without
// FMA, deterministic by design and not dispatched; both are within 1 ulp.
#pragma once

namespace eyehand::learner {

double portable_exp(double x);
double portable_log(double x);

}  // namespace eyehand::learner
