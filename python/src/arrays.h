// NumPy arguments, checked at the boundary: a configuration is a float64 array of shape (n,) or
// a batch (N, n), C-contiguous and finite, or a Python sequence that converts to one. Anything
// else is a manipopt::Error naming the argument, so that Python sees manipopt.Error.
#pragma once

#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace manipopt::python {

namespace py = pybind11;

/// A checked (n,) or (N, n) array; `array` keeps the data alive.
struct ConfigurationArray {
  py::array_t<double> array;
  bool batch = false;  ///< given as (N, n)
  py::ssize_t count = 0;
  const double* row(py::ssize_t i) const { return array.data() + i * columns; }
  py::ssize_t columns = 0;
};

/// \brief Checks `value` as one configuration of n joints or a batch of them. Throws
/// manipopt::Error ("name: ...") for a wrong dtype, shape, a non-contiguous array or a
/// non-finite entry.
ConfigurationArray CheckConfigurations(const py::handle& value, int n, const std::string& name);

/// \brief The same for exactly one vector of `size` entries (no batch).
ConfigurationArray CheckVector(const py::handle& value, int size, const std::string& name);

}  // namespace manipopt::python
