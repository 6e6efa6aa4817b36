#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0,0,-5> look_at 0 right x*140 up y*2 }
background { rgb <0.2,0.4,0.6> }
box { <-70,-5,0>,<58,5,1> pigment { rgb <0.9,0.9,0> } finish { ambient 1 diffuse 0 } }
box { <58,-5,0>,<60,5,1> pigment { rgb <1,0,0> } finish { ambient 1 diffuse 0 } }
box { <60,-5,0>,<65,5,1> pigment { gradient x color_map { [0 rgb 0][1 rgb 1] } scale 5 translate 60*x } finish { ambient 1 diffuse 0 } }
