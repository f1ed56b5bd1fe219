// Tests of write_model_vtu: meshio reads both parts' cells, the part, block and
// material arrays, and one 0/1 array per set.
#include "femesh/io/write_model_vtu.hpp"

#include <gtest/gtest.h>

#include "io_test_support.hpp"
#include "model_test_support.hpp"

namespace femesh {
namespace {

TEST(IoWriteModelVtu, MeshioReadsCellsAndArrays) {
  if (!test::have_meshio()) GTEST_SKIP() << "meshio (Debian python3-meshio) is not installed";
  test::TempDir dir;
  const FeModel m = test::two_part_model();
  write_model_vtu(dir / "m.vtu", m);
  std::string out;
  const int status =
      test::run_python("import meshio, numpy as np\nm = meshio.read('" + (dir / "m.vtu").string() +
                           "')\n"
                           "print(len(m.points), [(c.type, len(c.data)) for c in m.cells])\n"
                           "cd = {k: np.concatenate(v) for k, v in m.cell_data.items()}\n"
                           "print(list(cd['part_id']).count(1), list(cd['material_id']).count(1), "
                           "sorted(set(cd['block_id'])))\n"
                           "print(sorted((k, int(v.sum())) for k, v in cd.items() if k not in "
                           "('part_id', 'block_id', 'material_id')))\n"
                           "print(sorted((k, int(v.sum())) for k, v in m.point_data.items()))\n",
                       out);
  ASSERT_EQ(status, 0) << out;
  std::string node_sets = "[";
  std::vector<std::pair<std::string, size_t>> sets;
  for (const NodeSet& s : m.node_sets) sets.emplace_back(s.name, s.nodes.size());
  std::sort(sets.begin(), sets.end());
  for (size_t i = 0; i < sets.size(); ++i) {
    node_sets += (i ? ", ('" : "('") + sets[i].first + "', " + std::to_string(sets[i].second) + ")";
  }
  EXPECT_EQ(out, std::to_string(m.num_nodes()) +
                     " [('hexahedron', 12), ('hexahedron20', 8)]\n8 8 [0, 1]\n"
                     "[('left_elements', 12), ('right_elements', 8)]\n" +
                     node_sets + "]\n");
}

}  // namespace
}  // namespace femesh
