#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0,0,-5> look_at 0 right x*4 up y*3 }
background { rgbt <0.1,0.2,0.3,0.5> }
#declare N=0;
#while (N<12)
 box { <-2+N/3,-1.5,0>,<-2+(N+1)/3,0,1> pigment { rgb <N/11, 1-N/11, 0.5*N/11> } finish { ambient 1 diffuse 0 } }
 box { <-2+N/3,0,0>,<-2+(N+1)/3,1.5,1> pigment { rgbt <N/6, 0.3, 1-N/11, N/11> } finish { ambient 1 diffuse 0 } }
 #declare N=N+1;
#end
