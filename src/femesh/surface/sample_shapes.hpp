// Test shapes of other topologies than a ball, generated in code (as
// sample_phalanx), for the grid method's tests, benchmarks and label maps.
// All closed, manifold, counter-clockwise seen from outside, in mm.
//
// make_torus: a ring torus about z, tube radius r around the circle of radius
//   R (genus 1, Euler characteristic 0); `resolution` points around the tube
//   and 2 x resolution around the axis. Volume 2 pi^2 R r^2.
// make_thin_ring: a ring about z of height `height` whose wall is `wall` thick
//   radially (mid radius R): the profile a superellipse |x/a|^4 + |z/b|^4 = 1,
//   so the wall is flat-sided and thin (genus 1).
// make_double_torus: two tori of radii R, r side by side along x, merged
//   where they overlap (a smooth union), genus 2 (Euler characteristic -2).
// make_vertebra_like: a vertebra-like ring (genus 1): a body (a flattened
//   cylinder in front, -y), an arch around the vertebral foramen behind it,
//   and three processes off the arch: a spinous one backwards and down (+y,
//   -z) and two transverse ones sideways (+-x). About 50 x 55 x 25 mm.
// The implicit shapes are triangulated at spacing `h` (implicit_surface.hpp).
// Each throws InputError for sizes that are not positive or resolutions below 8.
#pragma once

#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

TriangleSurface make_torus(double R = 20.0, double r = 7.0, int resolution = 48);
TriangleSurface make_thin_ring(double R = 20.0, double wall = 2.5, double height = 12.0,
                               int resolution = 64);
TriangleSurface make_double_torus(double R = 10.0, double r = 4.0, double h = 0.5);
TriangleSurface make_vertebra_like(double h = 0.6);

}  // namespace femesh
