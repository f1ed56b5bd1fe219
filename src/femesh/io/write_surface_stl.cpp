#include "femesh/io/write_surface_stl.hpp"

#include <cstdint>
#include <cstring>
#include <string>

#include "femesh/core/atomic_write.hpp"

namespace femesh {
namespace {

void put_float(std::string& out, double v) {
  const float f = static_cast<float>(v);
  char bytes[4];
  std::memcpy(bytes, &f, 4);  // STL is little-endian, as is every machine femesh targets
  out.append(bytes, 4);
}

}  // namespace

void write_surface_stl(const std::filesystem::path& path, const TriangleSurface& s) {
  std::string out(80, ' ');
  const std::string header = "binary STL written by femesh";
  out.replace(0, header.size(), header);
  const auto count = static_cast<std::uint32_t>(s.triangles.size());
  char bytes[4];
  std::memcpy(bytes, &count, 4);
  out.append(bytes, 4);
  out.reserve(84 + 50 * s.triangles.size());
  for (const Tri& t : s.triangles) {
    const Vec3& a = s.points[t[0]];
    const Vec3& b = s.points[t[1]];
    const Vec3& c = s.points[t[2]];
    const Vec3 n = (b - a).cross(c - a).normalized();
    for (const Vec3* v : {&n, &a, &b, &c}) {
      for (int i = 0; i < 3; ++i) put_float(out, (*v)[i]);
    }
    out.append(2, '\0');  // attribute byte count
  }
  write_file_atomically(path, out);
}

}  // namespace femesh
