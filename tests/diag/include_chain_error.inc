#macro Helper(R)
  sphere { 0, R }
#end
Helper(0)
