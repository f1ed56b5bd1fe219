# sources of femesh/mesh
