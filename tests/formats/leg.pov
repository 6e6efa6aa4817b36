camera { orthographic location <0,0,-5> look_at 0 right x*4 up y*3 }
box { <-3,-3,0>,<3,3,1> pigment { rgb <0.5,0.2,2.0> } finish { ambient 1 diffuse 0 } }
