// femesh.materials: CT bone materials of a hex mesh, as `femesh materials`.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "call_context.hpp"
#include "femesh/image/ct_materials.hpp"
#include "femesh/image/ct_materials_json.hpp"
#include "femesh/image/read_image.hpp"
#include "json_bridge.hpp"

namespace femesh::python {

namespace {

template <class T>
py::array_t<T> copy_array(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// settings: the "materials" object of docs/materials.md ("image" and
// "calibration" required), built by __init__.py from the keywords.
py::dict materials_py(const MeshData& mesh, const py::dict& settings, py::object progress,
                      py::object threads) {
  const CtMaterialSettings s =
      ct_material_settings_from_json(to_json_value(settings, "materials"), "materials");
  CallContext call(std::move(progress), std::move(threads));
  CtMaterialsResult r = call.run([&] {
    const ImageReadResult image = call.log().run("read image", [&] {
      return read_image_with_report(s.image, {.file_frame = s.image_frame});
    });
    return call.log().run("sample and bin",
                          [&] { return compute_ct_materials(mesh.mesh, s, image); });
  });
  py::dict d;
  d["hu"] = copy_array(r.values.hu);
  d["density"] = copy_array(r.values.density);
  d["modulus"] = copy_array(r.values.modulus);
  d["num_voxels"] = copy_array(r.values.num_voxels);
  d["material"] = copy_array(r.bins.element_bin);
  py::list bins;
  for (const MaterialBin& b : r.bins.bins) {
    py::dict bin;
    bin["lo"] = b.lo;
    bin["hi"] = b.hi;
    bin["modulus"] = b.modulus;
    bin["density"] = b.density;
    bin["poisson_ratio"] = b.poisson_ratio;
    bin["num_elements"] = b.num_elements;
    bins.append(bin);
  }
  d["bins"] = bins;
  d["warnings"] = r.warnings;
  d["summary"] = to_python(to_json(r, s));
  return d;
}

}  // namespace

void bind_materials(py::module_& m) {
  m.def("_materials", &materials_py, py::arg("mesh"), py::arg("settings"), py::arg("progress"),
        py::arg("threads"));
}

}  // namespace femesh::python
