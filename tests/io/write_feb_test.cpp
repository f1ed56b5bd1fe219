// Tests of write_feb: the .feb is well-formed XML (Python's parser) whose
// sections and counts match the model.
#include "femesh/io/write_feb.hpp"

#include <gtest/gtest.h>

#include "femesh/core/error.hpp"
#include "io_test_support.hpp"
#include "model_test_support.hpp"

namespace femesh {
namespace {

TEST(IoWriteFeb, WellFormedWithTheModelsCounts) {
  test::TempDir dir;
  const FeModel m = test::two_part_model();
  write_feb(dir / "m.feb", m);
  std::string out;
  const int status = test::run_python(
      "import xml.etree.ElementTree as ET\n"
      "r = ET.parse('" +
          (dir / "m.feb").string() +
          "').getroot()\n"
          "print(r.tag, r.get('version'), [c.tag for c in r])\n"
          "mesh = r.find('Mesh')\n"
          "print(sum(len(n) for n in mesh.findall('Nodes')))\n"
          "print([(e.get('type'), e.get('name'), len(e)) for e in mesh.findall('Elements')])\n"
          "ids = lambda t: [int(x) for x in t.replace('\\n', '').split(',')]\n"
          "print([(s.get('name'), len(ids(s.text))) for s in mesh.findall('NodeSet')])\n"
          "print([(s.get('name'), len(ids(s.text))) for s in mesh.findall('ElementSet')])\n"
          "print([(s.get('name'), len(s), s[0].tag) for s in mesh.findall('Surface')])\n"
          "print([(d.get('name'), d.get('mat')) for d in r.find('MeshDomains')])\n"
          "print([(b.get('type'), b.get('node_set')) for b in r.iter('bc')])\n"
          "print([(l.tag, l.get('type')) for l in r.find('Step').iter() if l.tag in ('nodal_load', "
          "'surface_load')])\n"
          "print([len(d) for d in r.find('MeshData')])\n",
      out);
  ASSERT_EQ(status, 0) << out;
  std::istringstream in(out);
  std::vector<std::string> l;
  for (std::string s; std::getline(in, s);) l.push_back(s);
  ASSERT_EQ(l.size(), 10u) << out;
  EXPECT_EQ(l[0],
            "febio_spec 4.0 ['Module', 'Control', 'Material', 'Mesh', 'MeshDomains', 'MeshData', "
            "'Boundary', 'Step', 'LoadData', 'Output']");
  EXPECT_EQ(l[1], std::to_string(m.num_nodes()));
  EXPECT_EQ(l[2], "[('hex8', 'left_elements', 12), ('hex20', 'right_elements', 8)]");
  std::string sets = "[";
  for (const NodeSet& s : m.node_sets)
    sets += "('" + s.name + "', " + std::to_string(s.nodes.size()) + "), ";
  EXPECT_EQ(l[3], sets + "('step1_force1', 2)]");
  EXPECT_EQ(l[4], "[('left_elements', 12), ('right_elements', 8)]");
  EXPECT_EQ(l[5], "[('left_boundary', " + std::to_string(m.surfaces[0].faces.size()) +
                      ", 'quad4'), ('right_boundary', 24, 'quad8')]");
  EXPECT_EQ(l[6], "[('left_elements', 'bone'), ('right_elements', 'implant')]");
  EXPECT_EQ(l[7],
            "[('zero displacement', 'fixed'), ('prescribed displacement', 'right_surface_nodes')]");
  EXPECT_EQ(l[8], "[('nodal_load', 'nodal_force'), ('surface_load', 'pressure')]");
  EXPECT_EQ(l[9], "[2]");
}

TEST(IoWriteFeb, RotationalDofIsAnError) {
  test::TempDir dir;
  FeModel m = test::two_part_model();
  m.boundaries.push_back({"fixed", 4, 6, 0});
  EXPECT_THROW(write_feb(dir / "m.feb", m), InputError);
  EXPECT_EQ(dir.num_entries(), 0u);
}

}  // namespace
}  // namespace femesh
