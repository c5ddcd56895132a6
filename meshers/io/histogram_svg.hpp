// Dihedral-angle histogram as a self-contained SVG, in the style of the thesis's Fig. 3.7:
// 2° bins over [0°, 180°]; blue bars at full scale, clipped at the top of the plot, and for
// the clipped (tall) bins a red bar at 1/20 of the height, so the 60° and 90° peaks stay
// readable ("multiply the heights of the red bars by 20"). Axis ticks every 30°; the
// extreme dihedral angles are marked and printed in the caption.
#pragma once
#include <string>

#include "mesh/mesh_quality.hpp"

namespace certimesh {

// The SVG document.
std::string dihedral_histogram_svg(const MeshQuality& q, const std::string& title);
// Writes it to path; throws InputError naming the path if it cannot be written.
void write_dihedral_histogram_svg(const MeshQuality& q, const std::string& path, const std::string& title);

}  // namespace certimesh
