// Seeded uniform random numbers that are the same with every standard library: the C++
// standard fixes std::mt19937's sequence but not how std::uniform_real_distribution turns it
// into doubles (libstdc++ and libc++ differ).
#pragma once

#include <cmath>
#include <random>

namespace manipopt {

/// \brief Uniform doubles on [lo, hi) from a std::mt19937, used like
/// std::uniform_real_distribution<double>. The arithmetic is libstdc++'s (two 32-bit draws per
/// number, (a + b·2³²)/2⁶⁴, scaled), so that seeded results keep their values there and get the
/// same ones elsewhere.
class UniformReal {
 public:
  UniformReal(double lo, double hi) : lo_(lo), hi_(hi) {}

  double operator()(std::mt19937& generator) const {
    const double low = static_cast<double>(generator());
    const double high = static_cast<double>(generator());
    double unit = (low + high * 0x1.0p32) / 0x1.0p64;
    if (unit >= 1.0) unit = std::nextafter(1.0, 0.0);
    return unit * (hi_ - lo_) + lo_;
  }

 private:
  double lo_, hi_;
};

}  // namespace manipopt
