#pragma once
// What every cell model of the membrane potential shares: it makes no tension itself (a tension
// model chained after it does, from its outputs), its potential V_m is state `vm`, and it passes
// V_m on to the next model of the chain.
#include "models/activation_model.hpp"

namespace poroheart {

class IonicModel : public ActivationModel {
 public:
  explicit IonicModel(int vm = 0) : vm_(vm) {}
  double tension(double, std::span<const double>) const override { return 0.0; }
  int membrane_potential() const override { return vm_; }
  ActivationInputs outputs(std::span<const double> y, const ActivationInputs& in) const override {
    ActivationInputs out = in;
    out.Vm = y[static_cast<std::size_t>(vm_)];
    return out;
  }

 private:
  int vm_;
};

}  // namespace poroheart
