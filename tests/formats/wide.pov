#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0,0,-5> look_at 0 right x*4 up y*3 }
box { <-2,-1.5,0>,<0,1.5,1> pigment { gradient x color_map { [0 rgb 0][1 rgb <1,0.5,0.2>] } scale 2 translate -2*x } finish { ambient 1 diffuse 0 } }
box { <0,-1.5,0>,<2,1.5,1> pigment { rgb <0.3,0.6,0.9> } finish { ambient 1 diffuse 0 } }
