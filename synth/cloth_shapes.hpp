// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Simple cloth pieces for tests and benchmarks of the simulator (real
// garments come from the garment components): a flat sheet, an A-line tube
// skirt with a back seam, and a two-panel sleeveless top (front and back with
// shoulder and side seams), placed around the body by its landmarks.

#include "synth/cloth.hpp"
#include "synth/landmarks.hpp"

#include <functional>

namespace nt::synth {

// A width x height sheet, rest in the XY plane (origin at its centre), vertices
// every spacing_cm; placed by `place` (rest point -> world), identity if empty.
ClothMesh sheet(double width_cm, double height_cm, double spacing_cm,
                const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& place = {});

// Top at the waist, circumference between waist and hip so that the hips hold
// it, flaring to clear the hips; the back seam starts open by gap_cm.
ClothMesh tube_skirt(const Landmarks& body, double length_cm, double spacing_cm, double gap_cm = 3);

// Front and back panels wrapped around the torso at a distance, with a scooped
// neck, armholes, shoulder straps to be sewn over the shoulders and sides to
// be sewn from the hem to below the armpit.
ClothMesh two_panel_top(const Landmarks& body, double spacing_cm);

// Perimeter of the ellipse with semi-axes a, b (Ramanujan's approximation).
double ellipse_perimeter(double a, double b);

}  // namespace nt::synth
