// Closest point on a bone surface: femesh's own BVH (ClosestPointIndex) against
// CGAL's AABB tree (Simple_cartesian<double>, AABB_triangle_primitive,
// accelerate_distance_queries), both exact, on 10^5 random queries near the
// surface (a random point of a random triangle moved along its normal by up
// to ±2 % of the bounding-box diagonal), one thread.
//
// Measured 2026-12-14 (Release, g++ 12, 2-core machine shared with other
// builds, load ~4; medians of 5 repetitions), queries per second:
//   surface                        triangles   own BVH    CGAL AABB tree
//   femur_r.vtp ×1000                    908     695 k       418 k   (1.7×)
//   iafemesh_surface2.vtk             53 829     352 k       113 k   (3.1×)
//   iafemesh_surface2, closest_points on 2 threads: 617 k/s
//   build, iafemesh_surface2                    22.6 ms     78.6 ms  (3.5×)
// The own BVH is kept in the library; CGAL's tree lives here only to compare.
// Data: $FEMESH_SHARED_DATA, else ../shared/data beside the checkout.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <string>

#include "femesh/surface/closest_point_index.hpp"
#include "femesh/surface/read_surface.hpp"

namespace {

using femesh::ClosestPointIndex;
using femesh::TriangleSurface;
using femesh::Vec3;

std::filesystem::path shared_data() {
  if (const char* env = std::getenv("FEMESH_SHARED_DATA")) return env;
  return std::filesystem::path(__FILE__).parent_path() / "../../shared/data";
}

struct Case {
  TriangleSurface surface;
  std::vector<Vec3> queries;
};

// The surface and its queries, loaded once per file; nullptr if absent.
const Case* load_case(const std::string& file, double scale) {
  static std::map<std::string, Case> cache;
  const auto found = cache.find(file);
  if (found != cache.end()) return &found->second;
  const std::filesystem::path path = shared_data() / "surfaces" / file;
  if (!std::filesystem::exists(path)) return nullptr;
  Case c;
  c.surface = femesh::read_surface(path, {.scale = scale}).surface;
  std::mt19937 random(42);
  std::uniform_int_distribution<femesh::Index> triangle(0, c.surface.num_triangles() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double offset = 0.02 * c.surface.bounds().diagonal();
  for (int i = 0; i < 100000; ++i) {
    const femesh::Tri& t = c.surface.triangles[triangle(random)];
    const Vec3 &a = c.surface.points[t[0]], &b = c.surface.points[t[1]],
               &d = c.surface.points[t[2]];
    double u = unit(random), v = unit(random);
    if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
    const Vec3 normal = (b - a).cross(d - a).normalized();
    c.queries.push_back(a + u * (b - a) + v * (d - a) +
                        (2.0 * unit(random) - 1.0) * offset * normal);
  }
  return &cache.emplace(file, std::move(c)).first->second;
}

// CGAL's AABB tree over the same triangles.
class CgalIndex {
 public:
  using Kernel = CGAL::Simple_cartesian<double>;
  using Triangles = std::vector<Kernel::Triangle_3>;
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

  CgalIndex(const CgalIndex&) = delete;  // the tree points into triangles_
  explicit CgalIndex(const TriangleSurface& s) {
    auto point = [&](femesh::Index v) {
      return Kernel::Point_3(s.points[v].x(), s.points[v].y(), s.points[v].z());
    };
    for (const auto& t : s.triangles)
      triangles_.emplace_back(point(t[0]), point(t[1]), point(t[2]));
    tree_.insert(triangles_.begin(), triangles_.end());
    tree_.build();
    tree_.accelerate_distance_queries();
  }
  double distance_squared(const Vec3& q) const {
    const Kernel::Point_3 p(q.x(), q.y(), q.z());
    return CGAL::squared_distance(tree_.closest_point(p), p);
  }

 private:
  Triangles triangles_;
  Tree tree_;
};

void own_queries(benchmark::State& state, const std::string& file, double scale) {
  const Case* c = load_case(file, scale);
  if (!c) return state.SkipWithError(("missing " + file).c_str());
  const ClosestPointIndex index(c->surface);
  for (auto _ : state) {
    double sum = 0.0;
    for (const Vec3& q : c->queries) sum += index.closest(q).distance_squared;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(c->queries.size()));
}

void cgal_queries(benchmark::State& state, const std::string& file, double scale) {
  const Case* c = load_case(file, scale);
  if (!c) return state.SkipWithError(("missing " + file).c_str());
  const CgalIndex index(c->surface);
  const ClosestPointIndex own(c->surface);
  for (std::size_t i = 0; i < c->queries.size(); i += 97) {  // both exact: same distances
    const double a = index.distance_squared(c->queries[i]);
    const double b = own.closest(c->queries[i]).distance_squared;
    if (std::abs(a - b) > 1e-9 * (1.0 + a)) return state.SkipWithError("CGAL and own BVH disagree");
  }
  for (auto _ : state) {
    double sum = 0.0;
    for (const Vec3& q : c->queries) sum += index.distance_squared(q);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(c->queries.size()));
}

void own_parallel_queries(benchmark::State& state, const std::string& file, double scale) {
  const Case* c = load_case(file, scale);
  if (!c) return state.SkipWithError(("missing " + file).c_str());
  const ClosestPointIndex index(c->surface);
  for (auto _ : state) benchmark::DoNotOptimize(femesh::closest_points(index, c->queries));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(c->queries.size()));
}

void own_build(benchmark::State& state, const std::string& file, double scale) {
  const Case* c = load_case(file, scale);
  if (!c) return state.SkipWithError(("missing " + file).c_str());
  for (auto _ : state) benchmark::DoNotOptimize(ClosestPointIndex(c->surface));
  state.SetItemsProcessed(state.iterations() * c->surface.num_triangles());
}

void cgal_build(benchmark::State& state, const std::string& file, double scale) {
  const Case* c = load_case(file, scale);
  if (!c) return state.SkipWithError(("missing " + file).c_str());
  for (auto _ : state) benchmark::DoNotOptimize(CgalIndex(c->surface));
  state.SetItemsProcessed(state.iterations() * c->surface.num_triangles());
}

const std::string kFemur = "femur_r.vtp";
const std::string kBig = "iafemesh_surface2.vtk";

BENCHMARK_CAPTURE(own_queries, femur, kFemur, 1000.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cgal_queries, femur, kFemur, 1000.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(own_queries, iafemesh_surface2, kBig, 1.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cgal_queries, iafemesh_surface2, kBig, 1.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(own_parallel_queries, iafemesh_surface2, kBig, 1.0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(own_build, iafemesh_surface2, kBig, 1.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(cgal_build, iafemesh_surface2, kBig, 1.0)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
