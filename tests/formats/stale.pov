#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0,0,-5> look_at 0 right x*130 up y*2 }
background { rgb <0.2,0.4,0.6> }
box { <63.2,-5,0>,<63.8,5,1> pigment { rgb <1,0,0> } finish { ambient 1 diffuse 0 } }
