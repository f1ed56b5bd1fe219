# sources of femesh/blocks
