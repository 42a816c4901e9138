// vereshchagin.Constraint and vereshchagin.Wrench: checked when they are made (the task file's checks
// and words), immutable afterwards, so that a solver may keep what it resolved from them.

#include <cmath>

#include "common.hpp"

namespace vereshchagin::python {

namespace {

/// The link as kept: a name, or an index as a Python int (numpy's int64 included).
py::object linkArg(py::object link) {
  if (py::isinstance<py::str>(link)) return link;
  if (py::object index = asIndex(link)) return index;
  throw py::type_error("link: expected a link name (str) or index (int), got " + std::string(Py_TYPE(link.ptr())->tp_name));
}

std::string shapeOf(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

Matrix6X<double> directionsArg(py::handle obj) {
  const char* expected = "expected an array of shape (6, m): one column [fx, fy, fz, nx, ny, nz] per direction";
  DoubleArray a = obj.is_none() ? DoubleArray() : realArray(obj, "directions");
  if (!a) throwValue(std::string("directions: ") + expected + ", got " + Py_TYPE(obj.ptr())->tp_name);
  Matrix6X<double> d;
  if (a.ndim() == 1 && a.shape(0) == 6) {
    d = Eigen::Map<const Vector6<double>>(a.data());
  } else if (a.ndim() == 2 && a.shape(0) == 6) {
    d.resize(6, a.shape(1));
    for (py::ssize_t i = 0; i < 6; ++i)
      for (py::ssize_t j = 0; j < a.shape(1); ++j) d(i, j) = a.data()[i * a.shape(1) + j];
  } else {
    throwValue(std::string("directions: ") + expected + ", got shape " + shapeOf(a));
  }
  if (d.cols() == 0) throwValue("directions: expected at least one direction (a constraint needs one row or more), got none");
  for (Eigen::Index j = 0; j < d.cols(); ++j) {
    for (int i = 0; i < 6; ++i)
      if (!std::isfinite(d(i, j)))
        throwValue("directions[" + std::to_string(i) + ", " + std::to_string(j) + "]: not a finite number (" +
                   numberText(d(i, j)) + ")");
    if (d.col(j).isZero(0.0))
      throwValue("directions[:, " + std::to_string(j) + "]: zero direction (a constraint direction must be a non-zero unit force)");
  }
  return d;
}

VectorX<double> finiteVector(py::handle obj, const char* field, Eigen::Index n, const char* what) {
  const DoubleArray a = vectorArg(obj, field, n, what);
  VectorX<double> v = mapVector(a);
  for (Eigen::Index k = 0; k < n; ++k)
    if (!std::isfinite(v[k]))
      throwValue(std::string(field) + "[" + std::to_string(k) + "]: not a finite number (" + numberText(v[k]) + ")");
  return v;
}

PyConstraint makeConstraint(py::object link, const std::string& frame, const std::string& kind, py::handle directions,
                            py::handle acceleration_energy) {
  PyConstraint c;
  c.link = linkArg(std::move(link));
  c.frame = frameFromName(frame, "frame");
  c.kind = kindFromName(kind, "kind");
  c.directions = directionsArg(directions);
  const Eigen::Index m = c.directions.cols();
  c.acceleration_energy = acceleration_energy.is_none()
                              ? VectorX<double>::Zero(m)
                              : finiteVector(acceleration_energy, "acceleration_energy", m, "one per direction");
  return c;
}

PyWrench makeWrench(py::object link, const std::string& frame, py::handle wrench) {
  PyWrench w;
  w.link = linkArg(std::move(link));
  w.frame = frameFromName(frame, "frame");
  w.wrench = finiteVector(wrench, "wrench", 6, "[fx, fy, fz, nx, ny, nz]");
  return w;
}

py::array_t<double> matrixArray(const Matrix6X<double>& d) {
  py::array_t<double> a({static_cast<Eigen::Index>(6), d.cols()});
  for (int i = 0; i < 6; ++i)
    for (Eigen::Index j = 0; j < d.cols(); ++j) a.mutable_data()[i * d.cols() + j] = d(i, j);
  return a;
}

py::array_t<double> vectorArray(const VectorX<double>& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

std::string linkText(const py::object& link) { return py::repr(link); }

}  // namespace

void bindConstraints(py::module_& m) {
  py::class_<PyConstraint>(m, "Constraint",
                           "Acceleration constraint rows directions[:, j] . a = acceleration_energy[j] on a link: a is the "
                           "link's true acceleration in `frame`, 'spatial' or 'classical' (`kind`). Immutable.")
      .def(py::init(&makeConstraint), py::arg("link"), py::arg("frame"), py::arg("kind"), py::arg("directions"),
           py::arg("acceleration_energy") = py::none(),
           "link: name or index; frame: 'base', 'link' or 'base_aligned'; kind: 'spatial' or 'classical'; "
           "directions: 6 x m (columns are unit forces [f; n]); acceleration_energy: m numbers (default zeros).")
      .def_property_readonly("link", [](const PyConstraint& c) { return c.link; })
      .def_property_readonly("frame", [](const PyConstraint& c) { return referenceFrameName(c.frame); })
      .def_property_readonly("kind", [](const PyConstraint& c) { return accelerationKindName(c.kind); })
      .def_property_readonly("directions", [](const PyConstraint& c) { return matrixArray(c.directions); },
                             "a copy, 6 x rows")
      .def_property_readonly("acceleration_energy", [](const PyConstraint& c) { return vectorArray(c.acceleration_energy); })
      .def_property_readonly("rows", [](const PyConstraint& c) { return c.directions.cols(); })
      .def("__repr__",
           [](const PyConstraint& c) {
             return "Constraint(link=" + linkText(c.link) + ", frame='" + referenceFrameName(c.frame) + "', kind='" +
                    accelerationKindName(c.kind) + "', rows=" + std::to_string(c.directions.cols()) + ")";
           })
      .def(py::pickle(
          [](const PyConstraint& c) {
            return py::make_tuple(c.link, referenceFrameName(c.frame), accelerationKindName(c.kind),
                                  matrixArray(c.directions), vectorArray(c.acceleration_energy));
          },
          [](const py::tuple& t) {
            if (t.size() != 5) throwValue("Constraint pickle: expected 5 fields");
            return makeConstraint(t[0], t[1].cast<std::string>(), t[2].cast<std::string>(), t[3], t[4]);
          }));

  py::class_<PyWrench>(m, "Wrench", "A wrench [f; n] the environment applies on a link, written in `frame`. Immutable.")
      .def(py::init(&makeWrench), py::arg("link"), py::arg("frame"), py::arg("wrench"))
      .def_property_readonly("link", [](const PyWrench& w) { return w.link; })
      .def_property_readonly("frame", [](const PyWrench& w) { return referenceFrameName(w.frame); })
      .def_property_readonly("wrench", [](const PyWrench& w) { return vectorArray(w.wrench); })
      .def("__repr__",
           [](const PyWrench& w) {
             return "Wrench(link=" + linkText(w.link) + ", frame='" + referenceFrameName(w.frame) + "')";
           })
      .def(py::pickle(
          [](const PyWrench& w) { return py::make_tuple(w.link, referenceFrameName(w.frame), vectorArray(w.wrench)); },
          [](const py::tuple& t) {
            if (t.size() != 3) throwValue("Wrench pickle: expected 3 fields");
            return makeWrench(t[0], t[1].cast<std::string>(), t[2]);
          }));
}

}  // namespace vereshchagin::python
