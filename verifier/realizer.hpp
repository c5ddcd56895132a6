// The realizer: a proof witness (a case and its parameters) turned into a lattice
// configuration — prescribed values at lattice points and zero crossings on edges — on
// which the real stuffing mesher emits the witness tetrahedron.
//
// Construction: + vertices get +1, − vertices −1, an unwarped 0 vertex 0; a warped 0
// vertex v at fraction s toward neighbour Q gets the sign opposite to Q's, with the cut on
// edge vQ prescribed at s; cut-point vertices get their witness fraction. Every other grid
// neighbour of a tetrahedron vertex takes the sign that puts no cut next to it (a + vertex's
// neighbours +, a warped vertex's neighbours its original sign); where two wishes collide
// the edge's cut is prescribed where it violates no tetrahedron vertex. The tetrahedron's
// vertices come first in the warping order (warped ones before the 0-labelled vertices they
// warp toward). Open segment ends are approached within 1e-9 of the segment's length.
#pragma once
#include <array>
#include <string>

#include "cases/enumerator.hpp"
#include "mesh/tet_mesh.hpp"
#include "meshers/domains/lattice_config.hpp"
#include "verifier/angle_problem.hpp"

namespace certimesh::verifier {

struct Realization {
  LatticeConfig config;
  std::array<double, 4> s{};       // parameter along each case vertex's segment
  std::array<Vec3d, 4> position{}; // expected vertex positions, doubled coordinates
};

// Parameters of every case vertex for a witness of problem p at λ (vertices outside the
// problem take an interior point of their segment).
std::array<double, 4> witness_parameters(const AngleProblem& p, const cases::TetCase& c, const std::array<double, 3>& lambda,
                                         const cases::RowSpec& row);

Realization realize(const cases::TetCase& c, const std::array<double, 4>& s, const cases::RowSpec& row);

struct Replay {
  bool found = false;       // the mesher emitted a tetrahedron at the expected positions
  double angle_deg = 0;     // the witness angle measured on that tetrahedron (double)
  std::string why;          // when not found
};
// The first tetrahedron of mesh from index `from` on with a vertex within 1e-9 (L1) of each
// want[k], −1 if none; P[k] gets that vertex's position.
int64_t emitted_at(const TetMesh& mesh, const std::array<Vec3d, 4>& want, std::array<Vec3d, 4>* P, int64_t from = 0);

// The problem's angle (degrees, double) on a tetrahedron whose vertex k is P[k] (the
// case's vertex order): what a replay measures on the emitted tetrahedron.
double witness_angle_deg(const AngleProblem& p, const std::array<Vec3d, 4>& P);

// Runs the uniform mesher (spacing 1, origin 0) on the configuration and measures the
// problem's angle on the emitted tetrahedron.
Replay replay(const Realization& r, const AngleProblem& p, const cases::RowSpec& row, bool keep_quadruple_zero);

}  // namespace certimesh::verifier
