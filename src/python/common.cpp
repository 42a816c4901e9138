// Argument conversion, messages and the constraint cache of the Python module (see common.hpp).

#include "common.hpp"

#include <cmath>

namespace vereshchagin::python {

void throwValue(const std::string& message) { throw py::value_error(message); }
void throwKey(const std::string& message) { throw py::key_error(message); }

std::string numberText(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return py::str(py::float_(x));
}

namespace {

/// "1 number", "7 numbers" (the command-line program's counts).
std::string count(Eigen::Index n, const char* noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string typeName(py::handle obj) { return Py_TYPE(obj.ptr())->tp_name; }

/// True and False, and numpy's bool scalars: numbers to Python (they have __index__ or __float__), but
/// no link index or inertia.
bool isBoolean(py::handle obj) {
  return PyBool_Check(obj.ptr()) || py::isinstance(obj, py::module_::import("numpy").attr("bool_"));
}

std::string shapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

py::object asIndex(py::handle obj) {
  // bool is an int in Python, but True is no link; numpy's bool is none (and has no __index__ in newer numpy).
  const bool index = PyLong_Check(obj.ptr()) ? !PyBool_Check(obj.ptr()) : PyIndex_Check(obj.ptr()) && !isBoolean(obj);
  if (!index) return py::object();
  py::object integer = py::reinterpret_steal<py::object>(PyNumber_Index(obj.ptr()));
  if (!integer) throw py::error_already_set();
  return integer;
}

LinkIndex resolveLink(const PyModel& m, py::handle link, const std::string& field) {
  if (py::isinstance<py::str>(link)) {
    const std::string name = link.cast<std::string>();
    if (m.model.hasLink(name)) return m.model.linkIndex(name);
    if (m.parent_links && m.parent_links->count(name) != 0)
      throwKey(field + ": link '" + name + "' is not part of " + m.description);
    throwKey(field + ": unknown link '" + name + "' (not in " + m.source + ")");
  }
  if (const py::object integer = asIndex(link)) {
    int overflow = 0;  // an index beyond long long (2**70) is out of range too, not a failed cast
    const long long index = PyLong_AsLongLongAndOverflow(integer.ptr(), &overflow);
    if (overflow != 0 || index < 0 || index >= m.model.linkCount())
      throwKey(field + ": link index " + std::string(py::str(integer)) + " out of range (the model has " +
               std::to_string(m.model.linkCount()) + " links)");
    return LinkIndex(static_cast<int>(index));
  }
  throw py::type_error(field + ": expected a link name (str) or index (int), got " + typeName(link));
}

ReferenceFrame frameFromName(const std::string& name, const std::string& field) {
  for (ReferenceFrame f : {ReferenceFrame::Base, ReferenceFrame::Link, ReferenceFrame::BaseAligned})
    if (name == referenceFrameName(f)) return f;
  throwValue(field + ": unknown frame '" + name + "' (expected base, link or base_aligned)");
}

AccelerationKind kindFromName(const std::string& name, const std::string& field) {
  if (name == "spatial") return AccelerationKind::Spatial;
  if (name == "classical") return AccelerationKind::Classical;
  throwValue(field + ": unknown acceleration '" + name + "' (expected spatial or classical)");
}

DoubleArray realArray(py::handle obj, const std::string& field) {
  // numpy's forced cast would drop an imaginary part (with only a warning) and turn booleans and
  // numeric strings into numbers: those are refused by their dtype first. A str itself is no array
  // (the callers say "got str").
  if (py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj)) return py::reinterpret_steal<DoubleArray>(py::handle());
  const py::array raw = py::array::ensure(obj);
  if (raw) {
    const char kind = raw.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'O')
      throw py::type_error(field + ": expected real numbers, got an array of " + std::string(py::str(raw.dtype())));
  }
  return DoubleArray::ensure(raw ? py::handle(raw) : obj);
}

double numberArg(py::handle obj, const std::string& field) {
  const bool number = (PyFloat_Check(obj.ptr()) || PyLong_Check(obj.ptr()) || PyNumber_Check(obj.ptr())) &&
                      !isBoolean(obj) && !PyComplex_Check(obj.ptr()) && !py::isinstance<py::str>(obj);
  if (!number) throw py::type_error(field + ": expected a number, got " + typeName(obj));
  const double x = PyFloat_AsDouble(obj.ptr());
  if (x == -1.0 && PyErr_Occurred()) {  // an int too large for a double, or a number-like that is none
    PyErr_Clear();
    throwValue(field + ": not a finite number (too large for a double)");
  }
  return x;
}

DoubleArray vectorArg(py::handle obj, const char* field, Eigen::Index n, const char* what) {
  // The common case first, without numpy's conversion machinery: already a float64 C-contiguous array.
  if (DoubleArray::check_(obj)) {
    auto a = py::reinterpret_borrow<DoubleArray>(obj);
    if (a.ndim() == 1 && a.size() == n) return a;
  }
  const std::string expected = "an array of " + count(n, "number");
  if (obj.is_none()) throwValue(std::string(field) + ": expected " + expected + ", got None");
  DoubleArray a = realArray(obj, field);
  if (!a) throwValue(std::string(field) + ": expected " + expected + ", got " + typeName(obj));
  if (a.ndim() != 1) throwValue(std::string(field) + ": expected " + expected + ", got an array of shape " + shapeText(a));
  if (a.size() != n)
    throwValue(std::string(field) + ": expected " + count(n, "number") + ", got " + std::to_string(a.size()) +
               (what[0] ? std::string(" (") + what + ")" : std::string()));
  return a;
}

Vector3<double> gravityArg(py::handle obj) {
  Vector3<double> g;
  // A tuple or list of three numbers (the default (0, 0, -9.81)) read directly: numpy's conversion of a
  // tuple costs more than a solve's overhead budget.
  const bool tuple = PyTuple_Check(obj.ptr()) && PyTuple_GET_SIZE(obj.ptr()) == 3;
  const bool list = PyList_Check(obj.ptr()) && PyList_GET_SIZE(obj.ptr()) == 3;
  bool direct = tuple || list;
  for (int k = 0; direct && k < 3; ++k) {
    PyObject* item = tuple ? PyTuple_GET_ITEM(obj.ptr(), k) : PyList_GET_ITEM(obj.ptr(), k);
    direct = (PyFloat_Check(item) || PyLong_Check(item)) && !PyBool_Check(item);
    if (direct) g[k] = PyFloat_AsDouble(item);
    if (direct && PyErr_Occurred()) {  // an int too large for a double
      PyErr_Clear();
      direct = false;
    }
  }
  if (!direct) {
    const DoubleArray a = vectorArg(obj, "gravity", 3, "[gx, gy, gz]");
    g = Vector3<double>(a.data()[0], a.data()[1], a.data()[2]);
  }
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(g[k])) throwValue("gravity[" + std::to_string(k) + "]: not a finite number (" + numberText(g[k]) + ")");
  return g;
}

void throwStatus(const Status& s, const StatusContext& c) {
  // A non-finite joint-space entry: "q[3]: not a finite number (nan)", in a batch "Q[17, 3]: ...".
  auto entry = [&](const char* field, const double* values) {
    const std::string at = c.names.state >= 0 ? "[" + std::to_string(c.names.state) + ", " + std::to_string(s.row) + "]"
                                              : "[" + std::to_string(s.row) + "]";
    throwValue(std::string(field) + at + ": not a finite number (" +
               (values != nullptr ? numberText(values[s.row]) : std::string("?")) + ")");
  };
  const std::string state = c.names.state >= 0 ? "state " + std::to_string(c.names.state) + ": " : "";
  switch (s.error) {
    case InputError::NonFiniteConfiguration: entry(c.names.q, c.q); break;
    case InputError::NonUnitQuaternion: {
      const std::string at = c.names.state >= 0 ? "[" + std::to_string(c.names.state) + ", " : "[";
      double norm2 = 0.0;
      for (int k = 0; k < 4 && c.q != nullptr; ++k) norm2 += c.q[s.row + k] * c.q[s.row + k];
      throwValue(std::string(c.names.q) + at + std::to_string(s.row) + ":" + std::to_string(s.row + 4) +
                 "]: the quaternion (qw, qx, qy, qz) has norm " + numberText(std::sqrt(norm2)) +
                 ": a unit quaternion is needed (within 1e-6; nothing is normalised beyond that)");
    }
    case InputError::NonFiniteVelocity: entry(c.names.qd, c.qd); break;
    case InputError::NonFiniteAcceleration: entry(c.names.qdd, c.qdd); break;
    case InputError::NonFiniteTorque: entry(c.names.tau, c.tau); break;
    case InputError::NonFiniteGravity:
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(c.gravity[k]))
          throwValue("gravity[" + std::to_string(k) + "]: not a finite number (" + numberText(c.gravity[k]) + ")");
      throwValue("gravity: not a finite number");
    case InputError::ConstraintRowCount:
      throwValue("constraints: " + count(s.actual, "row") + " in total, but the solver was made for " +
                 std::to_string(s.expected) + " (HybridDynamics(model, rows=" + std::to_string(s.expected) + "))");
    case InputError::IndefiniteMassMatrix:
      // The command-line program's words, with the model's source in front.
      throwValue(state + (c.model != nullptr ? c.model->source + ": " : std::string()) +
                 "the mass matrix is not positive definite at this configuration (the articulated inertia of joint '" +
                 (c.model != nullptr ? c.model->model.joint(c.model->model.jointOfBody(BodyIndex(s.item))).name
                                     : std::to_string(s.item)) +
                 "' is not positive): the inertias are not physical");
    case InputError::NonFiniteResult:
      throwValue(state + "the results are not finite numbers: the task's values are too extreme to solve");
    default: break;
  }
  // Everything else is checked before the library sees it; if it gets here, the library's sentence.
  throwValue(state + describe(s));
}

// --- the constraint cache ----------------------------------------------------------------------------

namespace {

/// The items of None (none), a list, a tuple, or a single object, without copying.
struct Items {
  explicit Items(py::handle h) : h_(h) {}
  Py_ssize_t size() const {
    if (h_.is_none()) return 0;
    if (PyList_Check(h_.ptr())) return PyList_GET_SIZE(h_.ptr());
    if (PyTuple_Check(h_.ptr())) return PyTuple_GET_SIZE(h_.ptr());
    return 1;
  }
  py::handle operator[](Py_ssize_t k) const {
    if (PyList_Check(h_.ptr())) return PyList_GET_ITEM(h_.ptr(), k);
    if (PyTuple_Check(h_.ptr())) return PyTuple_GET_ITEM(h_.ptr(), k);
    return h_;
  }

 private:
  py::handle h_;
};

/// A list of whatever was given: lists, tuples and single items as they are, other iterables listed.
py::object itemsOf(py::handle h) {
  if (h.is_none() || PyList_Check(h.ptr()) || PyTuple_Check(h.ptr())) return py::reinterpret_borrow<py::object>(h);
  if (py::isinstance<PyConstraint>(h) || py::isinstance<PyWrench>(h)) return py::reinterpret_borrow<py::object>(h);
  if (py::isinstance<py::iterable>(h) && !py::isinstance<py::str>(h)) return py::list(py::reinterpret_borrow<py::object>(h));
  return py::reinterpret_borrow<py::object>(h);
}

}  // namespace

bool ResolvedInputs::same(const std::vector<py::object>& cached, py::handle given) {
  if (!given.is_none() && !PyList_Check(given.ptr()) && !PyTuple_Check(given.ptr()) &&
      !py::isinstance<PyConstraint>(given) && !py::isinstance<PyWrench>(given))
    return false;  // an iterator or other iterable: convert again
  const Items items(given);
  if (static_cast<std::size_t>(items.size()) != cached.size()) return false;
  for (Py_ssize_t k = 0; k < items.size(); ++k)
    if (items[k].ptr() != cached[static_cast<std::size_t>(k)].ptr()) return false;
  return true;
}

void ResolvedInputs::update(const PyModel& model, py::handle constraints, py::handle wrenches) {
  if (valid_ && same(constraint_objects_, constraints) && same(wrench_objects_, wrenches)) return;
  valid_ = false;
  constraint_objects_.clear();
  wrench_objects_.clear();
  constraints_.clear();
  wrenches_.clear();
  rows_ = 0;

  const py::object constraint_list = itemsOf(constraints);
  const Items c(constraint_list);
  for (Py_ssize_t k = 0; k < c.size(); ++k) {
    const std::string field = "constraints[" + std::to_string(k) + "]";
    if (!py::isinstance<PyConstraint>(c[k]))
      throw py::type_error(field + ": expected a vereshchagin.Constraint, got " + typeName(c[k]));
    const PyConstraint& pc = c[k].cast<const PyConstraint&>();
    AccelerationConstraint<double> set;
    set.link = resolveLink(model, pc.link, field + ".link");
    set.frame = pc.frame;
    set.kind = pc.kind;
    set.directions = pc.directions;
    set.acceleration_energy = pc.acceleration_energy;
    rows_ += static_cast<int>(pc.directions.cols());
    constraints_.push_back(std::move(set));
    constraint_objects_.push_back(py::reinterpret_borrow<py::object>(c[k]));
  }
  const py::object wrench_list = itemsOf(wrenches);
  const Items w(wrench_list);
  for (Py_ssize_t k = 0; k < w.size(); ++k) {
    const std::string field = "wrenches[" + std::to_string(k) + "]";
    if (!py::isinstance<PyWrench>(w[k]))
      throw py::type_error(field + ": expected a vereshchagin.Wrench, got " + typeName(w[k]));
    const PyWrench& pw = w[k].cast<const PyWrench&>();
    wrenches_.push_back({resolveLink(model, pw.link, field + ".link"), pw.frame, Force<double>::fromVector(pw.wrench)});
    wrench_objects_.push_back(py::reinterpret_borrow<py::object>(w[k]));
  }
  // Only lists, tuples and single objects are compared by identity next time (an iterator is new).
  if (!same(constraint_objects_, constraints) || !same(wrench_objects_, wrenches)) return;
  valid_ = true;
}

const char* policyName(PolicyKind p) {
  switch (p) {
    case PolicyKind::Svd: return "svd";
    case PolicyKind::Ldlt: return "ldlt";
    case PolicyKind::Rrqr: return "rrqr";
  }
  return "?";
}

}  // namespace vereshchagin::python
