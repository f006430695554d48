# decreasing values: must be rejected
0.5 1 1 1 0.1
0.2 1 1 1 0.3
