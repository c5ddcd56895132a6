// Meshes a built-in sphere and a cut function of our own (a torus, evaluated in batches),
// prints their dihedral-angle ranges, writes a .vtu, and proves row 2 of Table 3.2.
#include <certimesh/certimesh.hpp>

#include <cmath>
#include <cstdio>

int main() {
  try {
    certimesh::StuffOptions o;
    o.shape = "sphere";
    o.spacing = 0.1;
    o.alpha_row = 2;
    const certimesh::Mesh sphere = certimesh::stuff(o);
    std::printf("sphere: %zu tetrahedra; quality %s\n", sphere.tets.size(), certimesh::quality(sphere).substr(0, 120).c_str());

    // README:begin (README.md "Use from C++" shows this part; python/tests/test_readme.py checks it)
    certimesh::BatchFunction torus;
    torus.values = [](const double* p, size_t n, double* out) {
      for (size_t k = 0; k < n; ++k) {
        const double x = p[3 * k], y = p[3 * k + 1], z = p[3 * k + 2];
        const double q = std::hypot(x, y) - 1.0;
        out[k] = 0.4 - std::hypot(q, z);  // positive inside
      }
    };
    torus.lo = {-1.5, -1.5, -0.5};
    torus.hi = {1.5, 1.5, 0.5};
    torus.seeds = {{1.0, 0.0, 0.0}};
    torus.name = "my torus";
    certimesh::StuffOptions t;
    t.spacing = 0.1;
    const certimesh::Mesh mesh = certimesh::stuff(torus, t);
    certimesh::write(mesh, "torus.vtu");
    // README:end
    std::printf("torus: %zu tetrahedra written to torus.vtu\n", mesh.tets.size());

    certimesh::ProveOptions p;
    p.rows = {2};
    const std::string proof = certimesh::prove_table_3_2(p);
    std::printf("Table 3.2 row 2: %s ...\n", proof.substr(0, 80).c_str());
    return 0;
  } catch (const certimesh::Error& e) {
    std::fprintf(stderr, "certimesh: %s\n", e.what());
    return 2;
  }
}
