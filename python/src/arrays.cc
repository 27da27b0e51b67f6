#include "arrays.h"

#include "bindings.h"

#include <cmath>
#include <vector>

#include <manipopt/core/error.h>

namespace manipopt::python {
namespace {

std::string ShapeText(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) {
    text += (d ? ", " : "") + std::to_string(a.shape(d));
  }
  return text + (a.ndim() == 1 ? ",)" : ")");
}

// Arrays are taken as they are (no silent copy or cast); sequences are converted.
py::array_t<double> AsFloat64(const py::handle& value, const std::string& name) {
  if (py::isinstance<py::array>(value)) {
    const py::array a = py::reinterpret_borrow<py::array>(value);
    if (!a.dtype().is(py::dtype::of<double>())) {
      throw Error("expected a float64 array, got " + std::string(py::str(a.dtype())) +
                      " (use numpy.asarray(" + name + ", dtype=float))",
                  "", name);
    }
    if (!(a.flags() & py::array::c_style)) {
      throw Error("the array is not C-contiguous (use numpy.ascontiguousarray(" + name + "))", "",
                  name);
    }
    return py::reinterpret_borrow<py::array_t<double>>(value);
  }
  if (value.is_none() || py::isinstance<py::str>(value) || !py::isinstance<py::sequence>(value)) {
    throw Error("expected a float64 array or a sequence of numbers, got " +
                    std::string(py::str(py::type::handle_of(value).attr("__name__"))),
                "", name);
  }
  // ensure() clears NumPy's error and returns null for ragged or non-numeric sequences.
  auto converted = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!converted) throw Error("cannot read it as numbers", "", name);
  return converted;
}

void CheckFinite(const py::array_t<double>& a, const std::string& name) {
  const double* data = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(data[i])) {
      throw Error("entry " + std::to_string(i) + " is not finite", "", name);
    }
  }
}

}  // namespace

ConfigurationArray CheckConfigurations(const py::handle& value, int n, const std::string& name) {
  ConfigurationArray out;
  out.array = AsFloat64(value, name);
  const py::array& a = out.array;
  const bool single = a.ndim() == 1 && a.shape(0) == n;
  const bool batch = a.ndim() == 2 && a.shape(1) == n;
  if (!single && !batch) {
    throw Error("expected shape (" + std::to_string(n) + ",) or (N, " + std::to_string(n) +
                    "), got " + ShapeText(a),
                "", name);
  }
  CheckFinite(out.array, name);
  out.batch = batch;
  out.count = batch ? a.shape(0) : 1;
  out.columns = n;
  return out;
}

ConfigurationArray CheckVector(const py::handle& value, int size, const std::string& name) {
  ConfigurationArray out;
  out.array = AsFloat64(value, name);
  if (out.array.ndim() != 1 || out.array.shape(0) != size) {
    throw Error("expected shape (" + std::to_string(size) + ",), got " + ShapeText(out.array), "",
                name);
  }
  CheckFinite(out.array, name);
  out.count = 1;
  out.columns = size;
  return out;
}

std::string PathArgument(const py::handle& value, const std::string& name) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::hasattr(value, "__fspath__")) {
    const py::object path = value.attr("__fspath__")();
    if (py::isinstance<py::str>(path)) return path.cast<std::string>();
  }
  throw Error("expected a path (str or os.PathLike), got " +
                  std::string(py::str(py::type::handle_of(value).attr("__name__"))),
              "", name);
}

std::string TextArgument(const py::handle& value, const std::string& name) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  throw Error(
      "expected a str, got " + std::string(py::str(py::type::handle_of(value).attr("__name__"))),
      "", name);
}

}  // namespace manipopt::python
