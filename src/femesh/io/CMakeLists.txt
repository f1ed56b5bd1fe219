# sources of femesh/io
