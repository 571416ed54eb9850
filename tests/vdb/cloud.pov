// cloud.pov: a smooth procedural cloud in a box (clock 0) and the same cloud read back from
// an OpenVDB file that `nullray bake-vdb` made of it (clock 1, the file found through -L):
// tests/vdb.sh renders both and compares them.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -3.4> look_at 0 angle 40 }
light_source { <-3, 5, -3> rgb 2 }
background { rgb <0.2, 0.3, 0.5> }
plane { y, -1.01 pigment { rgb 0.5 } }
#declare Blob = function { max(0, 1 - (x * x + 1.6 * y * y + z * z) / 0.7) * (1 + 0.4 * sin(4 * x + 2 * z)) }
box { -1, 1
  pigment { rgbt 1 } hollow
  interior { media { scattering { 1, 3 } absorption 1
    density {
      #if (clock < 0.5)
        function { Blob(x, y, z) }
      #else
        #ifdef (nullray) density_file vdb "cloud.vdb" grid "density" #end
      #end
    } } }
}
