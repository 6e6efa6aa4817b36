#!/bin/sh
# mesh2.sh - write a scene with one mesh2 of about NTRI triangles (default
# 1,000,000): a K x K vertex height field, two triangles per cell, seen
# from above with one light.
#   sh tools/bench/mesh2.sh [NTRI] > mesh.scene
set -eu
NTRI=${1:-1000000}
awk -v ntri="$NTRI" 'BEGIN {
	k = int(sqrt(ntri / 2)) + 1          # cells per side
	if (k < 1) k = 1
	v = k + 1                            # vertices per side
	print "#version 3.7;"
	print "global_settings { assumed_gamma 1 }"
	print "camera { location <0, 1.6, -1.2> look_at <0, 0, 0> angle 60 }"
	print "light_source { <2, 4, -3> color rgb 1 }"
	print "mesh2 {"
	printf "  vertex_vectors { %d", v * v
	for (j = 0; j < v; j++)
		for (i = 0; i < v; i++) {
			x = i / k - 0.5; z = j / k - 0.5
			y = 0.05 * sin(x * 25) * cos(z * 19)
			printf ",\n    <%.6f, %.6f, %.6f>", x, y, z
		}
	print "\n  }"
	printf "  face_indices { %d", 2 * k * k
	for (j = 0; j < k; j++)
		for (i = 0; i < k; i++) {
			a = j * v + i; b = a + 1; c = a + v; d = c + 1
			printf ",\n    <%d, %d, %d>, <%d, %d, %d>", a, b, d, a, d, c
		}
	print "\n  }"
	print "  pigment { rgb <0.8, 0.6, 0.4> }"
	print "}"
}'
