// A cut function over a 3-D image (NRRD or MetaImage, meshers/io/volume_image.hpp).
//
// Voxel (i,j,k) is a sample at its centre, world origin + spacing·(i,j,k), of a grid value g:
//   scalar mode (iso V):   g = I − V       (positive inside: the domain is {I ≥ V});
//                          inverted: g = V − I (the domain is {I ≤ V})
//   label mode (label L):  g = [I == L] − ½ (so the surface lies halfway between voxels of
//                          label L and the others); inverted: ½ − [I == L]
// and f is the trilinear interpolation of g. The grid is padded by one layer of voxels
// all round whose values are the nearest border voxel's, made negative: min(g, −δ), with
// δ = ½ for labels and δ = 10⁻⁶·max|g| for scalars; beyond the padded grid f is the value at
// the nearest point of it (clamping), so f < 0 outside bounds() and the domain is bounded.
//
// range(box): the min and max of the grid values the box's cells touch, one ulp outward.
// Trilinear interpolation is a convex combination of a cell's 8 values, so it stays within
// them (value() clamps every lerp to its endpoints, so the computed f does too).
//
// lipschitz(): in a cell, ∂f/∂x_a is a convex combination (weights of the other two
// coordinates) of the cell's four edge differences along axis a divided by |spacing_a|, so
// |∂f/∂x_a| ≤ D_a/|s_a| with D_a the largest difference of neighbouring grid values along a;
// f is continuous and piecewise smooth, hence Lipschitz with L = √Σ(D_a/s_a)², which is at
// most √3·max D_a / min |s_a| (the simpler, coarser bound); clamping outside is a projection (1-
// Lipschitz), so L holds everywhere. We report √Σ(D_a/s_a)² rounded up by a relative 1e-9.
//
// seeds(): the centre of the largest-g voxel of each 6-connected component of voxels with
// g > 0. Every component of {f > 0} contains such a voxel (along each axis line through a
// cell f is linear, so one can climb to a cell corner without f decreasing) and a 6-connected
// component lies in one component of {f > 0} (f is linear and positive on the edge between
// two positive voxels), so there is at least one seed per component.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "meshers/domains/cut_function.hpp"
#include "meshers/io/volume_image.hpp"

namespace certimesh {

// Exactly one of iso and label; throws InputError otherwise, for a non-finite iso, or if no
// voxel is inside (the label does not occur, or no voxel is above the iso-value).
// `name` appears in describe().
CutFunctionPtr make_image_cut_function(const VolumeImage& image, std::optional<double> iso, std::optional<int64_t> label,
                                       bool invert = false, const std::string& name = "image");
// Reads the image (.nrrd .nhdr .mha .mhd) first.
CutFunctionPtr make_image_cut_function(const std::string& path, std::optional<double> iso, std::optional<int64_t> label,
                                       bool invert = false);

}  // namespace certimesh
