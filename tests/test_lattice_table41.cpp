// Table 4.1 (verifier/lattice/table41.hpp) against the thesis's printed table, and the
// mutations that a wrong enumeration would survive: shrunk radius, mis-scaled coarser lattice.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "verifier/lattice/table41.hpp"

namespace {
using namespace certimesh;
using namespace certimesh::verifier::lattice;
namespace lat = certimesh::lattice;

struct ThesisRow {
  const char* lattice;
  const char* min;
  const char* max;
  const char* ratio;
  bool same;
  std::array<Vec3i, 4> example;
};
// Table 4.1 as printed (thesis p. 4.4; examples in SC_0 or BCC_1 coordinates).
const std::vector<ThesisRow> kThesis = {
    {"SC", "30.0000", "120.0000", "1.1180", true, {{{0, 0, 0}, {0, 0, 1}, {0, 2, 0}, {1, 1, 1}}}},
    {"SC", "30.0000", "135.0000", "0.7906", true, {{{0, 0, 1}, {0, 1, 2}, {0, 2, 1}, {1, 1, 0}}}},
    {"SC", "35.2644", "125.2644", "0.8660", false, {{{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {1, 1, 1}}}},
    {"SC", "35.2644", "90.0000", "1.1180", true, {{{0, 0, 0}, {0, 0, 1}, {0, 2, 1}, {1, 1, 1}}}},
    {"SC", "45.0000", "90.0000", "0.8660", false, {{{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {1, 1, 1}}}},
    {"SC", "45.0000", "90.0000", "1.1180", true, {{{0, 0, 0}, {0, 0, 2}, {0, 1, 1}, {1, 1, 1}}}},
    {"SC", "48.1897", "90.0000", "1.1180", true, {{{0, 0, 0}, {0, 1, 1}, {1, 0, 2}, {1, 1, 1}}}},
    {"SC", "54.7356", "109.4712", "0.7071", true, {{{0, 0, 1}, {0, 1, 0}, {0, 1, 2}, {1, 1, 1}}}},
    {"SC", "54.7356", "90.0000", "0.8660", false, {{{0, 0, 1}, {0, 1, 0}, {0, 1, 1}, {1, 1, 1}}}},
    {"SC", "60.0000", "90.0000", "0.6455", true, {{{0, 0, 1}, {0, 2, 1}, {1, 1, 0}, {1, 1, 2}}}},
    {"SC", "70.5288", "70.5288", "0.6124", false, {{{0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {1, 1, 1}}}},
    {"BCC", "35.2644", "125.2644", "0.8660", true, {{{0, 0, 0}, {0, 0, 2}, {0, 2, 0}, {2, 2, 2}}}},
    {"BCC", "45.0000", "120.0000", "0.8660", true, {{{0, 0, 2}, {0, 2, 2}, {1, 1, 1}, {2, 2, 2}}}},
    {"BCC", "45.0000", "90.0000", "0.8660", true, {{{0, 0, 0}, {0, 0, 2}, {0, 2, 2}, {2, 2, 2}}}},
    {"BCC", "54.7356", "90.0000", "0.8660", true, {{{0, 0, 2}, {0, 2, 0}, {0, 2, 2}, {2, 2, 2}}}},
    {"BCC", "60.0000", "90.0000", "0.6455", false, {{{0, 2, 2}, {1, 1, 1}, {1, 1, 3}, {2, 2, 2}}}},
    {"BCC", "70.5288", "70.5288", "0.6124", true, {{{0, 0, 2}, {0, 2, 0}, {2, 0, 0}, {2, 2, 2}}}},
};

const Table41& computed() {
  static const Table41 t = table41();
  return t;
}

TEST(LatticeTable41, ReproducesThesisExactly) {
  const auto& t = computed();
  ASSERT_EQ(t.parts.size(), 2u);
  std::vector<const Table41Row*> rows;
  for (const auto& p : t.parts)
    for (const auto& r : p.rows) rows.push_back(&r);
  ASSERT_EQ(rows.size(), 17u);
  std::vector<bool> used(rows.size(), false);
  for (const auto& th : kThesis) {
    const auto key = congruence_key(Tet{th.example});
    int match = -1;
    for (size_t i = 0; i < rows.size(); ++i)
      if (!used[i] && rows[i]->lattice == th.lattice && congruence_key(rows[i]->example) == key) match = int(i);
    ASSERT_GE(match, 0) << th.lattice << " row with example congruent to the thesis's " << th.min << "/" << th.max << " not found";
    used[match] = true;
    const auto& r = *rows[match];
    EXPECT_EQ(r.min_dihedral.str(), th.min);
    EXPECT_EQ(r.max_dihedral.str(), th.max);
    EXPECT_EQ(r.radius_edge.str(), th.ratio);
    EXPECT_EQ(r.same_lattice_inside, th.same) << th.min << "/" << th.max;
    EXPECT_FALSE(r.same_lattice_inside_mixed);
  }
}

// The thesis's examples: all but two are placements with no coarser point inside. The
// printed examples of SC rows 30/135 and 60/90 have the BCC_1 point (1,1,1) strictly inside
// their circumsphere; a translate by an SC_0 vector is empty (the row is right, the
// printed placement is not one of its empty placements).
TEST(LatticeTable41, ThesisExamplesAreEmptyUpToTranslation) {
  std::vector<std::string> nonempty;
  for (const auto& th : kThesis) {
    const bool sc = std::string(th.lattice) == "SC";
    const auto fine = sc ? lat::SC(0) : lat::BCC(1), coarse = sc ? lat::BCC(1) : lat::SC(1);
    if (lattice_point_strictly_inside(circumsphere(Tet{th.example}), coarse, 0)) nonempty.push_back(std::string(th.lattice) + " " + th.min + "/" + th.max);
    bool some_empty = false;
    for (const Vec3i& r : lat::coset_representatives(fine, coarse, 0)) {
      Tet t{th.example};
      for (auto& v : t.v) v = v + r;
      some_empty = some_empty || !lattice_point_strictly_inside(circumsphere(t), coarse, 0);
    }
    EXPECT_TRUE(some_empty) << th.min << "/" << th.max;
  }
  EXPECT_EQ(nonempty, (std::vector<std::string>{"SC 30.0000/135.0000", "SC 60.0000/90.0000"}));
}

// Every row is a tetrahedron of its lattice and empty of the coarser lattice.
TEST(LatticeTable41, RowsAreValid) {
  for (const auto& p : computed().parts)
    for (const auto& r : p.rows) {
      for (const auto& v : r.example.v) EXPECT_TRUE(lat::contains(p.fine, v, p.unit));
      EXPECT_FALSE(lattice_point_strictly_inside(circumsphere(r.example), p.coarse, p.unit));
    }
}

// A shrunk radius bound misses rows (those with circumradius √5/2 for SC).
TEST(LatticeTable41, ShrunkRadiusMissesRows) {
  const auto full = computed().parts[0].rows.size();
  const auto shrunk = table41_part({lat::SC(0), std::nullopt, 0, Ratio::make(1, 1)});
  EXPECT_LT(shrunk.rows.size(), full);
  EXPECT_EQ(shrunk.rows.size(), 5u);  // the six rows of circumradius √5/2 are gone
  const auto bcc = table41_part({lat::BCC(1), std::nullopt, 0, Ratio::make(11, 4)});
  EXPECT_LT(bcc.rows.size(), computed().parts[1].rows.size());
}

// A mis-scaled coarser lattice changes the table.
TEST(LatticeTable41, MisScaledCoarserLatticeChangesTable) {
  const auto& good = computed().parts[0];
  const auto sc1 = table41_part({lat::SC(0), lat::SC(1), 0, std::nullopt});     // SC_1 instead of BCC_1
  const auto fcc1 = table41_part({lat::SC(0), lat::FCC(1), -1, std::nullopt});  // FCC_1 instead of BCC_1
  EXPECT_NE(sc1.rows.size(), good.rows.size());
  EXPECT_NE(fcc1.rows.size(), good.rows.size());
  const auto bcc_sc0 = table41_part({lat::BCC(1), lat::SC(2), 0, std::nullopt});  // SC_2 instead of SC_1
  EXPECT_NE(bcc_sc0.rows.size(), computed().parts[1].rows.size());
}

// Scaling: the table for SC_0 on the doubled grid, and for BCC_0 (coarser SC_0), are the
// same congruence classes as for SC_0 / BCC_1 on the unit grid.
TEST(LatticeTable41, ScaleInvariant) {
  const auto a = table41_part({lat::BCC(0), std::nullopt, -1, std::nullopt});
  ASSERT_EQ(a.rows.size(), computed().parts[1].rows.size());
  for (size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_EQ(a.rows[i].min_dihedral.str(), computed().parts[1].rows[i].min_dihedral.str());
    EXPECT_EQ(a.rows[i].radius_edge.str(), computed().parts[1].rows[i].radius_edge.str());
  }
}

}  // namespace
