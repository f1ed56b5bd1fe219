# sources of femesh/surface
