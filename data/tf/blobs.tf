# For the generated gen:blobs volume: the torus faint and blue, the atoms'
# cores warm and nearly opaque.
# scalar  r     g     b     opacity (per voxel unit)
15        0.20  0.30  0.90  0.00
50        0.20  0.55  1.00  0.04
110       0.30  0.90  0.50  0.10
190       1.00  0.70  0.20  0.30
255       1.00  0.95  0.80  0.70
