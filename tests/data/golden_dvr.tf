# Transfer function of the DVR golden image: value r g b alpha (alpha per lattice spacing h).
0.10  0.20 0.40 1.00  0.00
0.35  0.30 0.80 0.60  0.05
0.70  1.00 0.80 0.30  0.20
1.00  1.00 1.00 1.00  0.60
