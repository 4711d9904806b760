# neghip with the dissertation's 10-200 window (section 3.2): voxels in
# [10, 200] are interesting, everything outside is transparent.
# scalar  r     g     b     opacity (per voxel unit)
10        0.10  0.20  0.90  0.00
40        0.10  0.50  1.00  0.03
90        0.20  0.90  0.40  0.08
150       1.00  0.75  0.20  0.25
200       1.00  0.25  0.10  0.50
200       1.00  0.25  0.10  0.00
