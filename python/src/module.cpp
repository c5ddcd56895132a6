// certimesh._certimesh: the pybind11 bindings of the public C++ API (certimesh/certimesh.hpp).
// The Python package (python/certimesh/__init__.py) validates arguments and builds the Mesh
// object; this layer converts arrays, releases the GIL around the library's work and takes
// it only while a Python cut function runs.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>
#include <exception>
#include <memory>
#include <string>

#include "certimesh/certimesh.hpp"

namespace py = pybind11;

namespace {

// Thrown through the mesher when the Python cut function failed; the binding then raises
// the Python exception it recorded.
struct CallbackFailed : std::exception {
  const char* what() const noexcept override { return "the Python cut function failed"; }
};

// A Python callable f(xyz: (n, 3) float64) -> (n,) values, as a BatchFunction callback.
// Guarded by the GIL: `error` is written and read only while it is held.
struct PythonSdf {
  py::object fn;
  std::exception_ptr error;

  void operator()(const double* xyz, size_t n, double* out) {
    py::gil_scoped_acquire gil;
    if (error) throw CallbackFailed();
    try {
      py::array_t<double> in({py::ssize_t(n), py::ssize_t(3)});
      std::memcpy(in.mutable_data(), xyz, n * 3 * sizeof(double));
      const py::object r = fn(in);
      const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(r);
      if (!values) throw py::type_error("the cut function must return an array of floats, got " + std::string(py::str(py::type::of(r).attr("__name__"))));
      const bool flat = values.ndim() == 1 && values.shape(0) == py::ssize_t(n);
      const bool column = values.ndim() == 2 && values.shape(0) == py::ssize_t(n) && values.shape(1) == 1;
      if (!flat && !column) {
        std::string shape = "(";
        for (py::ssize_t d = 0; d < values.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(values.shape(d));
        shape += values.ndim() == 1 ? ",)" : ")";
        throw py::value_error("the cut function must return n values for an (n, 3) array of points: given n = " + std::to_string(n) +
                              " points it returned shape " + shape);
      }
      std::memcpy(out, values.data(), n * sizeof(double));
    } catch (...) {
      error = std::current_exception();
      throw CallbackFailed();
    }
  }
};

// A vector of fixed-size rows as an (n, K) NumPy array that owns it (no copy).
template <class T, size_t K>
py::array_t<T> to_numpy(std::vector<std::array<T, K>>&& v) {
  auto* owned = new std::vector<std::array<T, K>>(std::move(v));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<std::array<T, K>>*>(p); });
  return py::array_t<T>({py::ssize_t(owned->size()), py::ssize_t(K)}, owned->empty() ? nullptr : owned->front().data(), owner);
}

py::tuple mesh_to_python(certimesh::Mesh&& m) {
  auto regions = py::array_t<int8_t>(py::ssize_t(m.regions.size()));
  if (!m.regions.empty()) std::memcpy(regions.mutable_data(), m.regions.data(), m.regions.size());
  return py::make_tuple(to_numpy(std::move(m.points)), to_numpy(std::move(m.tets)), to_numpy(std::move(m.boundary)), regions, m.stats_json);
}

// Rows of a C-contiguous (n, K) array (shape checked by the Python layer).
template <class T, size_t K>
std::vector<std::array<T, K>> rows_of(const py::array_t<T, py::array::c_style>& a, const char* what) {
  if (a.ndim() != 2 || a.shape(1) != py::ssize_t(K))
    throw py::value_error(std::string(what) + " must be an (n, " + std::to_string(K) + ") array");
  std::vector<std::array<T, K>> v(size_t(a.shape(0)));
  if (!v.empty()) std::memcpy(v.data(), a.data(), v.size() * sizeof(v[0]));
  return v;
}

certimesh::Mesh mesh_from_python(const py::array_t<double, py::array::c_style>& points, const py::array_t<int32_t, py::array::c_style>& tets,
                                 const py::array_t<int32_t, py::array::c_style>& boundary, const py::array_t<int8_t, py::array::c_style>& regions) {
  certimesh::Mesh m;
  m.points = rows_of<double, 3>(points, "points");
  m.tets = rows_of<int32_t, 4>(tets, "tets");
  m.boundary = rows_of<int32_t, 3>(boundary, "boundary");
  m.regions.assign(regions.data(), regions.data() + regions.size());
  return m;
}

py::tuple stuff(const certimesh::StuffOptions& options, const py::object& sdf, const certimesh::Point& lo, const certimesh::Point& hi,
                const std::vector<certimesh::Point>& seeds, const std::string& name, size_t batch) {
  if (sdf.is_none()) {
    certimesh::Mesh m;
    {
      py::gil_scoped_release release;
      m = certimesh::stuff(options);
    }
    return mesh_to_python(std::move(m));
  }
  auto state = std::make_shared<PythonSdf>(PythonSdf{sdf, nullptr});
  certimesh::BatchFunction f;
  f.values = [state](const double* xyz, size_t n, double* out) { (*state)(xyz, n, out); };
  f.lo = lo;
  f.hi = hi;
  f.seeds = seeds;
  f.name = name;
  f.batch = batch;
  certimesh::Mesh m;
  try {
    py::gil_scoped_release release;
    m = certimesh::stuff(f, options);
  } catch (...) {
    // The callback's own exception first (the mesher may report a consequence of it).
    if (state->error) std::rethrow_exception(state->error);
    throw;
  }
  return mesh_to_python(std::move(m));
}

}  // namespace

PYBIND11_MODULE(_certimesh, m) {
  m.doc() = "certimesh's C++ library (use the `certimesh` package, which wraps this module)";
  py::register_exception<certimesh::Error>(m, "Error", PyExc_ValueError);

  py::class_<certimesh::StuffOptions>(m, "StuffOptions", "The options of `certimesh stuff` (see certimesh.stuff)")
      .def(py::init<>())
      .def_readwrite("shape", &certimesh::StuffOptions::shape)
      .def_readwrite("surface", &certimesh::StuffOptions::surface)
      .def_readwrite("image", &certimesh::StuffOptions::image)
      .def_readwrite("iso", &certimesh::StuffOptions::iso)
      .def_readwrite("label", &certimesh::StuffOptions::label)
      .def_readwrite("invert", &certimesh::StuffOptions::invert)
      .def_readwrite("spacing", &certimesh::StuffOptions::spacing)
      .def_readwrite("cells_across", &certimesh::StuffOptions::cells_across)
      .def_readwrite("alpha_row", &certimesh::StuffOptions::alpha_row)
      .def_readwrite("alpha_long", &certimesh::StuffOptions::alpha_long)
      .def_readwrite("alpha_short", &certimesh::StuffOptions::alpha_short)
      .def_readwrite("ordered_warping", &certimesh::StuffOptions::ordered_warping)
      .def_readwrite("cut", &certimesh::StuffOptions::cut)
      .def_readwrite("tolerance", &certimesh::StuffOptions::tolerance)
      .def_readwrite("search", &certimesh::StuffOptions::search)
      .def_readwrite("quadruple_zero", &certimesh::StuffOptions::quadruple_zero)
      .def_readwrite("qz_bounds", &certimesh::StuffOptions::qz_bounds)
      .def_readwrite("graded", &certimesh::StuffOptions::graded)
      .def_readwrite("extra_octants", &certimesh::StuffOptions::extra_octants)
      .def_readwrite("max_level", &certimesh::StuffOptions::max_level)
      .def_readwrite("grading_rate", &certimesh::StuffOptions::grading_rate)
      .def_readwrite("double_sided", &certimesh::StuffOptions::double_sided)
      .def_readwrite("box", &certimesh::StuffOptions::box)
      .def_readwrite("origin", &certimesh::StuffOptions::origin)
      .def_readwrite("threads", &certimesh::StuffOptions::threads)
      .def_readwrite("improve", &certimesh::StuffOptions::improve)
      .def_readwrite("improve_goal", &certimesh::StuffOptions::improve_goal)
      .def_readwrite("improve_max", &certimesh::StuffOptions::improve_max)
      .def_readwrite("improve_seconds", &certimesh::StuffOptions::improve_seconds);

  m.def("stuff", &stuff, py::arg("options"), py::arg("sdf"), py::arg("lo"), py::arg("hi"), py::arg("seeds"), py::arg("name"), py::arg("batch"),
        "Isosurface stuffing; returns (points, tets, boundary, regions, stats_json).");
  m.def(
      "quality",
      [](const py::array_t<double, py::array::c_style>& points, const py::array_t<int32_t, py::array::c_style>& tets,
         const py::array_t<int32_t, py::array::c_style>& boundary) {
        const certimesh::Mesh mesh = mesh_from_python(points, tets, boundary, py::array_t<int8_t, py::array::c_style>(0));
        py::gil_scoped_release release;
        return certimesh::quality(mesh);
      },
      py::arg("points"), py::arg("tets"), py::arg("boundary"), "The quality statistics as JSON text.");
  m.def(
      "write",
      [](const py::array_t<double, py::array::c_style>& points, const py::array_t<int32_t, py::array::c_style>& tets,
         const py::array_t<int32_t, py::array::c_style>& boundary, const py::array_t<int8_t, py::array::c_style>& regions, const std::string& path) {
        const certimesh::Mesh mesh = mesh_from_python(points, tets, boundary, regions);
        py::gil_scoped_release release;
        certimesh::write(mesh, path);
      },
      py::arg("points"), py::arg("tets"), py::arg("boundary"), py::arg("regions"), py::arg("path"), "Writes a mesh; the extension names the format.");
  m.def(
      "read",
      [](const std::string& path) {
        certimesh::Mesh mesh;
        {
          py::gil_scoped_release release;
          mesh = certimesh::read(path);
        }
        return mesh_to_python(std::move(mesh));
      },
      py::arg("path"), "Reads a mesh; returns (points, tets, boundary, regions, stats_json).");
  m.def(
      "prove_table_3_2",
      [](const std::vector<int>& rows, double tolerance, const std::string& arith, int precision, int threads) {
        certimesh::ProveOptions o;
        o.rows = rows;
        o.tolerance_deg = tolerance;
        o.arith = arith;
        o.precision = precision;
        o.threads = threads;
        py::gil_scoped_release release;
        return certimesh::prove_table_3_2(o);
      },
      py::arg("rows"), py::arg("tolerance"), py::arg("arith"), py::arg("precision"), py::arg("threads"), "The Table 3.2 proof report as JSON text.");
  m.def("version", &certimesh::version, "The library's version.");
}
