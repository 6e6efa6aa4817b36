#!/bin/sh
# grid.sh - the N x N sphere grid of make bench (tools/bench.sh): N*N spheres
# of random colours over a reflecting plane, two lights.
#   sh tools/bench/grid.sh N > grid.scene
set -eu
N=${1:-100}
cat <<SC
#version 3.7;
global_settings { assumed_gamma 1 }
#declare N = $N;
#declare R = seed(7);
camera { location <0, N*0.9, -N*1.2> look_at <0, 0, N*0.1> right x*4/3 angle 60 }
light_source { <N, N*2, -N> color rgb 1 }
light_source { <-N, N, -N*0.5> color rgb 0.5 }
plane { y, -0.5 pigment { rgb <0.7, 0.7, 0.7> } finish { reflection 0.15 } }
#declare I = 0;
#while (I < N)
  #declare J = 0;
  #while (J < N)
    sphere { <I - N/2, 0, J - N/2>, 0.4
      pigment { rgb <rand(R), rand(R), rand(R)> }
      finish { phong 0.8 reflection 0.15 } }
    #declare J = J + 1;
  #end
  #declare I = I + 1;
#end
SC
