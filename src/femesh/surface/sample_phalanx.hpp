// A phalanx-like test bone generated in code, needing no data file.
//
// A surface of revolution about the x axis (the long axis), deformed:
//   - the radius is narrow along the shaft and flares towards both ends;
//   - the proximal end (x < 0) is a wide base with a shallow cup (a concave
//     articular facet) on its end face;
//   - the distal end (x > 0), the head, carries two condyles side by side
//     along y: a cos(2θ) modulation of the radius that leaves a groove on the
//     dorsal (+z) and palmar (-z) sides;
//   - the cross-section is wider (y) than high (z), and the shaft bows towards
//     +z (a shear z += f(x), which keeps the surface free of self-intersection).
// So it is not symmetric across x or z and its principal axes are well
// defined. With the default length: about 40 × 12 × 10 mm (x × y × z), all
// sizes in proportion to options.length.
// Output: closed, manifold, genus 0, counter-clockwise seen from outside
// (positive signed volume); one pole vertex at each end, `resolution` points
// around and `resolution` - 1 rings between the poles:
// #P = r (r - 1) + 2, #T = 2 r (r - 1) for r = resolution. Units mm.
// Complexity O(resolution^2). Throws InputError unless length is finite and
// > 0 and 8 <= resolution <= 4096.
#pragma once

#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

struct SamplePhalanxOptions {
  double length = 40.0;  // mm, along x
  int resolution = 64;   // points around the axis, and rings from end to end
};

TriangleSurface make_sample_phalanx(const SamplePhalanxOptions& options = {});

}  // namespace femesh
