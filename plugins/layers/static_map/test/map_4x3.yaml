# 4 x 3 cells of 0.5 m; lower-left corner at (-1, 2). The image path is relative to this file.
image: map_4x3.pgm
resolution: 0.5
origin: [-1.0, 2.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
