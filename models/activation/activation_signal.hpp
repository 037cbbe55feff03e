#pragma once
// An activation signal u(t, X) (1/s) given in the config, for the activation laws that a signal
// drives (the seed's: d sigma/dt = -|u| sigma + sigma_0 |u|_+), in place of their built-in curve:
//   signal: {table: u.csv}   a CSV file with a header line and columns t (s), u (1/s), t strictly
//                            increasing; u is piecewise linear in t, constant outside the table
//   signal: {expression: "-30 + 35*(t > 0.01*x/10)"}
//                            a muParser expression in t (s) and the reference position x, y, z
//                            (mm), so that the activation can travel through the tissue
// Relative paths start in the config file's directory. Every error names the config key and, for
// the table, the file and line.
#include <Eigen/Core>
#include <memory>

#include "core/config.hpp"

namespace poroheart {

class ActivationSignal {
 public:
  virtual ~ActivationSignal() = default;
  // u (1/s) at time t (s) and reference position X (mm); InputError if it is not finite.
  virtual double value(double t, const Eigen::Vector3d& X) const = 0;
  // Whether u depends on X (an expression in x, y or z).
  virtual bool varies_in_space() const = 0;
};

// The signal of a `signal` block: {table: FILE} or {expression: TEXT}.
std::unique_ptr<ActivationSignal> read_activation_signal(const ConfigNode& node);

}  // namespace poroheart
