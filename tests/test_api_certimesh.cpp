// The public API (include/certimesh/certimesh.hpp, api/certimesh.cpp): a BatchFunction gives
// exactly the mesh the same function gives as a C++ CutFunction, whatever the batch size and
// thread count; errors leave as certimesh::Error with the CLI's messages; quality, write,
// read and the proof agree with the library.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "certimesh/certimesh.hpp"
#include "meshers/domains/cut_function.hpp"
#include "meshers/domains/evaluation_threads.hpp"
#include "meshers/stuffing/graded_stuffer.hpp"
#include "meshers/stuffing/uniform_stuffer.hpp"

namespace {

// A torus with no exact crossing: every cut is bisected, in lock step for the batch version.
double torus_value(double x, double y, double z) { return 0.4 - std::hypot(std::hypot(x, y) - 1.0, z); }

class TorusCut final : public certimesh::CutFunction {
 public:
  double value(const certimesh::Vec3d& p) const override { return torus_value(p.x, p.y, p.z); }
  certimesh::Box3 bounds() const override { return {{-1.5, -1.5, -0.5}, {1.5, 1.5, 0.5}}; }
  std::vector<certimesh::Vec3d> seeds() const override { return {{1, 0, 0}}; }
  std::string describe() const override { return "torus"; }
};

// The public mesh m is the library's mesh ref: the same points bit for bit, tetrahedra and
// boundary (a fatal failure on a different vertex count or position).
void expect_same_mesh(const certimesh::Mesh& m, const certimesh::TetMesh& ref) {
  ASSERT_EQ(m.points.size(), ref.vertices.size());
  for (size_t i = 0; i < m.points.size(); ++i) {
    const auto& v = ref.vertices[i];
    ASSERT_TRUE(m.points[i][0] == v.x && m.points[i][1] == v.y && m.points[i][2] == v.z) << i;
  }
  EXPECT_EQ(m.tets, ref.tets);
  EXPECT_EQ(m.boundary, ref.boundary);
}

certimesh::BatchFunction batch_torus(size_t batch, int64_t* calls) {
  certimesh::BatchFunction f;
  f.values = [calls](const double* p, size_t n, double* out) {
    ++*calls;  // one thread only in the test that reads it
    for (size_t k = 0; k < n; ++k) out[k] = torus_value(p[3 * k], p[3 * k + 1], p[3 * k + 2]);
  };
  f.lo = {-1.5, -1.5, -0.5};
  f.hi = {1.5, 1.5, 0.5};
  f.seeds = {{1, 0, 0}};
  f.name = "torus";
  f.batch = batch;
  return f;
}

TEST(PublicApi, BatchFunctionMeshEqualsTheCutFunctionMesh) {
  certimesh::stuffing::StuffingOptions o;
  o.spacing = 0.08;
  certimesh::set_evaluation_threads(1);
  const auto ref = certimesh::stuffing::stuff_uniform(TorusCut(), o);
  for (const auto& [batch, threads] : std::vector<std::pair<size_t, int>>{{1, 1}, {7, 2}, {1 << 16, 1}, {1 << 16, 2}}) {
    int64_t calls = 0;
    certimesh::StuffOptions s;
    s.spacing = 0.08;
    s.threads = threads;
    const certimesh::Mesh m = certimesh::stuff(batch_torus(batch, &calls), s);
    {
      SCOPED_TRACE("batch " + std::to_string(batch) + ", threads " + std::to_string(threads));
      expect_same_mesh(m, ref.mesh);
    }
    if (::testing::Test::HasFatalFailure()) return;
    const auto stats = nlohmann::json::parse(m.stats_json);
    EXPECT_EQ(stats["cut_function_evaluations"].get<int64_t>(), ref.stats.cut_function_evaluations);
    if (batch == (1 << 16) && threads == 1) {
      EXPECT_LT(calls * 200, ref.stats.cut_function_evaluations) << "not batched";
    }
  }
}

// Graded: the octree's probes come to the BatchFunction in batches too (ProbeValues' batch).
TEST(PublicApi, GradedBatchFunctionMeshEqualsTheCutFunctionMesh) {
  certimesh::stuffing::StuffingOptions o;
  o.spacing = 0.08;
  certimesh::set_evaluation_threads(1);
  const auto ref = certimesh::stuffing::stuff_graded(TorusCut(), o);
  for (const auto& [batch, threads] : std::vector<std::pair<size_t, int>>{{7, 2}, {1 << 16, 1}}) {
    int64_t calls = 0;
    certimesh::StuffOptions s;
    s.spacing = 0.08;
    s.threads = threads;
    s.graded = true;
    const certimesh::Mesh m = certimesh::stuff(batch_torus(batch, &calls), s);
    {
      SCOPED_TRACE("batch " + std::to_string(batch) + ", threads " + std::to_string(threads));
      expect_same_mesh(m, ref.mesh);
    }
    if (::testing::Test::HasFatalFailure()) return;
    if (threads == 1) {
      const auto stats = nlohmann::json::parse(m.stats_json);
      EXPECT_LT(calls * 100, stats["cut_function_evaluations"].get<int64_t>()) << "not batched";
    }
  }
}

TEST(PublicApi, ErrorsCarryTheCliMessages) {
  certimesh::StuffOptions o;
  o.shape = "sphere";
  o.cut = "exact";
  try {
    certimesh::stuff(o);
    FAIL() << "no error";
  } catch (const certimesh::Error& e) {
    EXPECT_STREQ(e.what(), "--cut must be bisection or linear, got 'exact'");
  }
  o.cut = "bisection";
  o.spacing = 0.1;
  o.cells_across = 10;
  EXPECT_THROW(certimesh::stuff(o), certimesh::Error);
  certimesh::StuffOptions bad;
  bad.shape = "no-such-shape";
  EXPECT_THROW(certimesh::stuff(bad), certimesh::Error);
  int64_t calls = 0;
  certimesh::StuffOptions with_shape;
  with_shape.shape = "sphere";
  EXPECT_THROW(certimesh::stuff(batch_torus(64, &calls), with_shape), certimesh::Error);
}

TEST(PublicApi, ExceptionsFromTheCallbackPropagate) {
  certimesh::BatchFunction f;
  f.values = [](const double*, size_t n, double*) {
    if (n > 10) throw std::runtime_error("callback failed");
  };
  f.seeds = {{0, 0, 0}};
  certimesh::StuffOptions o;
  o.threads = 2;
  EXPECT_THROW(certimesh::stuff(f, o), std::runtime_error);
  f.values = [](const double*, size_t n, double* out) {
    for (size_t k = 0; k < n; ++k) out[k] = std::nan("");
  };
  EXPECT_THROW(certimesh::stuff(f, o), certimesh::Error);
}

TEST(PublicApi, QualityWriteReadAgree) {
  certimesh::StuffOptions o;
  o.shape = "torus";
  o.spacing = 0.12;
  o.alpha_row = 2;
  certimesh::Mesh m = certimesh::stuff(o);
  const auto stats = nlohmann::json::parse(m.stats_json);
  auto q = nlohmann::json::parse(certimesh::quality(m));
  EXPECT_EQ(q["dihedral_deg"], stats["dihedral_deg"]);
  m.boundary.clear();  // the boundary the tetrahedra imply
  q = nlohmann::json::parse(certimesh::quality(m));
  EXPECT_EQ(q["boundary_triangles"], stats["boundary_triangles"]);
  const auto path = std::filesystem::temp_directory_path() / "certimesh-api-test.msh";
  certimesh::write(m, path.string());
  const certimesh::Mesh r = certimesh::read(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(r.points, m.points);
  EXPECT_EQ(r.tets, m.tets);
  EXPECT_THROW(certimesh::write(m, "/nonexistent-dir/x.vtu"), certimesh::Error);
  m.tets.push_back({0, 1, 2, int32_t(m.points.size())});
  EXPECT_THROW(certimesh::quality(m), certimesh::Error);
}

TEST(PublicApi, ProveRowTwo) {
  certimesh::ProveOptions o;
  o.rows = {2};
  const auto j = nlohmann::json::parse(certimesh::prove_table_3_2(o));
  ASSERT_EQ(j["rows"].size(), 1u);
  EXPECT_EQ(j["rows"][0]["row"], 2);
  EXPECT_TRUE(j["rows"][0]["min_dihedral"]["matches_published"].get<bool>());
  o.rows = {15};  // rows 1-13 and certimesh's row 14 exist
  EXPECT_THROW(certimesh::prove_table_3_2(o), certimesh::Error);
  o.rows = {2};
  o.arith = "quad";
  EXPECT_THROW(certimesh::prove_table_3_2(o), certimesh::Error);
}

}  // namespace
