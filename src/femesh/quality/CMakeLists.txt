# sources of femesh/quality
