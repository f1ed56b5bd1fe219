// See mesh_buffers.hpp.
#include "femesh/server/mesh_buffers.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

#include "femesh/core/error.hpp"
#include "femesh/core/element_faces.hpp"

namespace femesh {

static_assert(std::endian::native == std::endian::little,
              "the buffers are written as the host's bytes: a little-endian host is assumed");

namespace {

// Appends values of 4-byte types to a byte string.
class BufferWriter {
 public:
  explicit BufferWriter(std::size_t capacity) { bytes_.reserve(capacity); }

  template <class T>
  void put(T value) {
    static_assert(sizeof(T) == 4);
    char b[4];
    std::memcpy(b, &value, 4);
    bytes_.append(b, 4);
  }

  void header(std::string_view kind, std::uint32_t a, std::uint32_t b, std::uint32_t c,
              std::uint32_t flags) {
    for (std::uint32_t w : {buffer_magic(kind), kBufferLayoutVersion, a, b, c,
                            static_cast<std::uint32_t>(kBufferHeaderBytes), flags, 0u}) {
      put(w);
    }
  }

  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

std::uint32_t u32(Index i) { return static_cast<std::uint32_t>(i); }

}  // namespace

std::string encode_mesh_buffer(const HexMesh& mesh, const std::vector<std::array<Index, 4>>& quads,
                               const std::vector<Index>& quad_hex, bool draft) {
  const std::size_t n = mesh.nodes.size(), h = mesh.hexes.size(), q = quads.size();
  BufferWriter w(kBufferHeaderBytes + 4 * (3 * n + 9 * h + 5 * q));
  w.header("FMSH", u32(mesh.num_nodes()), u32(mesh.num_hexes()), static_cast<std::uint32_t>(q),
           draft ? kMeshBufferDraftFlag : 0u);
  for (const Vec3& p : mesh.nodes) {
    for (int k = 0; k < 3; ++k) w.put(static_cast<float>(p[k]));
  }
  for (const Hex& hex : mesh.hexes) {
    for (Index v : hex) w.put(u32(v));
  }
  const bool has_blocks = mesh.hex_block.size() == h;
  for (std::size_t i = 0; i < h; ++i) {
    w.put(static_cast<std::int32_t>(has_blocks ? mesh.hex_block[i] : -1));
  }
  for (const auto& quad : quads) {
    for (Index v : quad) w.put(u32(v));
  }
  for (std::size_t i = 0; i < q; ++i) w.put(u32(i < quad_hex.size() ? quad_hex[i] : -1));
  return w.take();
}

std::string encode_surface_buffer(const TriangleSurface& surface) {
  const std::size_t p = surface.points.size(), t = surface.triangles.size();
  BufferWriter w(kBufferHeaderBytes + 4 * (3 * p + 3 * t));
  w.header("FSRF", static_cast<std::uint32_t>(p), static_cast<std::uint32_t>(t), 0, 0);
  for (const Vec3& x : surface.points) {
    for (int k = 0; k < 3; ++k) w.put(static_cast<float>(x[k]));
  }
  for (const Tri& tri : surface.triangles) {
    for (Index v : tri) w.put(u32(v));
  }
  return w.take();
}

std::string encode_quality_buffer(const std::vector<double>& values, std::uint32_t metric_index) {
  BufferWriter w(kBufferHeaderBytes + 4 * values.size());
  w.header("FQLT", static_cast<std::uint32_t>(values.size()), metric_index, 0, 0);
  for (double v : values) w.put(static_cast<float>(v));
  return w.take();
}

BoundaryQuads mesh_boundary_quads(const HexMesh& mesh) {
  // A face is its 4 nodes as a sorted key. Faces are bucketed by their
  // smallest node (a counting sort: O(#H + #N)); equal keys can only meet in
  // one bucket, which holds a dozen faces at most in a hex mesh, so comparing
  // within buckets is O(#H) too. (boundary_element_faces sorts all 6 #H keys:
  // the same answer, several times slower at 10^5 hexes.)
  const std::size_t num_faces = 6 * mesh.hexes.size();
  std::vector<std::array<Index, 4>> keys(num_faces);
  std::vector<Index> bucket_size(mesh.nodes.size() + 1, 0);
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    for (std::size_t f = 0; f < 6; ++f) {
      std::array<Index, 4>& k = keys[6 * h + f];
      for (int i = 0; i < 4; ++i) k[i] = mesh.hexes[h][kFaceCorners[f][i]];
      std::sort(k.begin(), k.end());
      if (k[0] < 0 || k[3] >= mesh.num_nodes()) {
        throw InputError("hex " + std::to_string(h), "refers to a node outside the mesh");
      }
      ++bucket_size[static_cast<std::size_t>(k[0]) + 1];
    }
  }
  std::vector<Index>& start = bucket_size;  // prefix sums: bucket n is [start[n], start[n+1])
  for (std::size_t n = 1; n < start.size(); ++n) start[n] += start[n - 1];
  std::vector<Index> fill(start.begin(), start.end() - 1);
  std::vector<Index> faces(num_faces);  // face indices 6 h + f, by bucket
  for (std::size_t i = 0; i < num_faces; ++i) {
    faces[static_cast<std::size_t>(fill[static_cast<std::size_t>(keys[i][0])]++)] =
        static_cast<Index>(i);
  }
  std::vector<std::uint8_t> shared(num_faces, 0);
  for (std::size_t n = 0; n + 1 < start.size(); ++n) {
    for (Index a = start[n]; a < start[n + 1]; ++a) {
      for (Index b = a + 1; b < start[n + 1]; ++b) {
        const auto fa = static_cast<std::size_t>(faces[static_cast<std::size_t>(a)]);
        const auto fb = static_cast<std::size_t>(faces[static_cast<std::size_t>(b)]);
        if (keys[fa] == keys[fb]) shared[fa] = shared[fb] = 1;
      }
    }
  }
  BoundaryQuads b;
  for (std::size_t i = 0; i < num_faces; ++i) {
    if (shared[i]) continue;
    const Hex& hex = mesh.hexes[i / 6];
    std::array<Index, 4> quad;
    for (int c = 0; c < 4; ++c) quad[c] = hex[kFaceCorners[i % 6][c]];
    b.quads.push_back(quad);
    b.hex.push_back(static_cast<Index>(i / 6));
  }
  return b;
}

}  // namespace femesh
