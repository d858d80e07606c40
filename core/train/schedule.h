#pragma once
// PyTorch's learning-rate schedulers as the rate of each epoch (0-based), stepped once per epoch
// as the paper's loop calls scheduler.step(). PyTorch computes them in a chainable (recursive)
// form; these are the closed forms that recursion equals (tests/train compare with PyTorch's
// rates):
//   Step:      base * gamma^floor(epoch / stepSize)                       (StepLR)
//   MultiStep: base * gamma^(number of milestones <= epoch)               (MultiStepLR)
//   Cosine:    etaMin + (base - etaMin) * (1 + cos(pi * epoch / tMax)) / 2 (CosineAnnealingLR,
//              which keeps following the cosine past tMax, period 2 tMax)

#include <vector>

namespace aubs::train {

struct Schedule {
    enum Kind { None, Step, MultiStep, Cosine } kind = None;
    int stepSize = 30;
    std::vector<int> milestones;
    double gamma = 0.1;
    int tMax = 100;
    double etaMin = 0;

    double rateAt(int epoch, double base) const;
};

}  // namespace aubs::train
