// tiles.pov: a cube of constant density 1 (|x|, |y|, |z| < 0.57) in a box, absorbing only, seen
// face on: as a function (clock 0) and baked by `nullray bake-vdb` (clock 1), where OpenVDB
// prunes the constant 8^3 blocks inside into tiles, which nullray keeps as one number each.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -5> look_at 0 right 2 * x up 2 * y }
background { rgb 1 }
box { -1, 1
  pigment { rgbt 1 } hollow
  interior { media { absorption 0.8
    density {
      #if (clock < 0.5)
        function { select(max(abs(x), max(abs(y), abs(z))) - 0.57, 1, 0) }
      #else
        #ifdef (nullray) density_file vdb "tiles.vdb" #end
      #end
    } } }
}
