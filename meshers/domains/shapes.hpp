// Built-in analytic cut functions and CSG combinators.
//
//   sphere(r=1)                 centred at the origin, f = r − |p|
//   torus(R=1, r=0.4)           around the z axis
//   box(hx=1, hy=hx, hz=hx)     centred at the origin
//   gyroid(period=1, radius=1)  the solid {g > 0} of a gyroid, clipped to a ball
//   torture(seed=1, radius=1)   Fig. 3.13: a hash of p gives a pseudo-random value whose
//                               chance of being positive falls linearly to 0 at `radius`
//   union(A, B, ...), intersection(A, B, ...), difference(A, B)
//   translate(x, y, z, A), scale(s, A)
#pragma once
#include <string>

#include "meshers/domains/cut_function.hpp"

namespace certimesh {

// Parses a shape expression such as "difference(sphere, translate(0,0,0.5,sphere(0.5)))".
// Throws InputError naming the offending position on a malformed or unknown expression.
CutFunctionPtr make_shape(const std::string& expression);

// The names `make_shape` knows, for help texts.
std::string shape_help();

}  // namespace certimesh
