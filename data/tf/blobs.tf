# For the generated gen:blobs volume: the torus faint and blue, the atoms'
# cores warm and nearly opaque.
# scalar  r     g     b     opacity (per voxel unit)
20        0.20  0.30  0.90  0.00
60        0.20  0.50  1.00  0.02
120       0.30  0.90  0.50  0.06
200       1.00  0.70  0.20  0.20
255       1.00  0.95  0.80  0.60
